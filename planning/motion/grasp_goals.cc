#include "planning/motion/grasp_goals.h"

#include <limits>

namespace reachgraph {

namespace {

// Joint interpolation between two IK solutions moves the tip off the straight
// line only slightly over a 10 cm approach; split where it strays further.
constexpr double kLineTolerance = 0.001;      // m
constexpr double kAngleTolerance = 0.005;     // rad
constexpr double kSameBranchJump = 0.5;       // rad: a larger jump is another IK branch
constexpr int kMaxDepth = 6;

Pose interpolate(const Pose& a, const Pose& b, double t) {
  Pose out = Pose::Identity();
  out.translation() = a.translation() + t * (b.translation() - a.translation());
  out.linear() = Eigen::Quaterniond(a.linear()).slerp(t, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return out;
}

const Eigen::VectorXd* nearest(const std::vector<Eigen::VectorXd>& solutions, const Eigen::VectorXd& q) {
  const Eigen::VectorXd* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const auto& s : solutions) {
    const double distance = (s - q).cwiseAbs().maxCoeff();
    if (distance < best_distance) best_distance = distance, best = &s;
  }
  return best_distance <= kSameBranchJump ? best : nullptr;
}

// Appends waypoints after qa up to and including qb so the tip follows the
// line X_a -> X_b. False when the line leaves the IK branch.
bool straightLine(const KinematicChain& chain, const InverseKinematics& ik, const Eigen::VectorXd& qa,
                  const Pose& X_a, const Eigen::VectorXd& qb, const Pose& X_b, int depth,
                  std::vector<Eigen::VectorXd>* out) {
  const Eigen::VectorXd qm = 0.5 * (qa + qb);
  const Pose X_m = interpolate(X_a, X_b, 0.5);
  const Pose X_reached = chain.tipPose(qm);
  if (translationDistance(X_m, X_reached) <= kLineTolerance && rotationDistance(X_m, X_reached) <= kAngleTolerance) {
    out->push_back(qb);
    return true;
  }
  if (depth >= kMaxDepth) return false;
  const std::vector<Eigen::VectorXd> solutions = ik.solve(X_m);
  const Eigen::VectorXd* on_line = nearest(solutions, qm);
  if (!on_line) return false;
  const Eigen::VectorXd q_line = *on_line;
  return straightLine(chain, ik, qa, X_a, q_line, X_m, depth + 1, out) &&
         straightLine(chain, ik, q_line, X_m, qb, X_b, depth + 1, out);
}

}  // namespace

GraspGoalSet computeGraspGoals(const CollisionWorld& world, int robot, const RobotModel& model,
                               const InverseKinematics& ik, const SceneObject& object, int object_index,
                               const std::vector<Grasp>& grasps, const ObjectSet* present) {
  GraspGoalSet out;
  const Pose X_BW = model.X_WB.inverse();
  RobotCheckOptions options;
  options.present = present;
  options.grasp_object = object_index;
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    const Pose X_BG = X_BW * object.X_WO * grasps[g].X_OG;
    const Pose X_BPre = X_BW * object.X_WO * grasps[g].X_OPre;
    const std::vector<Eigen::VectorXd> grasp_solutions = ik.solve(X_BG);
    out.ik_solutions += static_cast<int>(grasp_solutions.size());
    if (grasp_solutions.empty()) continue;
    const std::vector<Eigen::VectorXd> pre_solutions = ik.solve(X_BPre);
    for (const Eigen::VectorXd& q_grasp : grasp_solutions) {
      const RobotContacts at_grasp = world.checkRobot(robot, q_grasp, options);
      ++out.checks;
      if (!at_grasp.valid() || at_grasp.grasp_object_by_arm) continue;
      const Eigen::VectorXd* q_pre = nearest(pre_solutions, q_grasp);
      if (!q_pre) continue;
      const RobotContacts at_pre = world.checkRobot(robot, *q_pre, options);
      ++out.checks;
      if (!at_pre.valid() || at_pre.grasp_object_by_arm || at_pre.grasp_object_by_hand) continue;
      GraspGoal goal;
      goal.grasp = static_cast<int>(g);
      goal.q_pre = *q_pre;
      goal.approach.push_back(*q_pre);
      if (!straightLine(model.chain, ik, *q_pre, X_BPre, q_grasp, X_BG, 0, &goal.approach)) continue;
      out.goals.push_back(std::move(goal));
    }
  }
  return out;
}

}  // namespace reachgraph
