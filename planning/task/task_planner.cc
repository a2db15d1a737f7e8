#include "planning/task/task_planner.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

namespace reachgraph {

namespace {

constexpr int kUnsolvable = std::numeric_limits<int>::max() / 4;
// Questions again per arm and node around children found dead.
constexpr int kMaxAlternatives = 4;

bool nullForEveryArm(const TaskNode& node) {
  return std::all_of(node.state.begin(), node.state.end(), [](ArmState s) { return s == ArmState::kUnreachable; });
}

// The backtracking search of Section IV.C: a node is solvable for an arm
// that reaches it free, or blocked by obstacles that are all solvable in
// turn (never through a node already on the branch). Returns the number of
// actions, and the chosen arm per node.
class Backtracking {
 public:
  /// `done`: the nodes already in the solution of an earlier target, with
  /// their arms; they cost nothing more.
  Backtracking(const TaskGraph& graph, const std::vector<int>& allowed_robot, const std::map<int, int>& done)
      : graph_(graph), allowed_robot_(allowed_robot), done_(done) {}

  /// `busy`: the arms (a bit each) with work above `node` on this branch,
  /// which must wait for it to be gone. A target is held to the end by the
  /// arm that grasps it, so none of them may take a target in their way.
  int cost(int node, std::vector<char>* on_branch, unsigned busy = 0) {
    if ((*on_branch)[node]) return kUnsolvable;
    const TaskNode& n = graph_.nodes()[node];
    if (const auto done = done_.find(node); done != done_.end())
      return n.target && ((busy >> done->second) & 1u) ? kUnsolvable : 0;
    (*on_branch)[node] = 1;
    int best = kUnsolvable;
    // The choices below belong to the arm that wins here: each arm's
    // evaluation starts from the same choices, the winner's are kept.
    const std::map<int, int> before = choice_;
    std::map<int, int> best_choices;
    for (int r = 0; r < graph_.robotCount(); ++r) {
      if (allowed_robot_[node] >= 0 && allowed_robot_[node] != r) continue;
      if (n.target && ((busy >> r) & 1u)) continue;
      choice_ = before;
      int total = kUnsolvable;
      if (n.state[r] == ArmState::kFree) {
        total = 1;
      } else if (n.state[r] == ArmState::kBlocked) {
        total = 1;
        for (int object : n.obstacles[r]) {
          const int child = graph_.nodeOf(object);
          // A target in the way cannot be thrown out, but taken first by an
          // arm with no work above it: its own grasp clears the way.
          const int child_cost = child < 0 ? kUnsolvable : cost(child, on_branch, busy | (1u << r));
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
        best_choices = choice_;
      }
    }
    choice_ = best < kUnsolvable ? std::move(best_choices) : before;
    (*on_branch)[node] = 0;
    return best;
  }

  // The actions of the solution below `node`, children first.
  void collect(int node, std::set<int>* seen, std::vector<std::pair<int, int>>* out) {
    if (seen->count(node) || done_.count(node)) return;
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
  const std::map<int, int>& done_;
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
    if (nullForEveryArm(parent)) propagateUnreachable(graph, arc.parent);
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

  // Per (node, robot): the unconstrained answer's status and SO, from which
  // an unsolved target's reason is told.
  std::map<std::pair<int, int>, std::pair<MotionStatus, ObjectSet>> first_answers;
  // Objects that can be in no solution of `node`: every node above it (a
  // loop) and every object that no arm can take away; with `with_targets`,
  // also every other target (each is a node), which cannot be thrown out
  // (only taken first, which costs the order of the targets and an arm).
  // The node's own object is never among them: it is the one grasped, which
  // a planner must not count as a wall.
  auto deadEnds = [&](int node, bool with_targets) {
    ObjectSet out;
    for (std::size_t i = 0; i < graph.nodes().size(); ++i) {
      const TaskNode& n = graph.nodes()[i];
      if ((with_targets && n.target) || nullForEveryArm(n) || graph.isAncestor(static_cast<int>(i), node))
        out.insert(n.object);
    }
    out.erase(graph.nodes()[node].object);
    return out;
  };
  // A loop: an obstacle that is this node or above it on the branch.
  auto loopsBack = [&](const ObjectSet& obstacles, int node) {
    for (int object : obstacles.elements()) {
      const int existing = graph.nodeOf(object);
      if (existing >= 0 && graph.isAncestor(existing, node)) return true;
    }
    return false;
  };
  auto ask = [&](int node, int r, const ObjectSet* forbidden) {
    MotionRequest request;
    request.robot = r;
    request.start = query.starts[r];
    request.object = graph.nodes()[node].object;
    request.grasps = query.grasps[request.object];
    request.forbidden = forbidden;
    request.seed = query.seed;
    MotionResult result = planner.plan(request, termination);
    const auto contacts = query.known_contacts.find({request.object, r});
    if (contacts != query.known_contacts.end() && result.status == MotionStatus::kFound)
      result.obstacles |= contacts->second;
    if (!result.stats.from_memory) plan.paths[r] += std::max(1, result.stats.paths);
    plan.planning_time_s[r] += result.stats.time_s;
    plan.collision_checks += result.stats.validity_checks;
    if (forbidden) ++plan.alternative_queries;
    return result;
  };
  // Asks arm r around the dead ends of `node`, then around the hard ones
  // alone (a way through another target can still be had by taking that
  // target first). Returns the answer and what it was asked to avoid.
  // `first`: the arm's way asked without constraints, which serves as the
  // second answer when it avoids the hard dead ends.
  auto askAround = [&](int node, int r, const MotionResult* first) {
    MotionResult result;
    ObjectSet forbidden;
    for (const bool with_targets : {true, false}) {
      forbidden = deadEnds(node, with_targets);
      if (!with_targets && first && first->status == MotionStatus::kFound &&
          !first->obstacles.intersects(forbidden)) {
        result = *first;
        break;
      }
      result = ask(node, r, &forbidden);
      if (result.status == MotionStatus::kFound && !result.obstacles.intersects(forbidden)) break;
      if (termination.shouldStop()) break;
    }
    return std::make_pair(std::move(result), std::move(forbidden));
  };
  // Records arm r's answer for `node` and grows the graph by its obstacles.
  // `dead_end`: the answer to a question around dead ends (`forbidden`),
  // whose failure is told as `dead_end_reason`. Returns true when the arm
  // ended Null through a loop or a dead end.
  auto adoptWay = [&](int node, int r, const MotionResult& result, bool dead_end, const ObjectSet& forbidden,
                      UnreachableReason dead_end_reason) {
    TaskNode& explored = graph.nodes()[node];
    explored.motion[r] = result;
    // A planner that cannot avoid what it was told to: no way either.
    const bool found = result.status == MotionStatus::kFound && !result.obstacles.intersects(forbidden);
    if (!found) {
      explored.state[r] = ArmState::kUnreachable;
      explored.reason[r] = dead_end                                          ? dead_end_reason
                           : result.status == MotionStatus::kBlockedByFixed ? UnreachableReason::kBlockedByFixed
                           : result.status == MotionStatus::kTimeLimit      ? UnreachableReason::kTimeLimit
                                                                             : UnreachableReason::kUnreachable;
      return dead_end;
    }
    const std::vector<int> so = result.obstacles.elements();
    if (so.empty()) {
      explored.state[r] = ArmState::kFree;
      return false;
    }
    if (loopsBack(result.obstacles, node)) {
      explored.state[r] = ArmState::kUnreachable;
      explored.reason[r] = UnreachableReason::kLoop;
      return true;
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
      if (std::find(parents.begin(), parents.end(), node) == parents.end()) parents.push_back(node);
      graph.arcs().push_back(TaskArc{node, child, r, so.size() > 1});
    }
    return false;
  };
  // Asks arm `r` for its way to `node`. A way through a dead end is asked
  // again with the dead ends forbidden (the paper stops at it); the arm is
  // Null only when no way avoids them. Returns true when the arm ended Null
  // through a loop or a dead end.
  auto explore = [&](int node, int r) {
    const MotionResult first = ask(node, r, nullptr);
    first_answers[{node, r}] = {first.status, first.obstacles};
    const bool through_dead_end =
        first.status == MotionStatus::kFound && first.obstacles.intersects(deadEnds(node, true));
    if (!query.alternatives || !through_dead_end) {
      return adoptWay(node, r, first, false, ObjectSet(), UnreachableReason::kLoop);
    }
    auto [result, forbidden] = askAround(node, r, &first);
    const bool avoided = result.status == MotionStatus::kFound && !result.obstacles.intersects(forbidden);
    // No way around. A first way blocked by a target or by an object no arm
    // can take away stays in the graph, as the paper draws it (the search
    // takes the target first, or cannot choose it); only a loop makes the
    // arm Null.
    if (!avoided && !loopsBack(first.obstacles, node)) {
      return adoptWay(node, r, first, false, ObjectSet(), UnreachableReason::kLoop);
    }
    return adoptWay(node, r, result, true, forbidden, UnreachableReason::kLoop);
  };
  // Forgets arm r's way to `node`: its arcs, and the node as a parent of
  // children no other arc of it reaches.
  auto dropWay = [&](int node, int r) {
    std::vector<TaskArc>& arcs = graph.arcs();
    std::vector<int> children;
    for (const TaskArc& arc : arcs)
      if (arc.parent == node && arc.robot == r) children.push_back(arc.child);
    arcs.erase(std::remove_if(arcs.begin(), arcs.end(),
                              [&](const TaskArc& arc) { return arc.parent == node && arc.robot == r; }),
               arcs.end());
    for (int child : children) {
      const bool still = std::any_of(arcs.begin(), arcs.end(),
                                     [&](const TaskArc& arc) { return arc.parent == node && arc.child == child; });
      std::vector<int>& parents = graph.nodes()[child].parents;
      if (!still) parents.erase(std::remove(parents.begin(), parents.end(), node), parents.end());
    }
    graph.nodes()[node].obstacles[r].clear();
  };
  // `dead` is Null for every arm: each way through it is asked again around
  // it, and a parent left Null for every arm passes the question up.
  std::map<std::pair<int, int>, int> reasked;
  auto reaskAround = [&](int dead) {
    bool dead_end = false;
    std::vector<int> pending = {dead};
    while (!pending.empty() && !termination.shouldStop()) {
      const int current = pending.back();
      pending.pop_back();
      std::vector<std::pair<int, int>> ways;
      for (const TaskArc& arc : graph.arcs())
        if (arc.child == current) ways.emplace_back(arc.parent, arc.robot);
      std::sort(ways.begin(), ways.end());
      ways.erase(std::unique(ways.begin(), ways.end()), ways.end());
      for (const auto& [parent, r] : ways) {
        TaskNode& node = graph.nodes()[parent];
        if (node.state[r] != ArmState::kBlocked) continue;
        dropWay(parent, r);
        if (++reasked[{parent, r}] > kMaxAlternatives) {
          node.state[r] = ArmState::kUnreachable;
          node.reason[r] = UnreachableReason::kChildUnreachable;
        } else {
          const auto [result, forbidden] = askAround(parent, r, nullptr);
          if (adoptWay(parent, r, result, true, forbidden, UnreachableReason::kChildUnreachable)) dead_end = true;
        }
        if (nullForEveryArm(graph.nodes()[parent])) pending.push_back(parent);
      }
    }
    return dead_end;
  };

  std::vector<std::pair<int, int>> solution;  // (node, robot), SA in removal order
  std::map<int, int> in_solution;              // node -> robot, the same
  bool stopped = false;
  for (std::size_t t = 0; t < query.target_objects.size(); ++t) {
    const int target_node = graph.nodeOf(query.target_objects[t]);
    TargetOutcome outcome;
    outcome.object = query.target_objects[t];
    bool loop_seen = false;
    while (true) {
      {
        // Line 15-18: a solution from what the graph holds already?
        Backtracking search(graph, allowed_robot, in_solution);
        std::vector<char> on_branch(graph.nodes().size(), 0);
        if (search.cost(target_node, &on_branch) < kUnsolvable) {
          std::set<int> seen;
          std::vector<std::pair<int, int>> actions;
          search.collect(target_node, &seen, &actions);
          for (const auto& action : actions) {
            if (in_solution.insert(action).second) solution.push_back(action);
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
        if (allowed_robot[aux] >= 0 && allowed_robot[aux] != r) {
          graph.nodes()[aux].state[r] = ArmState::kUnreachable;
          graph.nodes()[aux].reason[r] = UnreachableReason::kUnreachable;
          continue;
        }
        if (query.not_executable.count({graph.nodes()[aux].object, r})) {
          graph.nodes()[aux].state[r] = ArmState::kUnreachable;
          graph.nodes()[aux].reason[r] = UnreachableReason::kNotExecutable;
          continue;
        }
        if (explore(aux, r)) loop_seen = true;
      }
      // Lines 20-21. Beyond the paper: a parent whose way ran through the
      // node now known dead is asked again around it before it loses the arm.
      if (nullForEveryArm(graph.nodes()[aux])) {
        if (query.alternatives) {
          if (reaskAround(aux)) loop_seen = true;
        } else {
          propagateUnreachable(&graph, aux);
        }
      }
    }
    if (!outcome.solved) {
      const TaskNode& target = graph.nodes()[target_node];
      // What the arms' unconstrained answers said, for the arms allowed.
      bool any_grasp = false, any_way = false, not_executable = false;
      ObjectSet blocking;
      for (int r = 0; r < robots; ++r) {
        if (allowed_robot[target_node] >= 0 && allowed_robot[target_node] != r) continue;
        if (target.reason[r] == UnreachableReason::kNotExecutable) not_executable = true;
        const auto first = first_answers.find({target_node, r});
        if (first == first_answers.end()) continue;
        if (first->second.first != MotionStatus::kUnreachable) any_grasp = true;
        if (first->second.first != MotionStatus::kFound) continue;
        any_way = true;
        for (int object : first->second.second.elements()) {
          const int child = graph.nodeOf(object);
          if (child >= 0 && (nullForEveryArm(graph.nodes()[child]) || graph.nodes()[child].target))
            blocking.insert(object);
        }
      }
      if (stopped) outcome.reason = "time_limit";
      else if (query.alternatives && not_executable) outcome.reason = "no_transport";
      else if (query.alternatives && !any_grasp) outcome.reason = "unreachable";
      else if (query.alternatives && !any_way) outcome.reason = "blocked_by_fixed";
      else if (query.alternatives) {
        outcome.reason = "blocked_by_unremovable";
        outcome.blocking = blocking.elements();
      } else if (loop_seen) outcome.reason = "loop";
      else {
        outcome.reason = "unreachable";
        for (int r = 0; r < robots; ++r) {
          if (target.reason[r] == UnreachableReason::kBlockedByFixed) outcome.reason = "blocked_by_fixed";
          if (target.reason[r] == UnreachableReason::kNotExecutable) outcome.reason = "no_transport";
        }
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
