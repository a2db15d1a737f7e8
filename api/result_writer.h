#pragma once

#include <string>

#include "planning/plan_request.h"
#include "planning/plan_solver.h"

#include <nlohmann/json.hpp>

namespace reachgraph::api {

/// The result document of ../docs/api-v1.md: solved, unsolved targets with
/// reasons, the task graph, the sequence with each arm's trajectory, and
/// the statistics of the paper's Table I.
nlohmann::json resultJson(const PlanRequest& request, const PlanResult& result);

/// The task graph (the "graph" member of a result document) in Graphviz
/// DOT: nodes coloured by state, targets marked, arcs labelled by arm and
/// AND/OR. Built from the document so the CLI and a stored job agree.
std::string graphDot(const nlohmann::json& graph);

/// The sequence flat, one row per arm action, for gateways: step, robot,
/// action, object, grasp, duration_s and the number of trajectory points.
nlohmann::json sequenceRows(const nlohmann::json& result);
/// The same rows as CSV with a header line.
std::string sequenceCsv(const nlohmann::json& result);

}  // namespace reachgraph::api
