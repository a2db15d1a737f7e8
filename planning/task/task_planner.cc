#include "planning/task/task_planner.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace reachgraph {

namespace {

constexpr int kUnsolvable = std::numeric_limits<int>::max() / 4;
// Questions again per arm and node around children found dead.
constexpr int kMaxAlternatives = 4;
// Per target: nodes explored after a solution was found, in search of one
// of fewer actions.
constexpr int kMaxImprovingExplorations = 32;

bool nullForEveryArm(const TaskNode& node) {
  return std::all_of(node.state.begin(), node.state.end(),
                     [](ArmState s) { return s == ArmState::kUnreachable; });
}

bool isUnexplored(const TaskNode& node) {
  return std::all_of(node.state.begin(), node.state.end(),
                     [](ArmState s) { return s == ArmState::kUnexplored; });
}

// A choice at a node: the arm that acts there and which of its ways it takes.
struct WayChoice {
  static constexpr int kNone = -1;        // not in the solution
  static constexpr int kUnexplored = -2;  // counted as one free action, arm unknown
  int robot = kNone;
  int way = -1;
  /// The arms that take a target at this node or below it, by the choices
  /// made there: each holds its target from then on.
  unsigned holders = 0;
};

struct BacktrackingOptions {
  /// Count a node no arm has been asked about as one action that needs
  /// nothing first, which bounds what exploring could still give.
  bool unexplored_free = false;
  /// A node the solution already takes, met again below another of its
  /// nodes, costs nothing more: the cost is the number of actions, not of
  /// paths in the tree (the paper's search counts the tree).
  bool share_nodes = false;
};

// The backtracking search of Section IV.C: a node is solvable for an arm
// that reaches it free, or by a way whose obstacles are all solvable in
// turn (never through a node already on the branch). Every way of every arm
// is an OR branch; the one of fewest actions wins. Returns the number of
// actions, and the chosen arm and way per node.
class Backtracking {
 public:
  /// `done`: the nodes already in the solution of an earlier target, with
  /// their arms; they cost nothing more.
  Backtracking(const TaskGraph& graph, const std::vector<int>& allowed_robot,
               const std::map<int, int>& done, BacktrackingOptions options = {})
      : graph_(graph),
        allowed_robot_(allowed_robot),
        done_(done),
        options_(options),
        choice_(graph.nodes().size()) {}

  /// `busy`: the arms (a bit each) with work above `node` on this branch,
  /// which must wait for it to be gone. A target is held to the end by the
  /// arm that grasps it, so none of them may take a target in their way.
  /// `bound`: the caller needs fewer actions than this; an answer at or
  /// above it is not exact (branch and bound), kUnsolvable when none.
  int cost(int node, std::vector<char>* on_branch, unsigned busy = 0, int bound = kUnsolvable) {
    if ((*on_branch)[node]) return kUnsolvable;
    const TaskNode& n = graph_.nodes()[node];
    if (const auto done = done_.find(node); done != done_.end())
      return n.target && ((busy >> done->second) & 1u) ? kUnsolvable : 0;
    // A target is held by the arm that takes it: one with no work above.
    const unsigned arms = (1u << graph_.robotCount()) - 1u;
    const unsigned allowed = allowed_robot_[node] >= 0 ? 1u << allowed_robot_[node] : arms;
    if (options_.share_nodes && choice_[node].robot != WayChoice::kNone) {
      // Met again: free, unless an arm with work above it here holds a
      // target by then (the node's own, or one taken first below it).
      if (choice_[node].robot == WayChoice::kUnexplored)
        return n.target && (allowed & ~busy) == 0 ? kUnsolvable : 0;
      return (choice_[node].holders & busy) != 0 ? kUnsolvable : 0;
    }
    if (bound <= 1) return kUnsolvable;  // every node costs an action
    if (options_.unexplored_free && isUnexplored(n)) {
      if (n.target && (allowed & ~busy) == 0) return kUnsolvable;
      choose(node, WayChoice{WayChoice::kUnexplored, -1});
      return 1;
    }
    (*on_branch)[node] = 1;
    int best = bound;
    // The choices below belong to the way that wins here: each way's
    // evaluation starts from the same choices, the winner's are kept.
    const std::size_t mark = trail_.size();
    std::vector<std::pair<int, WayChoice>> best_choices;
    bool found = false;
    for (int r = 0; r < graph_.robotCount() && best > 1; ++r) {
      if (allowed_robot_[node] >= 0 && allowed_robot_[node] != r) continue;
      if (n.target && ((busy >> r) & 1u)) continue;
      if (n.state[r] != ArmState::kFree && n.state[r] != ArmState::kBlocked) continue;
      const std::vector<TaskWay>& ways = n.ways[r];
      for (std::size_t w = 0; w < ways.size() && best > 1; ++w) {
        if (n.state[r] == ArmState::kFree && !ways[w].obstacles.empty()) continue;
        int total = 1;
        unsigned holders = n.target ? 1u << r : 0u;
        for (int object : ways[w].obstacles) {
          const int child = graph_.nodeOf(object);
          // A target in the way cannot be thrown out, but taken first by an
          // arm with no work above it: its own grasp clears the way.
          const int child_cost =
              child < 0 ? kUnsolvable : cost(child, on_branch, busy | (1u << r), best - total);
          if (child_cost >= best - total) {
            total = kUnsolvable;
            break;
          }
          total += child_cost;
          holders |= holdersOf(child);
        }
        if (total < best) {
          best = total;
          found = true;
          choose(node, WayChoice{r, static_cast<int>(w), holders});
          best_choices.clear();
          for (std::size_t i = mark; i < trail_.size(); ++i)
            best_choices.emplace_back(trail_[i].first, choice_[trail_[i].first]);
        }
        undo(mark);
      }
    }
    for (const auto& [chosen, choice] : best_choices) choose(chosen, choice);
    (*on_branch)[node] = 0;
    return found ? best : kUnsolvable;
  }

  /// The unexplored nodes the solution below `node` counted as free.
  std::vector<int> unexplored(int node) {
    std::vector<int> out;
    std::set<int> seen;
    std::vector<int> pending = {node};
    while (!pending.empty()) {
      const int current = pending.back();
      pending.pop_back();
      if (!seen.insert(current).second || done_.count(current)) continue;
      const WayChoice choice = choice_.at(current);
      if (choice.robot == WayChoice::kUnexplored) {
        out.push_back(current);
        continue;
      }
      for (int object : graph_.nodes()[current].ways[choice.robot][choice.way].obstacles)
        pending.push_back(graph_.nodeOf(object));
    }
    return out;
  }

  // The actions of the solution below `node`, children first, each with
  // its arm and way.
  void collect(int node, std::set<int>* seen, std::vector<std::pair<int, WayChoice>>* out) {
    if (seen->count(node) || done_.count(node)) return;
    seen->insert(node);
    const WayChoice choice = choice_.at(node);
    const TaskNode& n = graph_.nodes()[node];
    for (int object : n.ways[choice.robot][choice.way].obstacles)
      collect(graph_.nodeOf(object), seen, out);
    out->emplace_back(node, choice);
  }

 private:
  // The arms holding a target at `node` or below it as the search chose.
  unsigned holdersOf(int node) const {
    if (const auto done = done_.find(node); done != done_.end())
      return graph_.nodes()[node].target ? 1u << done->second : 0u;
    return choice_[node].robot >= 0 ? choice_[node].holders : 0u;
  }
  void choose(int node, WayChoice choice) {
    trail_.emplace_back(node, choice_[node]);
    choice_[node] = choice;
  }
  void undo(std::size_t mark) {
    for (; trail_.size() > mark; trail_.pop_back())
      choice_[trail_.back().first] = trail_.back().second;
  }

  const TaskGraph& graph_;
  const std::vector<int>& allowed_robot_;
  const std::map<int, int>& done_;
  const BacktrackingOptions options_;
  std::vector<WayChoice> choice_;                 // per node
  std::vector<std::pair<int, WayChoice>> trail_;  // (node, its choice before), to undo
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

const MotionResult& TaskPlan::motion(const TaskAction& action, int robot) const {
  const int way =
      robot >= 0 && robot < static_cast<int>(action.way.size()) ? action.way[robot] : -1;
  if (way < 0)
    throw std::logic_error("a robot not capable of the action on object " +
                           std::to_string(action.object));
  return graph.nodes()[graph.nodeOf(action.object)].ways[robot][way].motion;
}

TaskPlan planTasks(const TaskQuery& query, MotionPlanner& planner, int robots,
                   const Termination& termination) {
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
      if ((with_targets && n.target) || nullForEveryArm(n) ||
          graph.isAncestor(static_cast<int>(i), node))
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
  std::vector<std::pair<int, WayChoice>> solution;  // SA in removal order: node, arm, way
  std::map<int, int> in_solution;                   // node -> robot, the same
  auto ask = [&](int node, int r, const ObjectSet* forbidden) {
    MotionRequest request;
    request.robot = r;
    request.start = query.starts[r];
    request.object = graph.nodes()[node].object;
    request.grasps = query.grasps[request.object];
    request.forbidden = forbidden;
    if (const auto excluded = query.excluded_grasps.find({request.object, r});
        excluded != query.excluded_grasps.end())
      request.excluded_grasps = excluded->second;
    request.seed = query.seed;
    MotionResult result = planner.plan(request, termination);
    // What the checker saw this arm's path touch counts. Even asked to keep
    // clear of it, the planner would not know it touches it (its sampled
    // checks stepped over the graze), so it counts then too, and such a way
    // is no way around it.
    const auto contacts = query.known_contacts.find({request.object, r});
    if (contacts != query.known_contacts.end() && result.status == MotionStatus::kFound)
      result.obstacles |= contacts->second;
    if (!result.stats.from_memory) {
      plan.paths[r] += std::max(1, result.stats.paths);
      plan.query_time_s.push_back(result.stats.time_s);
    }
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
  // A way through an object no arm can take away (Null for every arm).
  auto throughNull = [&](const ObjectSet& obstacles) {
    for (int object : obstacles.elements()) {
      const int existing = graph.nodeOf(object);
      if (existing >= 0 && nullForEveryArm(graph.nodes()[existing])) return true;
    }
    return false;
  };
  // Adds `result` as another way (an OR branch) of arm r to `node` and
  // grows the graph by its obstacles; a way it has already is not repeated.
  auto addWay = [&](int node, int r, const MotionResult& result) {
    std::vector<int> so = result.obstacles.elements();
    std::vector<TaskWay>& ways = graph.nodes()[node].ways[r];
    for (const TaskWay& way : ways)
      if (way.obstacles == so) return;
    const int way = static_cast<int>(ways.size());
    ways.push_back(TaskWay{so, result});
    TaskNode& explored = graph.nodes()[node];
    if (so.empty()) {
      explored.state[r] = ArmState::kFree;
      return;
    }
    if (explored.state[r] != ArmState::kFree) explored.state[r] = ArmState::kBlocked;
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
      graph.arcs().push_back(TaskArc{node, child, r, way, so.size() > 1});
    }
  };
  // Records arm r's answer for `node`: a way, or why there is none.
  // `dead_end`: the answer to a question around dead ends (`forbidden`),
  // whose failure is told as `dead_end_reason`. Returns true when the arm
  // ended Null through a loop or a dead end.
  auto adoptWay = [&](int node, int r, const MotionResult& result, bool dead_end,
                      const ObjectSet& forbidden, UnreachableReason dead_end_reason) {
    TaskNode& explored = graph.nodes()[node];
    const bool has_way = !explored.ways[r].empty();
    // A planner that cannot avoid what it was told to: no way either.
    const bool found =
        result.status == MotionStatus::kFound && !result.obstacles.intersects(forbidden);
    if (!found) {
      if (has_way) return false;
      explored.state[r] = ArmState::kUnreachable;
      explored.reason[r] =
          dead_end                                         ? dead_end_reason
          : result.status == MotionStatus::kBlockedByFixed ? UnreachableReason::kBlockedByFixed
          : result.status == MotionStatus::kTimeLimit      ? UnreachableReason::kTimeLimit
                                                           : UnreachableReason::kUnreachable;
      return dead_end;
    }
    if (!result.obstacles.empty() && loopsBack(result.obstacles, node)) {
      if (has_way) return false;
      explored.state[r] = ArmState::kUnreachable;
      explored.reason[r] = UnreachableReason::kLoop;
      return true;
    }
    addWay(node, r, result);
    return false;
  };
  // Asks arm `r` for its way to `node`. A way through a dead end is asked
  // again with the dead ends forbidden (the paper stops at it); the arm is
  // Null only when no way avoids them. A first way through another target
  // stays beside the way around it, an OR branch of its own: taking that
  // target first may cost fewer actions. Returns true when the arm ended
  // Null through a loop or a dead end.
  auto explore = [&](int node, int r) {
    const MotionResult first = ask(node, r, nullptr);
    first_answers[{node, r}] = {first.status, first.obstacles};
    const bool through_dead_end =
        first.status == MotionStatus::kFound && first.obstacles.intersects(deadEnds(node, true));
    if (!query.alternatives || !through_dead_end) {
      return adoptWay(node, r, first, false, ObjectSet(), UnreachableReason::kLoop);
    }
    auto [result, forbidden] = askAround(node, r, &first);
    const bool avoided =
        result.status == MotionStatus::kFound && !result.obstacles.intersects(forbidden);
    // No way around. A first way blocked by a target or by an object no arm
    // can take away stays in the graph, as the paper draws it (the search
    // takes the target first, or cannot choose it); only a loop makes the
    // arm Null.
    if (!avoided && !loopsBack(first.obstacles, node)) {
      return adoptWay(node, r, first, false, ObjectSet(), UnreachableReason::kLoop);
    }
    if (avoided && !loopsBack(first.obstacles, node) && !throughNull(first.obstacles))
      addWay(node, r, first);
    return adoptWay(node, r, result, true, forbidden, UnreachableReason::kLoop);
  };
  // Forgets arm r's ways to `node` that pass through `object`: their arcs,
  // and the node as a parent of children no other arc of it reaches. The
  // ways left are numbered again in order.
  auto dropWaysThrough = [&](int node, int r, int object) {
    std::vector<TaskWay>& ways = graph.nodes()[node].ways[r];
    std::vector<int> renumbered(ways.size(), -1);
    std::vector<TaskWay> kept;
    for (std::size_t w = 0; w < ways.size(); ++w) {
      if (std::find(ways[w].obstacles.begin(), ways[w].obstacles.end(), object) !=
          ways[w].obstacles.end())
        continue;
      renumbered[w] = static_cast<int>(kept.size());
      kept.push_back(std::move(ways[w]));
    }
    ways = std::move(kept);
    // An earlier target's solution may take another of these ways (never
    // one through the dead node, which was unexplored then): it follows.
    for (auto& [chosen, choice] : solution)
      if (chosen == node && choice.robot == r) {
        if (renumbered[choice.way] < 0)
          throw std::logic_error("a way the solution takes was dropped");
        choice.way = renumbered[choice.way];
      }
    std::vector<TaskArc>& arcs = graph.arcs();
    std::vector<int> children;
    for (TaskArc& arc : arcs) {
      if (arc.parent != node || arc.robot != r) continue;
      if (renumbered[arc.way] < 0) children.push_back(arc.child);
      arc.way = renumbered[arc.way];
    }
    arcs.erase(
        std::remove_if(arcs.begin(), arcs.end(), [](const TaskArc& arc) { return arc.way < 0; }),
        arcs.end());
    for (int child : children) {
      const bool still = std::any_of(arcs.begin(), arcs.end(), [&](const TaskArc& arc) {
        return arc.parent == node && arc.child == child;
      });
      std::vector<int>& parents = graph.nodes()[child].parents;
      if (!still) parents.erase(std::remove(parents.begin(), parents.end(), node), parents.end());
    }
  };
  // `dead` is Null for every arm: each way through it is dropped, an arm
  // left with no way is asked again around it, and a parent left Null for
  // every arm passes the question up.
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
        dropWaysThrough(parent, r, graph.nodes()[current].object);
        if (!graph.nodes()[parent].ways[r].empty()) continue;  // another way is left
        if (++reasked[{parent, r}] > kMaxAlternatives) {
          node.state[r] = ArmState::kUnreachable;
          node.reason[r] = UnreachableReason::kChildUnreachable;
        } else {
          node.state[r] = ArmState::kUnexplored;
          const auto [result, forbidden] = askAround(parent, r, nullptr);
          if (adoptWay(parent, r, result, true, forbidden, UnreachableReason::kChildUnreachable))
            dead_end = true;
        }
        if (nullForEveryArm(graph.nodes()[parent])) pending.push_back(parent);
      }
    }
    return dead_end;
  };

  bool stopped = false;
  for (std::size_t t = 0; t < query.target_objects.size(); ++t) {
    const int target_node = graph.nodeOf(query.target_objects[t]);
    TargetOutcome outcome;
    outcome.object = query.target_objects[t];
    bool loop_seen = false;
    int improving = 0;  // explorations after a solution was found, for a better one
    while (true) {
      int aux = -1;
      {
        // Line 15-18: a solution from what the graph holds already?
        BacktrackingOptions search_options;
        search_options.share_nodes = query.alternatives;
        Backtracking search(graph, allowed_robot, in_solution, search_options);
        std::vector<char> on_branch(graph.nodes().size(), 0);
        const int cost = search.cost(target_node, &on_branch);
        // Beyond the paper: the first solution found need not be the one of
        // fewest actions. Counting each unexplored node as one free action
        // bounds what exploring could still give; while that bound is lower,
        // the unexplored node on the hopeful solution nearest the root is
        // explored next (best first, as AO* does), so that the solution
        // taken is the fewest over the ways the planner offers.
        if (query.alternatives && cost < kUnsolvable && improving < kMaxImprovingExplorations &&
            !termination.shouldStop()) {
          BacktrackingOptions hopeful_options = search_options;
          hopeful_options.unexplored_free = true;
          Backtracking hopeful(graph, allowed_robot, in_solution, hopeful_options);
          const int bound = hopeful.cost(target_node, &on_branch);
          if (bound < cost) {
            for (int node : hopeful.unexplored(target_node))
              if (aux < 0 || graph.nodes()[node].root_cost < graph.nodes()[aux].root_cost)
                aux = node;
            ++improving;
          }
        }
        if (cost < kUnsolvable && aux < 0) {
          std::set<int> seen;
          std::vector<std::pair<int, WayChoice>> actions;
          search.collect(target_node, &seen, &actions);
          for (const auto& action : actions) {
            if (in_solution.emplace(action.first, action.second.robot).second)
              solution.push_back(action);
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
      const bool hopeful_chose = aux >= 0;
      for (std::size_t i = 0; !hopeful_chose && i < graph.nodes().size(); ++i) {
        const TaskNode& node = graph.nodes()[i];
        if (!isUnexplored(node) || !graph.isAncestor(target_node, static_cast<int>(i))) continue;
        // Least root cost; among equals the node of the smaller branch (the
        // paper's choice of "the branch with the lower number of obstacles").
        auto branch = [&](int n) {
          std::size_t smallest = std::numeric_limits<std::size_t>::max();
          for (const TaskArc& arc : graph.arcs())
            if (arc.child == n)
              smallest = std::min(
                  smallest, graph.nodes()[arc.parent].ways[arc.robot][arc.way].obstacles.size());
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
      if (stopped)
        outcome.reason = TargetFailure::kTimeLimit;
      else if (query.alternatives && not_executable)
        outcome.reason = TargetFailure::kNoTransport;
      else if (query.alternatives && !any_grasp)
        outcome.reason = TargetFailure::kUnreachable;
      else if (query.alternatives && !any_way)
        outcome.reason = TargetFailure::kBlockedByFixed;
      else if (query.alternatives) {
        outcome.reason = TargetFailure::kBlockedByUnremovable;
        outcome.blocking = blocking.elements();
      } else if (loop_seen)
        outcome.reason = TargetFailure::kLoop;
      else {
        outcome.reason = TargetFailure::kUnreachable;
        for (int r = 0; r < robots; ++r) {
          if (target.reason[r] == UnreachableReason::kBlockedByFixed)
            outcome.reason = TargetFailure::kBlockedByFixed;
          if (target.reason[r] == UnreachableReason::kNotExecutable)
            outcome.reason = TargetFailure::kNoTransport;
        }
        for (int r = 0; r < robots; ++r)
          if (target.state[r] == ArmState::kBlocked) outcome.reason = TargetFailure::kUnreachable;
      }
    }
    plan.targets.push_back(outcome);
  }

  // SA: removals in the order found, each target's grasp last.
  std::vector<char> is_target(graph.nodes().size(), 0);
  for (int object : query.target_objects) is_target[graph.nodeOf(object)] = 1;
  std::set<int> removed;
  for (const auto& [node, choice] : solution) removed.insert(graph.nodes()[node].object);
  for (const auto& [node, choice] : solution)
    graph.nodes()[node].chosen_way[choice.robot] = choice.way;
  auto makeAction = [&](int node, WayChoice choice) {
    const TaskNode& n = graph.nodes()[node];
    TaskAction action;
    action.object = n.object;
    action.robot = choice.robot;
    action.grasp_target = is_target[node] != 0;
    action.after.assign(robots, {});
    action.way.assign(robots, -1);
    for (int r = 0; r < robots; ++r) {
      if (allowed_robot[node] >= 0 && allowed_robot[node] != r) continue;
      if (n.state[r] != ArmState::kFree && n.state[r] != ArmState::kBlocked) continue;
      // Another arm could take it by a way that needs nothing the plan does
      // not remove: its first such.
      int way = r == choice.robot ? choice.way : -1;
      for (std::size_t w = 0; way < 0 && w < n.ways[r].size(); ++w) {
        const std::vector<int>& so = n.ways[r][w].obstacles;
        if (std::all_of(so.begin(), so.end(), [&](int o) { return removed.count(o) > 0; }))
          way = static_cast<int>(w);
      }
      if (way < 0) continue;
      action.capable.push_back(r);
      action.way[r] = way;
      action.after[r] = n.ways[r][way].obstacles;
    }
    return action;
  };
  for (const auto& [node, choice] : solution)
    if (!is_target[node]) plan.actions.push_back(makeAction(node, choice));
  for (const auto& [node, choice] : solution)
    if (is_target[node]) plan.actions.push_back(makeAction(node, choice));
  return plan;
}

}  // namespace reachgraph
