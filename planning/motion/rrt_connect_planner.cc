#include "planning/motion/rrt_connect_planner.h"

#include <chrono>
#include <limits>

#include "planning/detail/seconds_since.h"
#include "planning/motion/grasp_goals.h"
#include "planning/motion/path_checks.h"
#include "planning/motion/path_shortcut.h"
#include "planning/motion/rrt_connect_bridge.h"

namespace reachgraph {

namespace {

using detail::secondsSince;

// Bounds one goal's RRT-Connect solve, in validity checks (about 0.1 s
// here): the paper ran each to completion; a goal that does not connect
// within this is skipped.
constexpr long kPerGoalChecks = 6000;

// One goal per grasp, its IK solution nearest the start (the paper's "a path
// for each goal configuration", one per grasp): every solution of every
// grasp would multiply the paper's 16-29 paths per arm by up to eight.
std::vector<const GraspGoal*> nearestGoalPerGrasp(const GraspGoalSet& goals,
                                                  const MotionRequest& request) {
  const Eigen::VectorXd& start = request.start;
  std::vector<const GraspGoal*> chosen;
  for (const GraspGoal& goal : goals.goals) {
    if (request.graspExcluded(goal.grasp)) continue;
    if (!chosen.empty() && chosen.back()->grasp == goal.grasp) {
      if ((goal.q_pre - start).norm() < (chosen.back()->q_pre - start).norm())
        chosen.back() = &goal;
    } else {
      chosen.push_back(&goal);
    }
  }
  return chosen;
}

}  // namespace

RrtConnectPlanner::RrtConnectPlanner(const Cell& cell, const CollisionWorld& world,
                                     PlanningCaches& caches)
    : cell_(cell), world_(world) {
  for (const RobotModel& robot : cell.robots)
    kinematics_.emplace_back(robot.chain, IkOptions{}, &caches.kinematics);
}

void RrtConnectPlanner::checkRequest(const MotionRequest& request) const {
  validateMotionRequest(request, cell_, world_);
}

MotionResult RrtConnectPlanner::planChecked(const MotionRequest& request,
                                            const Termination& termination) {
  const auto started = std::chrono::steady_clock::now();
  const RobotModel& model = cell_.robots[request.robot];

  MotionResult result;
  result.mode = SearchMode::kRrtConnect;
  result.obstacles = ObjectSet(world_.objectCount());
  RobotCheckOptions options;
  options.present = request.present;
  options.forbidden = request.forbidden;  // walls, like fixed geometry
  options.grasp_object = request.object;

  const GraspGoalSet goals = computeGraspGoals(
      world_, request.robot, model, kinematics_[request.robot], world_.object(request.object),
      request.object, request.grasps, request.present);
  result.stats.validity_checks += goals.checks;
  result.stats.goals = static_cast<int>(goals.goals.size());
  if (goals.goals.empty()) {
    result.status = MotionStatus::kUnreachable;
    result.stats.time_s = secondsSince(started);
    return result;
  }

  RrtConnectBridge bridge(
      model.chain,
      [&](const Eigen::VectorXd& q) {
        const RobotContacts contacts = world_.checkRobot(request.robot, q, options);
        return contacts.valid() && !contacts.grasp_object_by_arm && !contacts.grasp_object_by_hand;
      },
      request.seed);

  const SegmentCheck at_start =
      checkSegment(world_, request.robot, request.start, request.start, options,
                   GraspObjectRule::kUntouchable, kMotionResolution);
  result.stats.validity_checks += at_start.checks;
  if (!at_start.valid) {
    result.status = MotionStatus::kBlockedByFixed;
    result.stats.time_s = secondsSince(started);
    return result;
  }

  double best_length = std::numeric_limits<double>::infinity();
  bool stopped = false;
  for (const GraspGoal* candidate : nearestGoalPerGrasp(goals, request)) {
    const GraspGoal& goal = *candidate;
    if (termination.shouldStop()) {
      stopped = true;
      break;
    }
    const auto connected = bridge.connect(request.start, goal.q_pre, kPerGoalChecks, termination);
    ++result.stats.paths;
    if (!connected) continue;
    std::vector<Eigen::VectorXd> path = *connected;

    SegmentCheck swept = checkPath(world_, request.robot, path, options,
                                   GraspObjectRule::kUntouchable, kMotionResolution);
    // The approach is short and final: checked densely at once.
    const SegmentCheck approach = checkPath(world_, request.robot, goal.approach, options,
                                            GraspObjectRule::kHandOnly, kDenseResolution);
    result.stats.validity_checks += swept.checks + approach.checks;
    if (!swept.valid || !approach.valid) continue;
    long lift_checks = 0;
    std::optional<ObjectSet> lifted =
        checkLift(world_, request.robot, model, world_.object(request.object), request.object, goal,
                  kDenseResolution, &lift_checks);
    result.stats.validity_checks += lift_checks;
    if (lifted) lifted = request.obstaclesAmong(*lifted);
    if (!lifted) continue;
    ObjectSet obstacles = swept.obstacles;
    obstacles |= approach.obstacles;
    obstacles |= *lifted;
    // Shorten without adding any object to SO, then check densely.
    std::vector<Eigen::VectorXd> shortened = path;
    result.stats.validity_checks +=
        shortcutPath(world_, request.robot, options, obstacles, &shortened);
    const SegmentCheck dense =
        checkPath(world_, request.robot, shortened, options, GraspObjectRule::kUntouchable,
                  kDenseResolution, &obstacles);
    result.stats.validity_checks += dense.checks;
    if (dense.valid)
      path = std::move(shortened);
    else {
      const SegmentCheck dense_raw = checkPath(world_, request.robot, path, options,
                                               GraspObjectRule::kUntouchable, kDenseResolution);
      result.stats.validity_checks += dense_raw.checks;
      if (!dense_raw.valid) continue;
      obstacles |= dense_raw.obstacles;
    }
    const double length = pathLength(path) + pathLength(goal.approach);
    const int size = obstacles.size();
    if (result.grasp < 0 || size < result.obstacles.size() ||
        (size == result.obstacles.size() && length < best_length)) {
      result.grasp = goal.grasp;
      result.obstacles = obstacles;
      best_length = length;
      result.path = MotionPath::through(path, goal.approach, goal.lift);
    }
  }
  result.stats.validity_checks += bridge.checks();
  result.stats.time_s = secondsSince(started);
  if (result.grasp >= 0) {
    result.status = MotionStatus::kFound;
  } else {
    result.status = stopped || termination.shouldStop() ? MotionStatus::kTimeLimit
                                                        : MotionStatus::kBlockedByFixed;
  }
  return result;
}

}  // namespace reachgraph
