#include "planning/task/task_planner.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

namespace reachgraph {

namespace {

constexpr int kUnsolvable = std::numeric_limits<int>::max() / 4;

// The backtracking search of Section IV.C: a node is solvable for an arm
// that reaches it free, or blocked by obstacles that are all solvable in
// turn (never through a node already on the branch). Returns the number of
// actions, and the chosen arm per node.
class Backtracking {
 public:
  Backtracking(const TaskGraph& graph, const std::vector<int>& allowed_robot)
      : graph_(graph), allowed_robot_(allowed_robot) {}

  int cost(int node, std::vector<char>* on_branch) {
    if ((*on_branch)[node]) return kUnsolvable;
    const TaskNode& n = graph_.nodes()[node];
    (*on_branch)[node] = 1;
    int best = kUnsolvable;
    for (int r = 0; r < graph_.robotCount(); ++r) {
      if (allowed_robot_[node] >= 0 && allowed_robot_[node] != r) continue;
      int total = kUnsolvable;
      if (n.state[r] == ArmState::kFree) {
        total = 1;
      } else if (n.state[r] == ArmState::kBlocked) {
        total = 1;
        for (int object : n.obstacles[r]) {
          const int child = graph_.nodeOf(object);
          // A target in the way cannot be thrown out: it must end in a hand.
          const int child_cost =
              child < 0 || graph_.nodes()[child].target ? kUnsolvable : cost(child, on_branch);
          if (child_cost >= kUnsolvable) {
            total = kUnsolvable;
            break;
          }
          total += child_cost;
        }
      }
      if (total < best) {
        best = total;
        choice_[node] = r;
      }
    }
    (*on_branch)[node] = 0;
    return best;
  }

  // The actions of the solution below `node`, children first.
  void collect(int node, std::set<int>* seen, std::vector<std::pair<int, int>>* out) {
    if (seen->count(node)) return;
    seen->insert(node);
    const int r = choice_.at(node);
    const TaskNode& n = graph_.nodes()[node];
    if (n.state[r] == ArmState::kBlocked) {
      for (int object : n.obstacles[r]) collect(graph_.nodeOf(object), seen, out);
    }
    out->emplace_back(node, r);
  }

 private:
  const TaskGraph& graph_;
  const std::vector<int>& allowed_robot_;
  std::map<int, int> choice_;
};

// Null for every arm: the arcs into it cannot be satisfied, so each parent
// loses that arm's branch (and passes it on when it has no arm left).
void propagateUnreachable(TaskGraph* graph, int node) {
  for (const TaskArc& arc : graph->arcs()) {
    if (arc.child != node) continue;
    TaskNode& parent = graph->nodes()[arc.parent];
    if (parent.state[arc.robot] == ArmState::kUnreachable) continue;
    parent.state[arc.robot] = ArmState::kUnreachable;
    parent.reason[arc.robot] = UnreachableReason::kChildUnreachable;
    const bool all = std::all_of(parent.state.begin(), parent.state.end(),
                                 [](ArmState s) { return s == ArmState::kUnreachable; });
    if (all) propagateUnreachable(graph, arc.parent);
  }
}

}  // namespace

TaskPlan planTasks(const TaskQuery& query, MotionPlanner& planner, int robots, const Termination& termination) {
  TaskPlan plan;
  plan.graph = TaskGraph(robots);
  plan.paths.assign(robots, 0);
  plan.planning_time_s.assign(robots, 0.0);
  TaskGraph& graph = plan.graph;
  std::vector<int> allowed_robot;  // per node: the only arm a pinned target allows, else -1
  for (std::size_t t = 0; t < query.target_objects.size(); ++t) {
    const int node = graph.addNode(query.target_objects[t], true, query.target_objects[t], 0);
    allowed_robot.resize(graph.nodes().size(), -1);
    allowed_robot[node] = query.target_robots[t];
  }

  std::vector<std::pair<int, int>> solution;  // (node, robot), SA in removal order
  std::set<int> in_solution;
  bool stopped = false;
  for (std::size_t t = 0; t < query.target_objects.size(); ++t) {
    const int target_node = graph.nodeOf(query.target_objects[t]);
    TargetOutcome outcome;
    outcome.object = query.target_objects[t];
    bool loop_seen = false;
    while (true) {
      {
        // Line 15-18: a solution from what the graph holds already?
        Backtracking search(graph, allowed_robot);
        std::vector<char> on_branch(graph.nodes().size(), 0);
        if (search.cost(target_node, &on_branch) < kUnsolvable) {
          std::set<int> seen;
          std::vector<std::pair<int, int>> actions;
          search.collect(target_node, &seen, &actions);
          for (const auto& action : actions) {
            if (in_solution.insert(action.first).second) solution.push_back(action);
          }
          outcome.solved = true;
          break;
        }
      }
      if (termination.shouldStop()) {
        stopped = true;
        break;
      }
      // Line 5: the unexplored node of least root cost below this target.
      int aux = -1;
      for (std::size_t i = 0; i < graph.nodes().size(); ++i) {
        const TaskNode& node = graph.nodes()[i];
        const bool unexplored = std::all_of(node.state.begin(), node.state.end(),
                                            [](ArmState s) { return s == ArmState::kUnexplored; });
        if (!unexplored || !graph.isAncestor(target_node, static_cast<int>(i))) continue;
        // Least root cost; among equals the node of the smaller branch (the
        // paper's choice of "the branch with the lower number of obstacles").
        auto branch = [&](int n) {
          std::size_t smallest = std::numeric_limits<std::size_t>::max();
          for (const TaskArc& arc : graph.arcs())
            if (arc.child == n) smallest = std::min(smallest, graph.nodes()[arc.parent].obstacles[arc.robot].size());
          return smallest;
        };
        const int candidate = static_cast<int>(i);
        if (aux < 0 || node.root_cost < graph.nodes()[aux].root_cost ||
            (node.root_cost == graph.nodes()[aux].root_cost && branch(candidate) < branch(aux)))
          aux = candidate;
      }
      if (aux < 0) break;  // line 23: no solution for this target
      // Lines 7-14: a motion plan for each arm.
      for (int r = 0; r < robots; ++r) {
        TaskNode& node = graph.nodes()[aux];
        if (allowed_robot[aux] >= 0 && allowed_robot[aux] != r) {
          node.state[r] = ArmState::kUnreachable;
          node.reason[r] = UnreachableReason::kUnreachable;
          continue;
        }
        MotionRequest request;
        request.robot = r;
        request.start = query.starts[r];
        request.object = node.object;
        request.grasps = query.grasps[node.object];
        request.seed = query.seed;
        const MotionResult result = planner.plan(request, termination);
        plan.paths[r] += std::max(1, result.stats.paths);
        plan.planning_time_s[r] += result.stats.time_s;
        plan.collision_checks += result.stats.validity_checks;
        TaskNode& explored = graph.nodes()[aux];
        explored.motion[r] = result;
        if (result.status != MotionStatus::kFound) {
          explored.state[r] = ArmState::kUnreachable;
          explored.reason[r] = result.status == MotionStatus::kBlockedByFixed ? UnreachableReason::kBlockedByFixed
                               : result.status == MotionStatus::kTimeLimit  ? UnreachableReason::kTimeLimit
                                                                             : UnreachableReason::kUnreachable;
          continue;
        }
        const std::vector<int> so = result.obstacles.elements();
        if (so.empty()) {
          explored.state[r] = ArmState::kFree;
          continue;
        }
        // A loop: an obstacle that is this node or above it on the branch.
        bool loop = false;
        for (int object : so) {
          const int existing = graph.nodeOf(object);
          if (existing >= 0 && graph.isAncestor(existing, aux)) loop = true;
        }
        if (loop) {
          explored.state[r] = ArmState::kUnreachable;
          explored.reason[r] = UnreachableReason::kLoop;
          loop_seen = true;
          continue;
        }
        explored.state[r] = ArmState::kBlocked;
        explored.obstacles[r] = so;
        const int root = explored.root;
        const int root_cost = explored.root_cost;
        for (int object : so) {
          int child = graph.nodeOf(object);
          if (child < 0) {
            child = graph.addNode(object, false, root, root_cost + 1);
            allowed_robot.resize(graph.nodes().size(), -1);
          } else {
            graph.nodes()[child].root_cost = std::min(graph.nodes()[child].root_cost, root_cost + 1);
          }
          std::vector<int>& parents = graph.nodes()[child].parents;
          if (std::find(parents.begin(), parents.end(), aux) == parents.end()) parents.push_back(aux);
          graph.arcs().push_back(TaskArc{aux, child, r, so.size() > 1});
        }
      }
      // Lines 20-21.
      const TaskNode& explored = graph.nodes()[aux];
      if (std::all_of(explored.state.begin(), explored.state.end(),
                      [](ArmState s) { return s == ArmState::kUnreachable; })) {
        propagateUnreachable(&graph, aux);
      }
    }
    if (!outcome.solved) {
      const TaskNode& target = graph.nodes()[target_node];
      if (stopped) outcome.reason = "time_limit";
      else if (loop_seen) outcome.reason = "loop";
      else {
        outcome.reason = "unreachable";
        for (int r = 0; r < robots; ++r)
          if (target.reason[r] == UnreachableReason::kBlockedByFixed) outcome.reason = "blocked_by_fixed";
        for (int r = 0; r < robots; ++r)
          if (target.state[r] == ArmState::kBlocked) outcome.reason = "unreachable";
      }
    }
    plan.targets.push_back(outcome);
  }

  // SA: removals in the order found, each target's grasp last.
  std::vector<char> is_target(graph.nodes().size(), 0);
  for (int object : query.target_objects) is_target[graph.nodeOf(object)] = 1;
  std::set<int> removed;
  for (const auto& [node, robot] : solution) removed.insert(graph.nodes()[node].object);
  auto makeAction = [&](int node, int robot) {
    const TaskNode& n = graph.nodes()[node];
    TaskAction action;
    action.object = n.object;
    action.robot = robot;
    action.grasp_target = is_target[node] != 0;
    action.after.assign(robots, {});
    for (int r = 0; r < robots; ++r) {
      if (allowed_robot[node] >= 0 && allowed_robot[node] != r) continue;
      // Another arm could take it if its own way needs nothing the plan does not remove.
      const bool usable = n.state[r] == ArmState::kFree ||
                          (n.state[r] == ArmState::kBlocked &&
                           std::all_of(n.obstacles[r].begin(), n.obstacles[r].end(),
                                       [&](int o) { return removed.count(o) > 0; }));
      if (usable) {
        action.capable.push_back(r);
        if (n.state[r] == ArmState::kBlocked) action.after[r] = n.obstacles[r];
      }
    }
    return action;
  };
  for (const auto& [node, robot] : solution)
    if (!is_target[node]) plan.actions.push_back(makeAction(node, robot));
  for (const auto& [node, robot] : solution)
    if (is_target[node]) plan.actions.push_back(makeAction(node, robot));
  return plan;
}

}  // namespace reachgraph
