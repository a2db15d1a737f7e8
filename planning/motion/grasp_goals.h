#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/kinematics/arm_kinematics.h"
#include "planning/robot/robot_model.h"
#include "planning/scene/scene_object.h"

#include <Eigen/Core>

namespace reachgraph {

/// One way to finish a grasp: the arm at the pre-grasp, then a straight
/// Cartesian line of the tip to the grasp.
struct GraspGoal {
  int grasp = -1;                         ///< index into the grasp list
  Eigen::VectorXd q_pre;                  ///< the arm at the pre-grasp
  Eigen::VectorXd q_grasp;                ///< the arm at the grasp
  std::vector<Eigen::VectorXd> approach;  ///< q_pre ... q_grasp, the tip on a straight line
  std::vector<Eigen::VectorXd> lift;      ///< q_grasp ... the tip kLiftHeight straight up
};

struct GraspGoalSet {
  std::vector<GraspGoal> goals;
  int ik_solutions = 0;  ///< grasp IK solutions found, usable or not
  long checks = 0;
};

struct GraspGoalOptions {
  /// Make each goal's approach and lift now. False leaves them empty for
  /// planApproach and planLift to make when a planner first needs them; a
  /// goal whose line cannot be made is then unusable, as it would have been
  /// left out.
  bool lines = true;
  /// How each end is checked, instead of world.checkRobot with the goal's
  /// options (present, the object as grasp object, no removable listed): a
  /// planner that keeps what configurations touch answers from that. It
  /// must answer as the world would; where it returns invalid, only
  /// valid() is read.
  std::function<RobotContacts(const Eigen::VectorXd& q)> check;
  /// Asked before each grasp: true ends the set there, with the goals of
  /// the grasps before (work done ahead, which may be cut short).
  std::function<bool()> stop;
};

/// Every usable goal for grasping `object` (scene index `object_index`):
/// each IK solution of each grasp whose grasp and pre-grasp configurations
/// are clear of fixed geometry and of the arm itself, where no arm body but
/// the hand touches the object, and the pre-grasp touches it not at all.
/// The approach is checked against removable objects later, by the planner.
GraspGoalSet computeGraspGoals(const CollisionWorld& world, int robot, const RobotModel& model,
                               const ArmKinematics& kinematics, const SceneObject& object,
                               int object_index, const std::vector<Grasp>& grasps,
                               const ObjectSet* present, const GraspGoalOptions& goal_options = {});

/// Makes goal->approach: the tip on the straight line from the pre-grasp to
/// the grasp of `grasp` on `object`, on the grasp's IK branch. False when
/// there is no such line.
bool planApproach(const RobotModel& model, const ArmKinematics& kinematics,
                  const SceneObject& object, const Grasp& grasp, GraspGoal* goal);

/// Makes goal->lift: the tip kLiftHeight straight up in the world from the
/// grasp, on the grasp's IK branch. False when there is no such line.
bool planLift(const RobotModel& model, const ArmKinematics& kinematics, GraspGoal* goal);

/// The tip `height` m further straight up in the world from `q`, on q's IK
/// branch: joint waypoints, q first. nullopt when there is no such line.
std::optional<std::vector<Eigen::VectorXd>> planStraightUp(const RobotModel& model,
                                                           const ArmKinematics& kinematics,
                                                           const Eigen::VectorXd& q, double height);

/// The object held in the hand as the arm grasps it at `q_grasp`.
HeldObject heldAtGrasp(const RobotModel& model, const SceneObject& object, int object_index,
                       const Eigen::VectorXd& q_grasp);

/// What the lift of `goal` passes through: every removable object the arm or
/// the held object touches (all objects present), or nullopt when the lift
/// hits something fixed, the arm itself, or the object with another body
/// than the hand. Checked every `resolution` rad; below kLiftOffHeight the
/// object still stands where it was.
std::optional<ObjectSet> checkLift(const CollisionWorld& world, int robot, const RobotModel& model,
                                   const SceneObject& object, int object_index,
                                   const GraspGoal& goal, double resolution, long* checks);

}  // namespace reachgraph
