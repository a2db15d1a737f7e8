#include "planning/motion/motion_planner.h"

#include <stdexcept>

#include "planning/motion/min_removal_planner.h"
#include "planning/motion/rrt_connect_planner.h"

namespace reachgraph {

void validateMotionRequest(const MotionRequest& request, const Cell& cell, const CollisionWorld& world) {
  if (request.robot < 0 || request.robot >= static_cast<int>(cell.robots.size()))
    throw std::invalid_argument("motion request for an unknown robot");
  if (request.object < 0 || request.object >= world.objectCount())
    throw std::invalid_argument("motion request for an unknown object");
  if (request.start.size() != cell.robots[request.robot].chain.dof())
    throw std::invalid_argument("start configuration has the wrong size");
}

std::unique_ptr<MotionPlanner> makeMotionPlanner(PlannerKind kind, const Cell& cell, const CollisionWorld& world) {
  if (kind == PlannerKind::kRrtConnect) return std::make_unique<RrtConnectPlanner>(cell, world);
  return std::make_unique<MinRemovalPlanner>(cell, world);
}

}  // namespace reachgraph
