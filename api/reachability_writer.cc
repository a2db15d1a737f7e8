#include "api/reachability_writer.h"

#include "api/scene_json.h"

namespace reachgraph::api {

namespace {

nlohmann::json solutionJson(const IkSolutionReport& solution) {
  return {
      {"q", vectorJson(solution.q)},
      {"fixed_collision", solution.fixed_collision},
      {"self_collision", solution.self_collision},
      {"fixed_objects", solution.fixed_objects},
      {"removable", solution.removable},
      {"touches_target", solution.touches_target},
  };
}

nlohmann::json graspReportJson(const GraspReport& grasp) {
  nlohmann::json solutions = nlohmann::json::array();
  for (const IkSolutionReport& solution : grasp.solutions)
    solutions.push_back(solutionJson(solution));
  return {
      {"grasp", grasp.index}, {"pose", poseJson(grasp.X_WG)}, {"solutions", std::move(solutions)}};
}

}  // namespace

nlohmann::json reachabilityJson(const ReachabilityReport& report) {
  nlohmann::json targets = nlohmann::json::array();
  for (const TargetArmReport& entry : report.entries) {
    nlohmann::json grasp_reports = nlohmann::json::array();
    for (const GraspReport& grasp : entry.grasp_reports)
      grasp_reports.push_back(graspReportJson(grasp));
    targets.push_back({
        {"object", entry.object},
        {"robot", entry.robot},
        {"assigned", entry.assigned},
        {"ik_solver", entry.ik_solver},
        {"grasps", entry.grasps},
        {"reachable", entry.reachable},
        {"free_of_fixed", entry.free_of_fixed},
        {"free", entry.free},
        {"grasp_reports", std::move(grasp_reports)},
    });
  }
  return {{"targets", std::move(targets)}};
}

}  // namespace reachgraph::api
