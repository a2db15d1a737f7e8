#pragma once

#include "planning/execution/trajectory.h"
#include "planning/plan_request.h"

#include <nlohmann/json.hpp>

namespace reachgraph::api {

/// Reads the `sequence` of a result document back into the plan it
/// describes, for the request it answers: what `reachgraph verify` and the
/// URScript writer work from. Robots and objects are named by the request;
/// each trajectory's joint names must be its robot's. Throws RequestError
/// (kInvalid) naming every broken field by its JSON pointer.
ExecutablePlan readExecutablePlan(const nlohmann::json& result, const PlanRequest& request);

}  // namespace reachgraph::api
