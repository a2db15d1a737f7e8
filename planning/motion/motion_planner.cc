#include "planning/motion/motion_planner.h"

#include "planning/motion/min_removal_planner.h"
#include "planning/motion/rrt_connect_planner.h"

namespace reachgraph {

std::unique_ptr<MotionPlanner> makeMotionPlanner(PlannerKind kind, const Cell& cell, const CollisionWorld& world) {
  if (kind == PlannerKind::kRrtConnect) return std::make_unique<RrtConnectPlanner>(cell, world);
  return std::make_unique<MinRemovalPlanner>(cell, world);
}

}  // namespace reachgraph
