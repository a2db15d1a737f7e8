#include "planning/motion/motion_planner.h"

#include <stdexcept>

#include "planning/motion/grasp_goals.h"
#include "planning/motion/min_removal_planner.h"
#include "planning/motion/path_checks.h"
#include "planning/motion/rrt_connect_planner.h"

namespace reachgraph {

MotionResult MotionPlanner::plan(const MotionRequest& request, const Termination& termination) {
  checkRequest(request);
  if (termination.shouldStop()) {
    MotionResult stopped;
    stopped.status = MotionStatus::kTimeLimit;
    return stopped;
  }
  return planChecked(request, termination);
}

std::optional<long> MotionPlanner::prepare(const MotionRequest& request,
                                           const std::function<bool()>& stop) {
  checkRequest(request);
  return prepareChecked(request, stop);
}

std::optional<ObjectSet> MotionRequest::obstaclesAmong(ObjectSet touched) const {
  if (present) touched &= *present;
  if (forbidden && touched.intersects(*forbidden)) return std::nullopt;
  return touched;
}

MotionPath MotionPath::through(std::vector<Eigen::VectorXd> way_in,
                               const std::vector<Eigen::VectorXd>& approach,
                               std::vector<Eigen::VectorXd> lift) {
  MotionPath path;
  path.way_in = std::move(way_in);
  path.approach = {path.way_in.back()};
  path.approach.insert(path.approach.end(), approach.begin() + 1, approach.end());
  path.lift = std::move(lift);
  return path;
}

void validateMotionRequest(const MotionRequest& request, const Cell& cell,
                           const CollisionWorld& world) {
  if (request.robot < 0 || request.robot >= static_cast<int>(cell.robots.size()))
    throw std::invalid_argument("motion request for an unknown robot");
  if (request.object < 0 || request.object >= world.objectCount())
    throw std::invalid_argument("motion request for an unknown object");
  if (request.start.size() != cell.robots[request.robot].chain.dof())
    throw std::invalid_argument("start configuration has the wrong size");
}

std::optional<ObjectSet> recheckMotion(const CollisionWorld& world, const Cell& cell,
                                       const MotionRequest& request, const MotionResult& result,
                                       double resolution) {
  if (result.status != MotionStatus::kFound || !result.path.complete()) return std::nullopt;
  RobotCheckOptions options;
  options.present = request.present;
  options.grasp_object = request.object;
  const SegmentCheck way = checkPath(world, request.robot, result.path.way_in, options,
                                     GraspObjectRule::kUntouchable, resolution);
  GraspGoal goal;
  goal.approach = result.path.approach;
  goal.q_grasp = result.path.grasp();
  goal.lift = result.path.lift;
  const SegmentCheck approach = checkPath(world, request.robot, goal.approach, options,
                                          GraspObjectRule::kHandOnly, resolution);
  long checks = 0;
  std::optional<ObjectSet> lifted =
      checkLift(world, request.robot, cell.robots.at(request.robot), world.object(request.object),
                request.object, goal, resolution, &checks);
  if (!way.valid || !approach.valid || !lifted) return std::nullopt;
  if (request.present) *lifted &= *request.present;
  ObjectSet all = way.obstacles;
  all |= approach.obstacles;
  all |= *lifted;
  return all;
}

std::unique_ptr<MotionPlanner> makeMotionPlanner(PlannerKind kind, const Cell& cell,
                                                 const CollisionWorld& world,
                                                 PlanningCaches& caches) {
  if (kind == PlannerKind::kRrtConnect)
    return std::make_unique<RrtConnectPlanner>(cell, world, caches);
  return std::make_unique<MinRemovalPlanner>(cell, world, MinRemovalOptions{}, caches);
}

}  // namespace reachgraph
