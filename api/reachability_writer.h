#pragma once

#include "planning/reach/reachability.h"

#include <nlohmann/json.hpp>

namespace reachgraph::api {

/// What `reachgraph check` prints: per target and arm, the grasp counts and every grasp's IK
/// solutions with what each touches. Deterministic; non-finite numbers are written as null.
nlohmann::json reachabilityJson(const ReachabilityReport& report);

}  // namespace reachgraph::api
