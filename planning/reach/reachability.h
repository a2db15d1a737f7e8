#pragma once

#include <string>
#include <vector>

#include "planning/geometry/pose.h"
#include "planning/plan_request.h"

#include <Eigen/Core>

namespace reachgraph {

/// One inverse-kinematics solution of a grasp and what the arm touches there.
struct IkSolutionReport {
  Eigen::VectorXd q;
  bool fixed_collision = false;            ///< the arm or hand hits something fixed
  bool self_collision = false;             ///< two non-adjacent links of the arm touch
  std::vector<std::string> fixed_objects;  ///< the fixed objects it hits
  std::vector<std::string> removable;      ///< every removable object it touches
  bool touches_target = false;             ///< a non-hand link touches the object being grasped
};

/// One grasp of a target for one arm.
struct GraspReport {
  int index = 0;                            ///< position in the object's grasp list
  Pose X_WG = Pose::Identity();             ///< the tip at the grasp, in the world
  std::vector<IkSolutionReport> solutions;  ///< empty: out of reach
};

/// Every grasp of one target for one arm.
struct TargetArmReport {
  std::string object;
  std::string robot;
  bool assigned = true;  ///< false when the target is pinned to the other arm
  std::string ik_solver;
  int grasps = 0;         ///< grasps tried
  int reachable = 0;      ///< grasps with at least one IK solution
  int free_of_fixed = 0;  ///< grasps with a solution clear of fixed geometry and self
  int free = 0;           ///< grasps with a solution that touches nothing at all
  std::vector<GraspReport> grasp_reports;
};

struct ReachabilityReport {
  std::vector<TargetArmReport> entries;  ///< per target, per robot, in request order
};

/// What `reachgraph check` prints: for each target and arm, the grasps, their
/// IK solutions, and which fixed and removable objects each solution touches.
ReachabilityReport checkReachability(const PlanRequest& request);

}  // namespace reachgraph
