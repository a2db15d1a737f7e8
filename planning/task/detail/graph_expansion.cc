#include "planning/task/detail/graph_expansion.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <tuple>

namespace reachgraph::detail {

namespace {

// Questions again per arm and node around children found dead.
constexpr int kMaxAlternatives = 4;
// Per target: nodes explored, and children asked around, after a solution
// was found, in search of one of fewer actions.
constexpr int kMaxImprovingExplorations = 32;
// First questions prepared while an arm's answer is awaited: a few nodes'
// worth, more than the wait usually has time for.
constexpr std::size_t kQuestionsAhead = 6;

// Two arms asked at once: whichever is answered first works on the
// questions ahead (MotionPlanner::prepare) until the other is answered too,
// in time it would spend waiting.
class WorkAhead {
 public:
  WorkAhead(MotionPlanner& planner, const std::vector<MotionRequest>& ahead,
            const Termination& termination)
      : planner_(planner), ahead_(ahead), termination_(termination) {}

  // Called on each thread once its own question is answered, or failed
  // (`work`: false; the other then works no longer than its question).
  // Work ahead is only ever a saving: what goes wrong in it stops it, and
  // the question that needs that work meets the same and says so.
  void answered(bool work = true) {
    if (answered_.fetch_add(1) != 0 || !work) return;  // the second: nothing left to wait for
    const auto stop = [this] { return answered_.load() == 2 || termination_.shouldStop(); };
    try {
      for (std::size_t i = 0; i < ahead_.size() && !stop(); ++i) {
        const std::optional<long> checks = planner_.prepare(ahead_[i], stop);
        if (!checks) continue;  // not yet to be had: left for later
        checks_ += *checks;
        if (!stop()) completed_.push_back(i);
      }
    } catch (const std::exception&) {
      // Left to the question, as above.
    }
  }
  // Read once both threads are done.
  long checks() const { return checks_; }
  const std::vector<std::size_t>& completed() const { return completed_; }

 private:
  MotionPlanner& planner_;
  const std::vector<MotionRequest>& ahead_;
  const Termination& termination_;
  std::atomic<int> answered_{0};
  long checks_ = 0;                     // written by the one thread that works ahead
  std::vector<std::size_t> completed_;  // the same
};

}  // namespace

GraphExpansion::GraphExpansion(const TaskQuery& query, MotionPlanner& planner, int robots,
                               const Termination& termination)
    : query_(query),
      planner_(planner),
      robots_(robots),
      termination_(termination),
      graph_(plan_.graph) {
  plan_.graph = TaskGraph(robots);
  plan_.paths.assign(robots, 0);
  plan_.planning_time_s.assign(robots, 0.0);
  for (std::size_t t = 0; t < query.target_objects.size(); ++t) {
    const int node = graph_.addNode(query.target_objects[t], true, query.target_objects[t], 0);
    allowed_robot_.resize(graph_.nodes().size(), -1);
    allowed_robot_[node] = query.target_robots[t];
  }
}

TaskPlan GraphExpansion::run() {
  for (int object : query_.target_objects) plan_.targets.push_back(planTarget(object));
  // SA: removals in the order found, each target's grasp last.
  std::vector<char> is_target(graph_.nodes().size(), 0);
  for (int object : query_.target_objects) {
    const int node = graph_.nodeOf(object);  // every target is a node from the start
    if (node >= 0) is_target[static_cast<std::size_t>(node)] = 1;
  }
  std::set<int> removed;
  for (const auto& [node, choice] : solution_) removed.insert(graph_.nodes()[node].object);
  for (const auto& [node, choice] : solution_)
    graph_.nodes()[node].chosen_way[choice.robot] = choice.way;
  for (const auto& [node, choice] : solution_)
    if (!is_target[node]) plan_.actions.push_back(makeAction(node, choice, is_target, removed));
  for (const auto& [node, choice] : solution_)
    if (is_target[node]) plan_.actions.push_back(makeAction(node, choice, is_target, removed));
  return std::move(plan_);
}

TargetOutcome GraphExpansion::planTarget(int target_object) {
  const int target_node = graph_.nodeOf(target_object);
  TargetOutcome outcome;
  outcome.object = target_object;
  bool loop_seen = false;
  int improving = 0;  // explorations after a solution was found, for a better one
  while (true) {
    int aux = -1;
    {
      // Line 15-18: a solution from what the graph holds already?
      BacktrackingOptions search_options;
      search_options.share_nodes = query_.alternatives;
      Backtracking search(graph_, allowed_robot_, in_solution_, search_options);
      std::vector<char> on_branch(graph_.nodes().size(), 0);
      const int cost = search.cost(target_node, &on_branch);
      // Beyond the paper: the first solution found need not be the one of
      // fewest actions. Counting each unexplored node as one free action
      // bounds what exploring could still give; while that bound is lower,
      // the unexplored node on the hopeful solution nearest the root is
      // explored next (best first, as AO* does), so that the solution
      // taken is the fewest over the ways the planner offers.
      if (query_.alternatives && cost < kUnsolvable && improving < kMaxImprovingExplorations &&
          !termination_.shouldStop()) {
        BacktrackingOptions hopeful_options = search_options;
        hopeful_options.unexplored_free = true;
        Backtracking hopeful(graph_, allowed_robot_, in_solution_, hopeful_options);
        const int bound = hopeful.cost(target_node, &on_branch);
        if (bound < cost) {
          for (int node : hopeful.unexplored(target_node))
            if (aux < 0 || graph_.nodes()[node].root_cost < graph_.nodes()[aux].root_cost)
              aux = node;
          ++improving;
        }
      }
      // Beyond that: a motion question answers with the fewest obstacles,
      // blind to what each costs the task; a way through a child that needs
      // a chain of removals of its own may have a sibling as short through
      // objects the solution takes anyway. Asked around such a child, the
      // arm adds that way as an OR branch, and the search weighs both.
      if (query_.alternatives && cost < kUnsolvable && aux < 0 &&
          improving < kMaxImprovingExplorations && !termination_.shouldStop() &&
          askAroundCostliestChild(target_node, search)) {
        ++improving;
        continue;
      }
      if (cost < kUnsolvable && aux < 0) {
        std::set<int> seen;
        std::vector<std::pair<int, WayChoice>> actions;
        search.collect(target_node, &seen, &actions);
        for (const auto& action : actions) {
          if (in_solution_.emplace(action.first, action.second.robot).second)
            solution_.push_back(action);
        }
        outcome.solved = true;
        break;
      }
    }
    if (termination_.shouldStop()) {
      stopped_ = true;
      break;
    }
    // Line 5: the unexplored node of least root cost below this target.
    const bool hopeful_chose = aux >= 0;
    for (std::size_t i = 0; !hopeful_chose && i < graph_.nodes().size(); ++i) {
      const TaskNode& node = graph_.nodes()[i];
      if (!isUnexplored(node) || !graph_.isAncestor(target_node, static_cast<int>(i))) continue;
      // Least root cost; among equals the node of the smaller branch (the
      // paper's choice of "the branch with the lower number of obstacles").
      auto branch = [&](int n) {
        std::size_t smallest = std::numeric_limits<std::size_t>::max();
        for (const TaskArc& arc : graph_.arcs())
          if (arc.child == n)
            smallest = std::min(
                smallest, graph_.nodes()[arc.parent].ways[arc.robot][arc.way].obstacles.size());
        return smallest;
      };
      const int candidate = static_cast<int>(i);
      if (aux < 0 || node.root_cost < graph_.nodes()[aux].root_cost ||
          (node.root_cost == graph_.nodes()[aux].root_cost && branch(candidate) < branch(aux)))
        aux = candidate;
    }
    if (aux < 0) break;  // line 23: no solution for this target
    // Lines 7-14: a motion plan for each arm.
    std::vector<int> arms;
    for (int r = 0; r < robots_; ++r) {
      if (allowed_robot_[aux] >= 0 && allowed_robot_[aux] != r) {
        graph_.nodes()[aux].state[r] = ArmState::kUnreachable;
        graph_.nodes()[aux].reason[r] = UnreachableReason::kUnreachable;
        continue;
      }
      if (query_.not_executable.count({graph_.nodes()[aux].object, r})) {
        graph_.nodes()[aux].state[r] = ArmState::kUnreachable;
        graph_.nodes()[aux].reason[r] = UnreachableReason::kNotExecutable;
        continue;
      }
      arms.push_back(r);
    }
    if (exploreArms(target_node, aux, arms)) loop_seen = true;
    // Lines 20-21. Beyond the paper: a parent whose way ran through the
    // node now known dead is asked again around it before it loses the arm.
    if (nullForEveryArm(graph_.nodes()[aux])) {
      if (query_.alternatives) {
        if (reaskAround(aux)) loop_seen = true;
      } else {
        propagateUnreachable(aux);
      }
    }
  }
  if (!outcome.solved) explainFailure(target_node, loop_seen, &outcome);
  return outcome;
}

void GraphExpansion::explainFailure(int target_node, bool loop_seen, TargetOutcome* outcome) const {
  const TaskNode& target = graph_.nodes()[target_node];
  // What the arms' unconstrained answers said, for the arms allowed.
  bool any_grasp = false, any_way = false, not_executable = false;
  ObjectSet blocking;
  for (int r = 0; r < robots_; ++r) {
    if (allowed_robot_[target_node] >= 0 && allowed_robot_[target_node] != r) continue;
    if (target.reason[r] == UnreachableReason::kNotExecutable) not_executable = true;
    const auto first = first_answers_.find({target_node, r});
    if (first == first_answers_.end()) continue;
    if (first->second.first != MotionStatus::kUnreachable) any_grasp = true;
    if (first->second.first != MotionStatus::kFound) continue;
    any_way = true;
    for (int object : first->second.second.elements()) {
      const int child = graph_.nodeOf(object);
      if (child >= 0 && (nullForEveryArm(graph_.nodes()[child]) || graph_.nodes()[child].target))
        blocking.insert(object);
    }
  }
  if (stopped_)
    outcome->reason = TargetFailure::kTimeLimit;
  else if (query_.alternatives && not_executable)
    outcome->reason = TargetFailure::kNoTransport;
  else if (query_.alternatives && !any_grasp)
    outcome->reason = TargetFailure::kUnreachable;
  else if (query_.alternatives && !any_way)
    outcome->reason = TargetFailure::kBlockedByFixed;
  else if (query_.alternatives) {
    outcome->reason = TargetFailure::kBlockedByUnremovable;
    outcome->blocking = blocking.elements();
  } else if (loop_seen)
    outcome->reason = TargetFailure::kLoop;
  else {
    outcome->reason = TargetFailure::kUnreachable;
    for (int r = 0; r < robots_; ++r) {
      if (target.reason[r] == UnreachableReason::kBlockedByFixed)
        outcome->reason = TargetFailure::kBlockedByFixed;
      if (target.reason[r] == UnreachableReason::kNotExecutable)
        outcome->reason = TargetFailure::kNoTransport;
    }
    for (int r = 0; r < robots_; ++r)
      if (target.state[r] == ArmState::kBlocked) outcome->reason = TargetFailure::kUnreachable;
  }
}

ObjectSet GraphExpansion::deadEnds(int node, bool with_targets) const {
  ObjectSet out;
  for (std::size_t i = 0; i < graph_.nodes().size(); ++i) {
    const TaskNode& n = graph_.nodes()[i];
    if ((with_targets && n.target) || nullForEveryArm(n) ||
        graph_.isAncestor(static_cast<int>(i), node))
      out.insert(n.object);
  }
  out.erase(graph_.nodes()[node].object);
  return out;
}

bool GraphExpansion::loopsBack(const ObjectSet& obstacles, int node) const {
  for (int object : obstacles.elements()) {
    const int existing = graph_.nodeOf(object);
    if (existing >= 0 && graph_.isAncestor(existing, node)) return true;
  }
  return false;
}

void GraphExpansion::tell(const AskLog& log) {
  for (const AskLog::Entry& entry : log.entries) {
    if (!entry.stats.from_memory) {
      plan_.paths[entry.robot] += std::max(1, entry.stats.paths);
      plan_.query_time_s.push_back(entry.stats.time_s);
    }
    plan_.planning_time_s[entry.robot] += entry.stats.time_s;
    plan_.collision_checks += entry.stats.validity_checks;
    if (entry.around) ++plan_.alternative_queries;
  }
}

MotionRequest GraphExpansion::questionOf(int object, int r) const {
  MotionRequest request;
  request.robot = r;
  request.start = query_.starts[r];
  request.object = object;
  request.grasps = query_.grasps[object];
  if (const auto excluded = query_.excluded_grasps.find({request.object, r});
      excluded != query_.excluded_grasps.end())
    request.excluded_grasps = excluded->second;
  if (const auto unplaceable = query_.unplaceable_grasps.find({request.object, r});
      unplaceable != query_.unplaceable_grasps.end()) {
    std::vector<int> both;
    std::set_union(request.excluded_grasps.begin(), request.excluded_grasps.end(),
                   unplaceable->second.begin(), unplaceable->second.end(),
                   std::back_inserter(both));
    request.excluded_grasps = std::move(both);
  }
  request.seed = query_.seed;
  return request;
}

MotionResult GraphExpansion::ask(int node, int r, const ObjectSet* forbidden, AskLog* log) const {
  MotionRequest request = questionOf(graph_.nodes()[node].object, r);
  request.forbidden = forbidden;
  MotionResult result = planner_.plan(request, termination_);
  // What the checker saw this arm's path touch counts. Even asked to keep
  // clear of it, the planner would not know it touches it (its sampled
  // checks stepped over the graze), so it counts then too, and such a way
  // is no way around it.
  const auto contacts = query_.known_contacts.find({request.object, r});
  if (contacts != query_.known_contacts.end() && result.status == MotionStatus::kFound)
    result.obstacles |= contacts->second;
  log->entries.push_back({r, result.stats, forbidden != nullptr});
  return result;
}

std::pair<MotionResult, ObjectSet> GraphExpansion::askAround(int node, int r,
                                                             const MotionResult* first,
                                                             AskLog* log) const {
  MotionResult result;
  ObjectSet forbidden;
  for (const bool with_targets : {true, false}) {
    forbidden = deadEnds(node, with_targets);
    if (!with_targets && first && first->status == MotionStatus::kFound &&
        !first->obstacles.intersects(forbidden)) {
      result = *first;
      break;
    }
    result = ask(node, r, &forbidden, log);
    if (result.status == MotionStatus::kFound && !result.obstacles.intersects(forbidden)) break;
    if (termination_.shouldStop()) break;
  }
  return std::make_pair(std::move(result), std::move(forbidden));
}

bool GraphExpansion::askAroundCostliestChild(int target_node, Backtracking& search) {
  std::vector<std::pair<int, WayChoice>> actions;
  {
    std::set<int> seen;
    search.collect(target_node, &seen, &actions);
  }
  // What the solution would lose with `child` taken as free: the actions
  // only it needs (itself included). A child two parents need is asked
  // around by each in turn, one question a round: by one alone it saves
  // nothing, by both its whole chain (measured per arc instead, inline
  // seed 5 of clutter_bench kept 7 removals where this takes 5).
  auto ownActions = [&](int child) {
    std::set<int> seen = {child};
    std::vector<std::pair<int, WayChoice>> without;
    search.collect(target_node, &seen, &without);
    return actions.size() - without.size();
  };
  int best_node = -1, best_robot = -1, best_object = -1;
  std::size_t best_saving = 1;  // a child that needs nothing first: no way saves anything
  for (const auto& [node, choice] : actions) {
    for (int object : graph_.nodes()[node].ways[choice.robot][choice.way].obstacles) {
      if (asked_around_child_.count({node, choice.robot, object})) continue;
      const int child = graph_.nodeOf(object);
      if (child < 0) continue;
      const std::size_t saving = ownActions(child);  // 0 for one an earlier target took
      if (saving > best_saving) {
        best_saving = saving;
        best_node = node, best_robot = choice.robot, best_object = object;
      }
    }
  }
  if (best_node < 0) return false;
  asked_around_child_.insert({best_node, best_robot, best_object});
  ObjectSet forbidden = deadEnds(best_node, /*with_targets=*/true);
  forbidden.insert(best_object);
  AskLog log;
  const MotionResult result = ask(best_node, best_robot, &forbidden, &log);
  tell(log);
  if (result.status != MotionStatus::kFound || result.obstacles.intersects(forbidden) ||
      loopsBack(result.obstacles, best_node))
    return true;  // asked: the next search looks for the next child
  addWay(best_node, best_robot, result);
  return true;
}

bool GraphExpansion::throughNull(const ObjectSet& obstacles) const {
  for (int object : obstacles.elements()) {
    const int existing = graph_.nodeOf(object);
    if (existing >= 0 && nullForEveryArm(graph_.nodes()[existing])) return true;
  }
  return false;
}

void GraphExpansion::addWay(int node, int r, const MotionResult& result) {
  std::vector<int> so = result.obstacles.elements();
  std::vector<TaskWay>& ways = graph_.nodes()[node].ways[r];
  for (const TaskWay& way : ways)
    if (way.obstacles == so) return;
  const int way = static_cast<int>(ways.size());
  ways.push_back(TaskWay{so, result});
  TaskNode& explored = graph_.nodes()[node];
  if (so.empty()) {
    explored.state[r] = ArmState::kFree;
    return;
  }
  if (explored.state[r] != ArmState::kFree) explored.state[r] = ArmState::kBlocked;
  const int root = explored.root;
  const int root_cost = explored.root_cost;
  for (int object : so) {
    int child = graph_.nodeOf(object);
    if (child < 0) {
      child = graph_.addNode(object, false, root, root_cost + 1);
      allowed_robot_.resize(graph_.nodes().size(), -1);
    } else {
      graph_.nodes()[child].root_cost = std::min(graph_.nodes()[child].root_cost, root_cost + 1);
    }
    std::vector<int>& parents = graph_.nodes()[child].parents;
    if (std::find(parents.begin(), parents.end(), node) == parents.end()) parents.push_back(node);
    graph_.arcs().push_back(TaskArc{node, child, r, way, so.size() > 1});
  }
}

bool GraphExpansion::adoptWay(int node, int r, const MotionResult& result, bool dead_end,
                              const ObjectSet& forbidden, UnreachableReason dead_end_reason) {
  TaskNode& explored = graph_.nodes()[node];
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
}

bool GraphExpansion::askAtOnce() {
  if (!query_.concurrent_arms || !planner_.answersRobotsConcurrently() || no_helper_) return false;
  if (!helper_) {
    try {
      helper_ = std::make_unique<HelperThread>();
    } catch (const std::system_error&) {
      no_helper_ = true;  // no thread to be had: one after another, as before
      return false;
    }
  }
  return true;
}

std::vector<MotionRequest> GraphExpansion::questionsAhead(int target_node, int node) const {
  std::vector<int> below, elsewhere;
  for (std::size_t i = 0; i < graph_.nodes().size(); ++i) {
    const int n = static_cast<int>(i);
    if (n == node || !isUnexplored(graph_.nodes()[i])) continue;
    (graph_.isAncestor(target_node, n) ? below : elsewhere).push_back(n);
  }
  auto byRootCost = [&](int a, int b) {
    return graph_.nodes()[a].root_cost < graph_.nodes()[b].root_cost;
  };
  std::stable_sort(below.begin(), below.end(), byRootCost);
  std::stable_sort(elsewhere.begin(), elsewhere.end(), byRootCost);
  below.insert(below.end(), elsewhere.begin(), elsewhere.end());
  std::vector<MotionRequest> out;
  for (int n : below) {
    if (out.size() == kQuestionsAhead) break;
    const int object = graph_.nodes()[n].object;
    for (int r = 0; r < robots_ && out.size() < kQuestionsAhead; ++r) {
      if (allowed_robot_[n] >= 0 && allowed_robot_[n] != r) continue;
      if (query_.not_executable.count({object, r}) || prepared_.count({object, r}) ||
          first_answers_.count({n, r}))
        continue;
      out.push_back(questionOf(object, r));
    }
  }
  return out;
}

GraphExpansion::Exploration GraphExpansion::askExplore(int node, int r) const {
  Exploration exploration;
  exploration.first = ask(node, r, nullptr, &exploration.log);
  const MotionResult& first = exploration.first;
  const bool through_dead_end =
      first.status == MotionStatus::kFound && first.obstacles.intersects(deadEnds(node, true));
  if (query_.alternatives && through_dead_end) {
    exploration.asked_around = true;
    std::tie(exploration.around, exploration.forbidden) =
        askAround(node, r, &first, &exploration.log);
  }
  return exploration;
}

bool GraphExpansion::exploreArms(int target_node, int node, const std::vector<int>& arms) {
  std::vector<Exploration> explorations(arms.size());
  if (arms.size() == 2 && askAtOnce()) {
    // The second arm on a thread of its own; the first answered prepares
    // what comes next.
    const std::vector<MotionRequest> ahead = questionsAhead(target_node, node);
    WorkAhead work(planner_, ahead, termination_);
    auto explore = [&](std::size_t i) {
      try {
        explorations[i] = askExplore(node, arms[i]);
      } catch (...) {
        work.answered(/*work=*/false);
        throw;
      }
      work.answered();
    };
    helper_->runBeside([&] { explore(1); }, [&] { explore(0); }, Stage::kSecondArm);
    plan_.collision_checks += work.checks();
    plan_.collision_checks_ahead += work.checks();
    for (std::size_t i : work.completed()) prepared_.emplace(ahead[i].object, ahead[i].robot);
  } else {
    for (std::size_t i = 0; i < arms.size(); ++i) explorations[i] = askExplore(node, arms[i]);
  }
  bool dead_end = false;
  for (std::size_t i = 0; i < arms.size(); ++i) {
    tell(explorations[i].log);
    if (adoptExploration(node, arms[i], explorations[i])) dead_end = true;
  }
  return dead_end;
}

bool GraphExpansion::adoptExploration(int node, int r, const Exploration& exploration) {
  const MotionResult& first = exploration.first;
  first_answers_[{node, r}] = {first.status, first.obstacles};
  if (!exploration.asked_around)
    return adoptWay(node, r, first, false, ObjectSet(), UnreachableReason::kLoop);
  const MotionResult& result = exploration.around;
  const ObjectSet& forbidden = exploration.forbidden;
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
}

void GraphExpansion::dropWaysThrough(int node, int r, int object) {
  std::vector<TaskWay>& ways = graph_.nodes()[node].ways[r];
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
  for (auto& [chosen, choice] : solution_)
    if (chosen == node && choice.robot == r) {
      if (renumbered[choice.way] < 0)
        throw std::logic_error("a way the solution_ takes was dropped");
      choice.way = renumbered[choice.way];
    }
  std::vector<TaskArc>& arcs = graph_.arcs();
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
    std::vector<int>& parents = graph_.nodes()[child].parents;
    if (!still) parents.erase(std::remove(parents.begin(), parents.end(), node), parents.end());
  }
}

bool GraphExpansion::askedAgain(int node, int r, int object) const {
  const TaskNode& n = graph_.nodes()[node];
  if (n.state[r] != ArmState::kBlocked) return false;
  for (const TaskWay& way : n.ways[r])
    if (std::find(way.obstacles.begin(), way.obstacles.end(), object) == way.obstacles.end())
      return false;  // a way is left once those through `object` go
  const auto asked = reasked_.find({node, r});
  return asked == reasked_.end() || asked->second < kMaxAlternatives;
}

bool GraphExpansion::reaskAround(int dead) {
  bool dead_end = false;
  std::vector<int> pending = {dead};
  while (!pending.empty() && !termination_.shouldStop()) {
    const int current = pending.back();
    pending.pop_back();
    const int object = graph_.nodes()[current].object;
    std::vector<std::pair<int, int>> ways;
    for (const TaskArc& arc : graph_.arcs())
      if (arc.child == current) ways.emplace_back(arc.parent, arc.robot);
    std::sort(ways.begin(), ways.end());
    ways.erase(std::unique(ways.begin(), ways.end()), ways.end());
    for (std::size_t i = 0; i < ways.size(); ++i) {
      const int parent = ways[i].first;  // not a structured binding: the lambdas below take it
      const int r = ways[i].second;
      // Both arms of one parent to be asked again: at once, as explored
      // (neither's answer changes what the other is asked; adopted in order).
      std::optional<Exploration> both[2];
      if (i + 1 < ways.size() && ways[i + 1].first == parent && askedAgain(parent, r, object) &&
          askedAgain(parent, ways[i + 1].second, object) && askAtOnce()) {
        const int other = ways[i + 1].second;
        helper_->runBeside([&] { both[1] = askAgain(parent, other); },
                           [&] { both[0] = askAgain(parent, r); }, Stage::kSecondArm);
      }
      if (reaskArm(parent, r, object, both[0] ? &*both[0] : nullptr, &pending)) dead_end = true;
      if (both[1]) {
        ++i;
        if (reaskArm(parent, ways[i].second, object, &*both[1], &pending)) dead_end = true;
      }
    }
  }
  return dead_end;
}

GraphExpansion::Exploration GraphExpansion::askAgain(int parent, int r) const {
  Exploration again;
  std::tie(again.around, again.forbidden) = askAround(parent, r, nullptr, &again.log);
  return again;
}

bool GraphExpansion::reaskArm(int parent, int r, int object, const Exploration* asked,
                              std::vector<int>* pending) {
  // An answer asked beforehand must be one this asks: the prediction holds
  // still, no other arm's answer having changed what it reads.
  if (asked && !askedAgain(parent, r, object))
    throw std::logic_error("an arm asked again ahead of time is not to be asked again");
  TaskNode& node = graph_.nodes()[parent];
  if (node.state[r] != ArmState::kBlocked) return false;
  dropWaysThrough(parent, r, object);
  if (!graph_.nodes()[parent].ways[r].empty()) return false;  // another way is left
  bool dead_end = false;
  if (++reasked_[{parent, r}] > kMaxAlternatives) {
    node.state[r] = ArmState::kUnreachable;
    node.reason[r] = UnreachableReason::kChildUnreachable;
  } else {
    node.state[r] = ArmState::kUnexplored;
    Exploration here;
    if (!asked) {
      here = askAgain(parent, r);
      asked = &here;
    }
    tell(asked->log);
    dead_end = adoptWay(parent, r, asked->around, true, asked->forbidden,
                        UnreachableReason::kChildUnreachable);
  }
  if (nullForEveryArm(graph_.nodes()[parent])) pending->push_back(parent);
  return dead_end;
}

TaskAction GraphExpansion::makeAction(int node, WayChoice choice,
                                      const std::vector<char>& is_target,
                                      const std::set<int>& removed) const {
  const TaskNode& n = graph_.nodes()[node];
  TaskAction action;
  action.object = n.object;
  action.robot = choice.robot;
  if (const auto place = query_.places.find(n.object); place != query_.places.end())
    action.place = place->second;
  action.grasp_target = is_target[node] != 0 && !action.place;
  action.after.assign(robots_, {});
  action.way.assign(robots_, -1);
  for (int r = 0; r < robots_; ++r) {
    if (allowed_robot_[node] >= 0 && allowed_robot_[node] != r) continue;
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
}

void GraphExpansion::propagateUnreachable(int node) {
  for (const TaskArc& arc : graph_.arcs()) {
    if (arc.child != node) continue;
    TaskNode& parent = graph_.nodes()[arc.parent];
    if (parent.state[arc.robot] == ArmState::kUnreachable) continue;
    parent.state[arc.robot] = ArmState::kUnreachable;
    parent.reason[arc.robot] = UnreachableReason::kChildUnreachable;
    if (nullForEveryArm(parent)) propagateUnreachable(arc.parent);
  }
}

}  // namespace reachgraph::detail
