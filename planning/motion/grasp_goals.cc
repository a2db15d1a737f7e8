#include "planning/motion/grasp_goals.h"

#include <algorithm>
#include <cmath>

#include "planning/motion/path_checks.h"
#include "planning/scene/grasps.h"

namespace reachgraph {

namespace {

// From q, whose tip is at X_B (the base frame), the tip `height` straight
// up in the world, whatever the base's tilt: waypoints, q first.
std::optional<std::vector<Eigen::VectorXd>> straightUpFrom(const RobotModel& model,
                                                           const ArmKinematics& kinematics,
                                                           const Eigen::VectorXd& q,
                                                           const Pose& X_B, double height) {
  return kinematics.straightMove(q, X_B,
                                 model.X_WB.inverse().linear() * Eigen::Vector3d(0.0, 0.0, height));
}

// The lift from the grasp at X_BG (the base frame), into goal->lift.
bool planLiftFrom(const RobotModel& model, const ArmKinematics& kinematics, const Pose& X_BG,
                  GraspGoal* goal) {
  std::optional<std::vector<Eigen::VectorXd>> lift =
      straightUpFrom(model, kinematics, goal->q_grasp, X_BG, kLiftHeight);
  if (!lift) {
    goal->lift.clear();
    return false;
  }
  goal->lift = std::move(*lift);
  return true;
}

}  // namespace

bool planApproach(const RobotModel& model, const ArmKinematics& kinematics,
                  const SceneObject& object, const Grasp& grasp, GraspGoal* goal) {
  const Pose X_BW = model.X_WB.inverse();
  std::optional<std::vector<Eigen::VectorXd>> approach =
      kinematics.straightLine(goal->q_pre, X_BW * object.X_WO * grasp.X_OPre, goal->q_grasp,
                              X_BW * object.X_WO * grasp.X_OG);
  if (!approach) {
    goal->approach.clear();
    return false;
  }
  goal->approach = std::move(*approach);
  return true;
}

std::optional<std::vector<Eigen::VectorXd>> planStraightUp(const RobotModel& model,
                                                           const ArmKinematics& kinematics,
                                                           const Eigen::VectorXd& q,
                                                           double height) {
  return straightUpFrom(model, kinematics, q, model.chain.tipPose(q), height);
}

bool planLift(const RobotModel& model, const ArmKinematics& kinematics, GraspGoal* goal) {
  if (goal->q_grasp.size() == 0) return false;
  return planLiftFrom(model, kinematics, model.chain.tipPose(goal->q_grasp), goal);
}

GraspGoalSet computeGraspGoals(const CollisionWorld& world, int robot, const RobotModel& model,
                               const ArmKinematics& kinematics, const SceneObject& object,
                               int object_index, const std::vector<Grasp>& grasps,
                               const ObjectSet* present, const GraspGoalOptions& goal_options) {
  GraspGoalSet out;
  const Pose X_BW = model.X_WB.inverse();
  RobotCheckOptions options;
  options.present = present;
  options.grasp_object = object_index;
  options.list_removable = false;  // the planner's question, asked later of what it keeps
  auto checkEnd = [&](const Eigen::VectorXd& q) {
    return goal_options.check ? goal_options.check(q) : world.checkRobot(robot, q, options);
  };
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    if (goal_options.stop && goal_options.stop()) break;
    const Pose X_BG = X_BW * object.X_WO * grasps[g].X_OG;
    const Pose X_BPre = X_BW * object.X_WO * grasps[g].X_OPre;
    const std::vector<Eigen::VectorXd> grasp_solutions = kinematics.solve(X_BG);
    out.ik_solutions += static_cast<int>(grasp_solutions.size());
    if (grasp_solutions.empty()) continue;
    for (const Eigen::VectorXd& q_grasp : grasp_solutions) {
      const RobotContacts at_grasp = checkEnd(q_grasp);
      ++out.checks;
      if (!at_grasp.valid() || at_grasp.grasp_object_by_arm) continue;
      // The pre-grasp on the grasp's branch, 10 cm back: asked only of a
      // grasp that can be used.
      const std::optional<Eigen::VectorXd> q_pre = kinematics.solveOnBranch(X_BPre, q_grasp);
      if (!q_pre) continue;
      const RobotContacts at_pre = checkEnd(*q_pre);
      ++out.checks;
      if (!at_pre.valid() || at_pre.grasp_object_by_arm || at_pre.grasp_object_by_hand) continue;
      GraspGoal goal;
      goal.grasp = static_cast<int>(g);
      goal.q_pre = *q_pre;
      goal.q_grasp = q_grasp;
      if (goal_options.lines && (!planApproach(model, kinematics, object, grasps[g], &goal) ||
                                 !planLiftFrom(model, kinematics, X_BG, &goal)))
        continue;
      out.goals.push_back(std::move(goal));
    }
  }
  return out;
}

HeldObject heldAtGrasp(const RobotModel& model, const SceneObject& object, int object_index,
                       const Eigen::VectorXd& q_grasp) {
  const Pose X_WT = model.X_WB * model.chain.tipPose(q_grasp);
  return HeldObject{object_index, X_WT.inverse() * object.X_WO};
}

std::optional<ObjectSet> checkLift(const CollisionWorld& world, int robot, const RobotModel& model,
                                   const SceneObject& object, int object_index,
                                   const GraspGoal& goal, double resolution, long* checks) {
  ObjectSet touched(world.objectCount());
  if (goal.lift.empty()) return std::nullopt;
  const double z_grasp = (model.X_WB * model.chain.tipPose(goal.lift.front())).translation().z();
  RobotCheckOptions leaving;  // still on its support: the hand alone may touch it
  leaving.grasp_object = object_index;
  RobotCheckOptions carried;
  carried.held = heldAtGrasp(model, object, object_index, goal.q_grasp);
  auto check = [&](const Eigen::VectorXd& q) {
    const double rise = (model.X_WB * model.chain.tipPose(q)).translation().z() - z_grasp;
    const RobotContacts contacts =
        world.checkRobot(robot, q, rise < kLiftOffHeight ? leaving : carried);
    ++*checks;
    if (!contacts.valid() || contacts.grasp_object_by_arm) return false;
    touched |= contacts.removable;
    return true;
  };
  if (!check(goal.lift.front())) return std::nullopt;
  for (std::size_t i = 1; i < goal.lift.size(); ++i) {
    const Eigen::VectorXd& a = goal.lift[i - 1];
    const Eigen::VectorXd& b = goal.lift[i];
    const int steps =
        std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / resolution)));
    for (int k = 1; k <= steps; ++k) {
      if (!check(a + (b - a) * (static_cast<double>(k) / steps))) return std::nullopt;
    }
  }
  touched.erase(object_index);
  return touched;
}

}  // namespace reachgraph
