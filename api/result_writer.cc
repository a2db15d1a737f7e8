#include "api/result_writer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "api/outcome_names.h"
#include "api/scene_json.h"
#include "planning/verify/plan_checker.h"

namespace reachgraph::api {

namespace {

nlohmann::json actionJson(const PlanRequest& request, const ArmAction& action, int robot) {
  const RobotModel& model = request.cell->robots[robot];
  nlohmann::json segments = nlohmann::json::array();
  for (const TrajectorySegment& segment : action.segments) {
    nlohmann::json points = nlohmann::json::array();
    for (const TrajectoryPoint& point : segment.points)
      points.push_back({{"t", numberJson(point.t)}, {"q", vectorJson(point.q)}});
    segments.push_back({{"kind", segmentKindName(segment.kind)}, {"points", std::move(points)}});
  }
  nlohmann::json cleared = nlohmann::json::array();
  for (int o : action.obstacles_cleared) cleared.push_back(request.objects[o].id);
  const char* kind = action.kind == ActionKind::kGrasp     ? "grasp"
                     : action.kind == ActionKind::kDeliver ? "deliver"
                                                           : "remove";
  return {{"action", kind},
          {"object", request.objects[action.object].id},
          {"grasp", action.grasp},
          {"obstacles_cleared", std::move(cleared)},
          {"trajectory", {{"joint_names", model.jointNames()}, {"segments", std::move(segments)}}}};
}

}  // namespace

nlohmann::json resultJson(const PlanRequest& request, const PlanResult& result) {
  const Cell& cell = *request.cell;
  const TaskGraph& graph = result.tasks.graph;
  auto id = [&](int object) { return request.objects[object].id; };

  nlohmann::json unsolved = nlohmann::json::array();
  for (const TargetOutcome& target : result.tasks.targets)
    if (!target.solved) {
      nlohmann::json entry = {{"object", id(target.object)}, {"reason", reasonName(target.reason)}};
      if (!target.blocking.empty()) {
        nlohmann::json objects = nlohmann::json::array();
        for (int o : target.blocking) objects.push_back(id(o));
        entry["objects"] = std::move(objects);
      }
      unsolved.push_back(std::move(entry));
    }
  const ExecutionOutcome& execution = result.execution;
  const bool attempted = !result.tasks.actions.empty();  // some target was reached in the graph
  if (attempted && !execution.executable) {
    // Targets were reached in the graph, but some action cannot run.
    nlohmann::json failed = {{"reason", reasonName(execution.reason)},
                             {"detail", execution.detail}};
    failed["object"] = execution.failed_object >= 0 ? id(execution.failed_object)
                                                    : id(result.tasks.actions.back().object);
    unsolved.push_back(std::move(failed));
  } else if (result.checked && !result.check.ok()) {
    // Built, but the plan checker found it would not run clean: nothing goes out.
    const PlanViolation& first = result.check.violations.front();
    std::string object =
        first.objects.empty() ? id(result.tasks.actions.back().object) : first.objects.front();
    if (const ArmAction* action = violatedAction(execution.plan, cell, first))
      object = id(action->object);
    unsolved.push_back({{"object", object},
                        {"reason", "check_failed"},
                        {"detail", "step " + std::to_string(first.step) +
                                       (first.robot.empty() ? "" : " " + first.robot) + ": " +
                                       violationKindName(first.kind) + ": " + first.message}});
  }

  nlohmann::json nodes = nlohmann::json::array();
  for (const TaskNode& node : graph.nodes()) {
    nlohmann::json state = nlohmann::json::object(), obstacles = nlohmann::json::object(),
                   local_cost = nlohmann::json::object(), ways = nlohmann::json::object();
    auto ids = [&](const std::vector<int>& objects) {
      nlohmann::json out = nlohmann::json::array();
      for (int o : objects) out.push_back(id(o));
      return out;
    };
    for (std::size_t r = 0; r < cell.robots.size(); ++r) {
      const std::string& name = cell.robots[r].name;
      const int robot = static_cast<int>(r);
      state[name] = armStateName(node.state[r]);
      obstacles[name] = ids(node.obstacles(robot));
      local_cost[name] = node.obstacles(robot).size();
      nlohmann::json arm = nlohmann::json::array();
      for (const TaskWay& way : node.ways[r]) arm.push_back(ids(way.obstacles));
      ways[name] = std::move(arm);
    }
    nodes.push_back({{"object", id(node.object)},
                     {"target", node.target},
                     {"root", id(node.root)},
                     {"root_cost", node.root_cost},
                     {"local_cost", std::move(local_cost)},
                     {"state", std::move(state)},
                     {"obstacles", std::move(obstacles)},
                     {"ways", std::move(ways)}});
  }
  nlohmann::json arcs = nlohmann::json::array();
  for (const TaskArc& arc : graph.arcs()) {
    arcs.push_back({{"parent", id(graph.nodes()[arc.parent].object)},
                    {"child", id(graph.nodes()[arc.child].object)},
                    {"robot", cell.robots[arc.robot].name},
                    {"way", arc.way},
                    {"kind", arc.is_and ? "and" : "or"}});
  }

  nlohmann::json sequence = nlohmann::json::array();
  // Only a plan the checker passed is given to a cell to run.
  static const std::vector<PlanStep> kNoSteps;
  const std::vector<PlanStep>& steps = result.executable() ? execution.plan.steps : kNoSteps;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    nlohmann::json step = {{"step", s + 1}, {"duration_s", numberJson(steps[s].duration_s)}};
    if (steps[s].split) step["split"] = true;
    for (std::size_t r = 0; r < cell.robots.size(); ++r) {
      const auto& action = steps[s].arms[r];
      step[cell.robots[r].name] =
          action ? actionJson(request, *action, static_cast<int>(r)) : nlohmann::json(nullptr);
    }
    sequence.push_back(std::move(step));
  }

  nlohmann::json paths = nlohmann::json::object(), times = nlohmann::json::object(),
                 average = nlohmann::json::object();
  for (std::size_t r = 0; r < cell.robots.size(); ++r) {
    const std::string& name = cell.robots[r].name;
    const int count = result.tasks.paths[r];
    paths[name] = count;
    times[name] = numberJson(result.tasks.planning_time_s[r]);
    average[name] = numberJson(count > 0 ? result.tasks.planning_time_s[r] / count : 0.0);
  }
  nlohmann::json stats = {{"paths", std::move(paths)},
                          {"planning_time_s", std::move(times)},
                          {"average_time_per_path_s", std::move(average)},
                          {"collision_checks", result.tasks.collision_checks},
                          {"collision_checks_ahead", result.tasks.collision_checks_ahead},
                          {"alternative_queries", result.tasks.alternative_queries},
                          {"total_time_s", numberJson(result.total_time_s)},
                          {"planner", result.planner}};
  stats["rounds"] = result.rounds;
  stats["memo_hits"] = result.memo_hits;
  if (result.checked) {
    stats["check"] = {{"time_s", numberJson(result.check_time_s)},
                      {"violations", result.check.violations.size()},
                      {"collision_checks", result.check.collision_checks}};
  }
  if (attempted) {
    stats["scheduler"] = result.sequence.scheduler;
    stats["scheduler_optimal"] = result.sequence.optimal;
    stats["execution"] = {{"segments_s", numberJson(execution.stats.segments_s)},
                          {"timing_s", numberJson(execution.stats.timing_s)},
                          {"coordination_s", numberJson(execution.stats.coordination_s)},
                          {"split_steps", execution.stats.split_steps},
                          {"collision_checks", execution.stats.checks}};
  }
  if (result.executable()) stats["sequence_duration_s"] = numberJson(result.sequenceDuration());
  // What a controller needs beside the points: the grid they fall on.
  nlohmann::json robots = nlohmann::json::object();
  for (const RobotModel& robot : cell.robots)
    robots[robot.name] = {{"universal_robot", robot.universal_robot},
                          {"control_period_s", numberJson(robot.control_period_s)},
                          {"acceleration_limit", numberJson(robot.max_joint_acceleration)}};
  return {{"solved", result.solved()},
          {"robots", std::move(robots)},
          {"unsolved", std::move(unsolved)},
          {"graph", {{"nodes", std::move(nodes)}, {"arcs", std::move(arcs)}}},
          {"sequence", std::move(sequence)},
          {"stats", std::move(stats)}};
}

std::string graphDot(const nlohmann::json& graph) {
  std::ostringstream dot;
  dot << "digraph task_graph {\n  rankdir=TB;\n  node [shape=box, style=filled, "
         "fontname=\"Helvetica\"];\n";
  std::map<std::string, int> index;
  std::map<std::string, int> robot_index;
  for (const auto& node : graph["nodes"]) {
    const std::string id = node["object"];
    const int n = static_cast<int>(index.size());
    index[id] = n;
    bool free = false, blocked = false, explored = false;
    std::string label = id;
    for (const auto& [robot, state] : node["state"].items()) {
      robot_index.emplace(robot, static_cast<int>(robot_index.size()));
      free = free || state == "free";
      blocked = blocked || state == "blocked";
      explored = explored || state != "unexplored";
      label += "\\n" + robot + ": " + state.get<std::string>();
    }
    const char* colour = free ? "palegreen" : blocked ? "orange" : explored ? "lightgrey" : "white";
    dot << "  n" << n << " [label=\"" << label << "\", fillcolor=" << colour
        << (node["target"].get<bool>() ? ", shape=doubleoctagon, penwidth=2" : "") << "];\n";
  }
  // An arm with several ways: each arc says which (an OR branch apiece).
  std::map<std::pair<std::string, std::string>, std::size_t> way_count;
  for (const auto& node : graph["nodes"])
    if (node.contains("ways"))
      for (const auto& [robot, ways] : node["ways"].items())
        way_count[{node["object"], robot}] = ways.size();
  for (const auto& arc : graph["arcs"]) {
    const std::string robot = arc["robot"];
    std::string way;
    if (arc.contains("way") && way_count[{arc["parent"], robot}] > 1)
      way = " way " + std::to_string(arc["way"].get<int>() + 1);
    dot << "  n" << index.at(arc["parent"]) << " -> n" << index.at(arc["child"]) << " [label=\""
        << robot << way << " " << (arc["kind"] == "and" ? "AND" : "OR") << "\""
        << (robot_index[robot] == 0 ? "" : ", style=dashed") << "];\n";
  }
  dot << "}\n";
  return dot.str();
}

nlohmann::json sequenceRows(const nlohmann::json& result) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& step : result["sequence"]) {
    for (const auto& [robot, action] : step.items()) {
      if (robot == "step" || robot == "duration_s" || robot == "split" || action.is_null())
        continue;
      double duration = 0.0;
      std::size_t points = 0;
      for (const auto& segment : action["trajectory"]["segments"]) {
        points += segment["points"].size();
        if (!segment["points"].empty())
          duration = std::max(duration, segment["points"].back()["t"].get<double>());
      }
      rows.push_back({{"step", step["step"]},
                      {"robot", robot},
                      {"action", action["action"]},
                      {"object", action["object"]},
                      {"grasp", action["grasp"]},
                      {"duration_s", duration},
                      {"points", points}});
    }
  }
  return rows;
}

std::string sequenceCsv(const nlohmann::json& result) {
  std::ostringstream csv;
  csv << "step,robot,action,object,grasp,duration_s,points\r\n";
  // Ids and names are [A-Za-z0-9_.-]: nothing to quote.
  for (const auto& row : sequenceRows(result)) {
    csv << row["step"].get<int>() << "," << row["robot"].get<std::string>() << ","
        << row["action"].get<std::string>() << "," << row["object"].get<std::string>() << ","
        << row["grasp"].get<int>() << "," << row["duration_s"].get<double>() << ","
        << row["points"].get<std::size_t>() << "\r\n";
  }
  return csv.str();
}

}  // namespace reachgraph::api
