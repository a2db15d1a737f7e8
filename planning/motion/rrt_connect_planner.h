#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planning/kinematics/arm_kinematics.h"
#include "planning/motion/motion_planner.h"
#include "planning/planning_caches.h"

namespace reachgraph {

/// The paper's planner, kept as the baseline: OMPL RRT-Connect from the
/// start to each usable grasp goal in turn, with a validity checker that
/// refuses fixed geometry and self-collision and lets removable objects be
/// crossed; the path with the fewest obstacles (then the shortest) wins.
class RrtConnectPlanner : public MotionPlanner {
 public:
  /// Kinematics answers come from, and go to, `caches`.
  RrtConnectPlanner(const Cell& cell, const CollisionWorld& world,
                    PlanningCaches& caches = PlanningCaches::process());
  std::string name() const override { return "rrt_connect"; }

 protected:
  void checkRequest(const MotionRequest& request) const override;
  MotionResult planChecked(const MotionRequest& request, const Termination& termination) override;

 private:
  const Cell& cell_;
  const CollisionWorld& world_;
  std::vector<ArmKinematics> kinematics_;
};

}  // namespace reachgraph
