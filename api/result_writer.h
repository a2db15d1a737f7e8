#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "planning/plan_request.h"
#include "planning/plan_solver.h"

namespace reachgraph::api {

/// The result document of ../docs/api-v1.md: solved, unsolved targets with
/// reasons, the task graph, the sequence with each arm's trajectory, and
/// the statistics of the paper's Table I.
nlohmann::json resultJson(const PlanRequest& request, const PlanResult& result);

/// The task graph in Graphviz DOT: nodes coloured by state, targets marked,
/// arcs labelled by arm and AND/OR.
std::string graphDot(const PlanRequest& request, const PlanResult& result);

}  // namespace reachgraph::api
