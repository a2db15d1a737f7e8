#include "planning/plan_solver.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <set>
#include <stdexcept>

#include "planning/collision/collision_world.h"
#include "planning/detail/seconds_since.h"
#include "planning/kinematics/arm_kinematics.h"
#include "planning/motion/memoized_planner.h"
#include "planning/motion/motion_planner.h"
#include "planning/scene/grasps.h"
#include "planning/stage_times.h"

namespace reachgraph {

namespace {

using detail::secondsSince;

// Rounds of feedback to the task graph after the first: what the checker
// found, actions the cell could not carry out, targets without an arm.
constexpr int kCheckRounds = 6;
// Grasps of one object given up for one arm, after its action could not be
// carried out from them, before that arm is ruled out for the object.
constexpr int kGraspRetries = 2;

bool sameSchedule(const TaskSequence& a, const TaskSequence& b) {
  if (a.steps.size() != b.steps.size()) return false;
  for (std::size_t s = 0; s < a.steps.size(); ++s)
    if (a.steps[s].action != b.steps[s].action) return false;
  return true;
}

// The schedule and the executable plan of the task plan's actions (the
// reached targets').
void makeExecutable(const PlanRequest& request, const CollisionWorld& world,
                    const Termination& termination, int robots, FreeMotionMemo* free_motions,
                    KinematicsMemory* kinematics, PlanResult* result) {
  result->sequence = TaskSequence{};
  result->execution = ExecutionOutcome{};
  if (result->tasks.actions.empty()) return;
  DistributionOptions as_scheduled;
  as_scheduled.compact = false;
  TaskSequence plain;
  {
    const StageScope stage(Stage::kSchedule);
    plain = distributeTasks(result->tasks, robots, as_scheduled);
    result->sequence = compactSequence(result->tasks, plain);
  }
  if (!result->sequence.complete) {
    result->execution.reason = ExecutionFailure::kNoFreeArm;
    std::vector<char> scheduled(result->tasks.actions.size(), 0);
    for (const TaskStep& step : result->sequence.steps)
      for (int a : step.action)
        if (a >= 0) scheduled[a] = 1;
    for (std::size_t a = 0; a < scheduled.size(); ++a) {
      if (scheduled[a] || !result->tasks.actions[a].grasp_target) continue;
      result->execution.failed_object = result->tasks.actions[a].object;
      result->execution.detail = "each arm holds one target, and the arm that can reach " +
                                 request.objects[result->tasks.actions[a].object].id +
                                 " holds another";
      break;
    }
    return;
  }
  result->execution = buildExecutablePlan(request, world, result->tasks, result->sequence,
                                          termination, {}, free_motions, kinematics);
  if (!result->execution.executable && result->execution.reason != ExecutionFailure::kTimeLimit &&
      !sameSchedule(plain, result->sequence)) {
    // Compacting moved an action beside the other arm's: with objects
    // still on the table that the schedule had removed first, or a target
    // held in the way. Try the schedule as the scheduler made it.
    ExecutionOutcome second = buildExecutablePlan(request, world, result->tasks, plain, termination,
                                                  {}, free_motions, kinematics);
    if (second.executable) {
      result->sequence = std::move(plain);
      result->execution = std::move(second);
    }
  }
}

// An action `robot` could not carry out on `object` from `grasp` (no clear
// transport or retreat, or one the checker saw touch): that grasp is given
// up for it, and after kGraspRetries grasps the arm is ruled out for the
// object, so that another grasp, then the other arm or another way takes
// it. Returns false when there is nothing new to rule out.
bool ruleOutGrasp(int object, int robot, int grasp, TaskQuery* query) {
  if (query->not_executable.count({object, robot})) return false;
  std::vector<int>& excluded = query->excluded_grasps[{object, robot}];
  if (grasp >= 0 && static_cast<int>(excluded.size()) < kGraspRetries &&
      !std::binary_search(excluded.begin(), excluded.end(), grasp)) {
    excluded.insert(std::lower_bound(excluded.begin(), excluded.end(), grasp), grasp);
    return true;
  }
  return query->not_executable.insert({object, robot}).second;
}

// The kind of the segment of `action` that runs at `t`.
std::optional<SegmentKind> segmentAt(const ArmAction& action, double t) {
  for (const TrajectorySegment& segment : action.segments)
    if (!segment.points.empty() && segment.points.front().t <= t && t <= segment.points.back().t)
      return segment.kind;
  return std::nullopt;
}

// Feeds what the checker found back into the task query. A touch on the
// way to the object or with it in hand before the transport becomes an
// obstacle of that action's motion, which the plan removes first; one in
// the transport or retreat, which the executable stage planned, gives up
// that grasp for that arm.
// Returns false when there is nothing new to learn.
bool learnFromCheck(const PlanRequest& request, const PlanResult& result, TaskQuery* query) {
  bool learned = false;
  for (const PlanViolation& violation : result.check.violations) {
    if (violation.kind != ViolationKind::kObject && violation.kind != ViolationKind::kGraspedObject)
      continue;
    const ArmAction* action = violatedAction(result.execution.plan, *request.cell, violation);
    if (!action) continue;
    const int robot = request.cell->robotIndex(violation.robot);
    const auto kind = segmentAt(*action, violation.t);
    if (kind == SegmentKind::kTransport || kind == SegmentKind::kRelease ||
        kind == SegmentKind::kRetreat) {
      if (ruleOutGrasp(action->object, robot, action->grasp, query)) learned = true;
      continue;
    }
    ObjectSet& known = query->known_contacts[{action->object, robot}];
    for (const std::string& id : violation.objects) {
      const int object = request.objectIndex(id);
      if (object < 0 || object == action->object || known.contains(object)) continue;
      known.insert(object);
      learned = true;
    }
  }
  return learned;
}

// Two targets the task graph gave to the same arm (the search stops at
// the first solution, which may use one arm for both): the one left
// unscheduled is pinned to an arm that does not hold the other, so that
// the graph is searched deeper for that arm. False when there is none.
bool pinToAnotherArm(const PlanResult& result, TaskQuery* query, std::set<int>* pinned) {
  const int object = result.execution.failed_object;
  for (std::size_t t = 0; t < query->target_objects.size(); ++t) {
    if (query->target_objects[t] != object || query->target_robots[t] >= 0) continue;
    for (const TaskAction& action : result.tasks.actions) {
      if (action.object != object) continue;
      for (int r = 0; r < static_cast<int>(query->starts.size()); ++r) {
        if (std::find(action.capable.begin(), action.capable.end(), r) != action.capable.end())
          continue;
        query->target_robots[t] = r;
        pinned->insert(object);
        return true;
      }
    }
  }
  return false;
}

// Each delivered target's place: in request order, its first place clear
// of the fixed geometry, of every object where it stands and of the places
// taken before it, into query->places. A target left without one stays where
// it is: no arm takes it away for another's sake (it would be thrown out
// with the obstacles). A grasp by which an arm cannot put the object down at
// its place, and back off as it came in, clear of the fixed geometry, of the
// objects on the table and of the places taken, is no way to deliver it:
// asked around from the start (an arm with none is Null for it). Returns the
// targets left without a place.
std::set<int> assignPlaces(const PlanRequest& request, const CollisionWorld& world,
                           PlanningCaches& caches, const Termination& termination,
                           TaskQuery* query) {
  std::set<int> no_place;
  std::vector<PlacedObject> taken;
  for (const Target& target : request.targets) {
    if (target.places.empty()) continue;
    const int object = request.objectIndex(target.object);
    for (const Pose& X_WO : target.places) {
      if (termination.shouldStop()) break;
      if (!world.objectFitsAt(object, X_WO, taken)) continue;
      query->places[object] = X_WO;
      taken.push_back(PlacedObject{object, X_WO, false});
      break;
    }
    if (query->places.count(object) == 0) no_place.insert(object);
  }
  const int robots = static_cast<int>(request.cell->robots.size());
  for (int object : no_place)
    for (int r = 0; r < robots; ++r) query->not_executable.insert({object, r});
  for (const auto& [placed_object, X_WO] : query->places) {
    // A lambda below needs it, and C++17 lambdas capture no structured binding.
    const int object = placed_object;
    ObjectSet others(world.objectCount());
    for (int i = 0; i < world.objectCount(); ++i)
      if (i != object && world.object(i).movable) others.insert(i);
    std::vector<PlacedObject> other_places;
    for (const PlacedObject& put : taken)
      if (put.object != object) other_places.push_back(put);
    for (int r = 0; r < robots; ++r) {
      const RobotModel& model = request.cell->robots[r];
      const ArmKinematics kinematics(model.chain, IkOptions{}, &caches.kinematics);
      RobotCheckOptions around;
      around.present = &others;
      around.placed = &other_places;
      auto clear = [&](const Eigen::VectorXd& q, std::optional<HeldObject> held) {
        around.held = std::move(held);
        const RobotContacts contacts = world.checkRobot(r, q, around);
        return contacts.valid() && contacts.removable.empty();
      };
      // Where the tip lets go, and backs off to, follows from the grasp.
      auto delivers = [&](const Grasp& grasp, const Pose& X_B_release) {
        const HeldObject held{object, grasp.X_OG.inverse()};
        for (const Eigen::VectorXd& q : kinematics.solve(X_B_release * grasp.X_OG)) {
          if (!clear(q, held)) continue;
          const auto backed_off = kinematics.solveOnBranch(X_B_release * grasp.X_OPre, q);
          if (backed_off && clear(*backed_off, std::nullopt)) return true;
        }
        return false;
      };
      const Pose X_B_release = model.X_WB.inverse() * releasePoseAbove(X_WO);
      std::vector<int> unplaceable;
      const std::vector<Grasp>& grasps = query->grasps[object];
      for (std::size_t g = 0; g < grasps.size() && !termination.shouldStop(); ++g)
        if (!delivers(grasps[g], X_B_release)) unplaceable.push_back(static_cast<int>(g));
      if (unplaceable.size() == grasps.size()) query->not_executable.insert({object, r});
      if (!unplaceable.empty()) query->unplaceable_grasps[{object, r}] = std::move(unplaceable);
    }
  }
  return no_place;
}

}  // namespace

PlanResult solvePlan(const PlanRequest& request, const Termination& termination,
                     PlanningCaches& caches) {
  const auto started = std::chrono::steady_clock::now();
  if (!request.cell) throw std::invalid_argument("plan request without a cell");
  StageTimes stages;
  const StageRecording recording(&stages);
  std::optional<StageScope> setup(Stage::kSetup);
  const Cell& cell = *request.cell;
  // Each arm plans around the other standing at home, where it waits.
  CollisionWorldOptions world_options;
  world_options.park_other_robots = true;
  world_options.self_collision = &caches.self_collision;
  const CollisionWorld world(cell, request.objects, world_options);
  auto planner = makeMotionPlanner(request.options.planner, cell, world, caches);
  MemoizedPlanner memo(*planner);

  TaskQuery query;
  for (const RobotModel& robot : cell.robots) query.starts.push_back(robot.home);
  AutoGraspOptions grasp_options;
  grasp_options.count = request.options.grasps_per_object;
  for (const SceneObject& object : request.objects)
    query.grasps.push_back(graspsOf(object, grasp_options));
  for (const Target& target : request.targets) {
    const int object = request.objectIndex(target.object);
    if (object < 0) throw std::invalid_argument("target names unknown object " + target.object);
    query.target_objects.push_back(object);
    query.target_robots.push_back(target.robot ? cell.robotIndex(*target.robot) : -1);
  }
  const std::set<int> no_place = assignPlaces(request, world, caches, termination, &query);
  query.seed = request.options.seed;
  query.alternatives = request.options.alternatives;
  query.concurrent_arms = request.options.concurrent_arms;
  setup.reset();

  PlanResult result;
  result.planner = planner->name();
  const int robots = static_cast<int>(cell.robots.size());
  double check_time_s = 0.0;
  std::set<int> pinned;                // targets pinned to another arm after no_free_arm
  std::set<int> abandoned = no_place;  // targets no arm (or no place) is left for
  // What every round's task graph cost: the last one's graph, all rounds' work.
  std::vector<int> paths(robots, 0);
  std::vector<double> planning_time_s(robots, 0.0);
  std::vector<double> query_time_s;
  long collision_checks = 0;
  long collision_checks_ahead = 0;
  int alternative_queries = 0;
  // Transports and retreats asked again (the plain schedule after the
  // compacted, each checker round) are answered from here.
  FreeMotionMemo free_motions;
  for (int round = 1;; ++round) {
    // The targets still asked for: not those no arm is left for.
    TaskQuery asked = query;
    asked.target_objects.clear();
    asked.target_robots.clear();
    for (std::size_t t = 0; t < query.target_objects.size(); ++t) {
      if (abandoned.count(query.target_objects[t])) continue;
      asked.target_objects.push_back(query.target_objects[t]);
      asked.target_robots.push_back(query.target_robots[t]);
    }
    {
      const StageScope stage(Stage::kTaskGraph);
      result.tasks = planTasks(asked, memo, robots, termination);
    }
    // Told in request order: those given up, and those pinned to another
    // arm that cannot have them, are reachable only by an arm that holds
    // another target.
    std::vector<TargetOutcome> outcomes;
    for (int object : query.target_objects) {
      TargetOutcome outcome;
      outcome.object = object;
      outcome.reason = TargetFailure::kNoFreeArm;
      for (const TargetOutcome& planned : result.tasks.targets)
        if (planned.object == object) outcome = planned;
      if (!outcome.solved && pinned.count(object) && outcome.reason != TargetFailure::kTimeLimit) {
        outcome.reason = TargetFailure::kNoFreeArm;
        outcome.blocking.clear();
      }
      if (no_place.count(object)) outcome.reason = TargetFailure::kNoFreePlace;
      outcomes.push_back(std::move(outcome));
    }
    result.tasks.targets = std::move(outcomes);
    for (int r = 0; r < robots; ++r) {
      paths[r] += result.tasks.paths[r];
      planning_time_s[r] += result.tasks.planning_time_s[r];
    }
    query_time_s.insert(query_time_s.end(), result.tasks.query_time_s.begin(),
                        result.tasks.query_time_s.end());
    collision_checks += result.tasks.collision_checks;
    collision_checks_ahead += result.tasks.collision_checks_ahead;
    alternative_queries += result.tasks.alternative_queries;
    result.rounds = round;
    result.timed_out = false;
    for (const TargetOutcome& target : result.tasks.targets)
      if (!target.solved && target.reason == TargetFailure::kTimeLimit) result.timed_out = true;
    makeExecutable(request, world, termination, robots, &free_motions, &caches.kinematics, &result);
    if (result.execution.reason == ExecutionFailure::kTimeLimit) result.timed_out = true;
    result.checked = false;
    result.check = PlanCheckReport{};
    if (result.execution.reason == ExecutionFailure::kNoFreeArm && round <= kCheckRounds) {
      if (pinToAnotherArm(result, &query, &pinned)) continue;
      // Every arm that could take it holds another target: plan the rest.
      if (result.execution.failed_object >= 0 &&
          abandoned.insert(result.execution.failed_object).second)
        continue;
    }
    // An action the executable stage cannot realise (no transport, no
    // retreat, an arm that runs into the other standing still): its grasp
    // is given up for that arm, then the arm for that object, and the graph
    // solved again.
    const ExecutionOutcome& built = result.execution;
    if ((built.reason == ExecutionFailure::kNoTransport ||
         built.reason == ExecutionFailure::kNoRetreat ||
         built.reason == ExecutionFailure::kArmConflict) &&
        built.failed_robot >= 0 && round <= kCheckRounds) {
      // An arm that runs into the other standing still with its target (held
      // where it was lifted, or at home) is not helped by another grasp of
      // its own: the holding is what is in the way. That target's grasp is
      // given up for the arm that holds it, so that the other arm, or
      // another grasp, takes it.
      const bool held_in_the_way = built.reason == ExecutionFailure::kArmConflict &&
                                   built.blocking_object >= 0 && built.blocking_robot >= 0;
      const int object = held_in_the_way ? built.blocking_object : built.failed_object;
      const int robot = held_in_the_way ? built.blocking_robot : built.failed_robot;
      int grasp = -1;
      for (const TaskAction& action : result.tasks.actions)
        if (action.object == object && action.way[robot] >= 0)
          grasp = result.tasks.motion(action, robot).grasp;
      if (ruleOutGrasp(object, robot, grasp, &query)) continue;
    }
    if (!result.execution.executable || result.execution.plan.steps.empty()) break;
    // The checker shares only the collision world and the kinematics with
    // the planners: what their sampling stepped over, it sees.
    PlanCheckOptions check_options;
    check_options.self_collision = &caches.self_collision;
    for (const TargetOutcome& target : result.tasks.targets)
      if (target.solved) check_options.held_targets.push_back(request.objects[target.object].id);
    const auto check_started = std::chrono::steady_clock::now();
    {
      const StageScope stage(Stage::kCheck);
      result.check = checkPlan(request, result.execution.plan, check_options);
    }
    check_time_s += secondsSince(check_started);
    result.checked = true;
    if (result.check.ok() || round > kCheckRounds || termination.shouldStop()) break;
    if (!learnFromCheck(request, result, &query)) break;
  }
  result.tasks.paths = paths;
  result.tasks.planning_time_s = planning_time_s;
  result.tasks.query_time_s = std::move(query_time_s);
  result.tasks.collision_checks = collision_checks;
  result.tasks.collision_checks_ahead = collision_checks_ahead;
  result.tasks.alternative_queries = alternative_queries;
  result.check_time_s = check_time_s;
  result.memo_hits = memo.hits();
  result.total_time_s = secondsSince(started);
  setup.reset();
  result.stages = stages;  // what the recording has so far: all but this line
  return result;
}

}  // namespace reachgraph
