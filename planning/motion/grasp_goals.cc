#include "planning/motion/grasp_goals.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/kinematics/newton_steps.h"
#include "planning/motion/path_checks.h"
#include "planning/scene/grasps.h"

namespace reachgraph {

namespace {

// Joint interpolation between two IK solutions moves the tip off the straight
// line only slightly over a 10 cm approach; split where it strays further.
constexpr double kLineTolerance = 0.001;      // m
constexpr double kAngleTolerance = 0.005;     // rad
constexpr double kSameBranchJump = 0.5;       // rad: a larger jump is another IK branch
constexpr int kMaxDepth = 6;
constexpr int kNewtonSteps = 4;
constexpr double kOnLinePrecision = 1e-10;  // pose error norm (m and rad) a waypoint must reach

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

// The solution for X_BT on the branch of `seed`, a configuration that
// nearly reaches it (a line's midpoint, a grasp 10 cm below a lift): Newton
// steps from the seed land there at a fraction of a closed-form solve,
// which is the fallback.
std::optional<Eigen::VectorXd> solveOnBranch(const KinematicChain& chain, const InverseKinematics& ik,
                                             const Pose& X_BT, const Eigen::VectorXd& seed) {
  Eigen::VectorXd q = seed;
  if (newtonSteps(chain, X_BT, kNewtonSteps, &q) <= kOnLinePrecision && chain.withinLimits(q) &&
      (q - seed).cwiseAbs().maxCoeff() <= kSameBranchJump)
    return q;
  const std::vector<Eigen::VectorXd> solutions = ik.solve(X_BT);
  const Eigen::VectorXd* solution = nearest(solutions, seed);
  if (!solution) return std::nullopt;
  return *solution;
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
  const std::optional<Eigen::VectorXd> on_line = solveOnBranch(chain, ik, X_m, qm);
  if (!on_line) return false;
  const Eigen::VectorXd q_line = *on_line;
  return straightLine(chain, ik, qa, X_a, q_line, X_m, depth + 1, out) &&
         straightLine(chain, ik, q_line, X_m, qb, X_b, depth + 1, out);
}

// From q, whose tip is at X_B (the base frame), the tip `height` straight
// up in the world, whatever the base's tilt: waypoints appended to *out
// after q.
bool straightUpFrom(const RobotModel& model, const InverseKinematics& ik, const Eigen::VectorXd& q, const Pose& X_B,
                    double height, std::vector<Eigen::VectorXd>* out) {
  Pose X_BUp = X_B;
  X_BUp.translation() += model.X_WB.inverse().linear() * Eigen::Vector3d(0.0, 0.0, height);
  const std::optional<Eigen::VectorXd> q_up = solveOnBranch(model.chain, ik, X_BUp, q);
  return q_up && straightLine(model.chain, ik, q, X_B, *q_up, X_BUp, 0, out);
}

// The lift from the grasp at X_BG (the base frame), appended to goal->lift.
bool planLiftFrom(const RobotModel& model, const InverseKinematics& ik, const Pose& X_BG, GraspGoal* goal) {
  goal->lift = {goal->q_grasp};
  if (straightUpFrom(model, ik, goal->q_grasp, X_BG, kLiftHeight, &goal->lift)) return true;
  goal->lift.clear();
  return false;
}

}  // namespace

bool planApproach(const RobotModel& model, const InverseKinematics& ik, const SceneObject& object,
                  const Grasp& grasp, GraspGoal* goal) {
  const Pose X_BW = model.X_WB.inverse();
  goal->approach = {goal->q_pre};
  if (straightLine(model.chain, ik, goal->q_pre, X_BW * object.X_WO * grasp.X_OPre, goal->q_grasp,
                   X_BW * object.X_WO * grasp.X_OG, 0, &goal->approach))
    return true;
  goal->approach.clear();
  return false;
}

std::optional<std::vector<Eigen::VectorXd>> planStraightUp(const RobotModel& model, const InverseKinematics& ik,
                                                           const Eigen::VectorXd& q, double height) {
  std::vector<Eigen::VectorXd> path = {q};
  if (!straightUpFrom(model, ik, q, model.chain.tipPose(q), height, &path)) return std::nullopt;
  return path;
}

bool planLift(const RobotModel& model, const InverseKinematics& ik, GraspGoal* goal) {
  if (goal->q_grasp.size() == 0) return false;
  return planLiftFrom(model, ik, model.chain.tipPose(goal->q_grasp), goal);
}

GraspGoalSet computeGraspGoals(const CollisionWorld& world, int robot, const RobotModel& model,
                               const InverseKinematics& ik, const SceneObject& object, int object_index,
                               const std::vector<Grasp>& grasps, const ObjectSet* present,
                               const GraspGoalOptions& goal_options) {
  GraspGoalSet out;
  const Pose X_BW = model.X_WB.inverse();
  RobotCheckOptions options;
  options.present = present;
  options.grasp_object = object_index;
  options.list_removable = goal_options.list_removable;  // else the planner's question, asked later
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    const Pose X_BG = X_BW * object.X_WO * grasps[g].X_OG;
    const Pose X_BPre = X_BW * object.X_WO * grasps[g].X_OPre;
    const std::vector<Eigen::VectorXd> grasp_solutions = ik.solve(X_BG);
    out.ik_solutions += static_cast<int>(grasp_solutions.size());
    if (grasp_solutions.empty()) continue;
    for (const Eigen::VectorXd& q_grasp : grasp_solutions) {
      RobotContacts at_grasp = world.checkRobot(robot, q_grasp, options);
      ++out.checks;
      if (!at_grasp.valid() || at_grasp.grasp_object_by_arm) continue;
      // The pre-grasp on the grasp's branch, 10 cm back: asked only of a
      // grasp that can be used.
      const std::optional<Eigen::VectorXd> q_pre = solveOnBranch(model.chain, ik, X_BPre, q_grasp);
      if (!q_pre) continue;
      RobotContacts at_pre = world.checkRobot(robot, *q_pre, options);
      ++out.checks;
      if (!at_pre.valid() || at_pre.grasp_object_by_arm || at_pre.grasp_object_by_hand) continue;
      GraspGoal goal;
      goal.grasp = static_cast<int>(g);
      goal.q_pre = *q_pre;
      goal.q_grasp = q_grasp;
      if (goal_options.list_removable) {
        goal.listed = true;
        goal.at_pre = std::move(at_pre);
        goal.at_grasp = std::move(at_grasp);
      }
      if (goal_options.lines &&
          (!planApproach(model, ik, object, grasps[g], &goal) || !planLiftFrom(model, ik, X_BG, &goal)))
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
                                   const SceneObject& object, int object_index, const GraspGoal& goal,
                                   double resolution, long* checks) {
  ObjectSet touched(world.objectCount());
  if (goal.lift.empty()) return std::nullopt;
  const double z_grasp = (model.X_WB * model.chain.tipPose(goal.lift.front())).translation().z();
  RobotCheckOptions leaving;  // still on its support: the hand alone may touch it
  leaving.grasp_object = object_index;
  RobotCheckOptions carried;
  carried.held = heldAtGrasp(model, object, object_index, goal.q_grasp);
  auto check = [&](const Eigen::VectorXd& q) {
    const double rise = (model.X_WB * model.chain.tipPose(q)).translation().z() - z_grasp;
    const RobotContacts contacts = world.checkRobot(robot, q, rise < kLiftOffHeight ? leaving : carried);
    ++*checks;
    if (!contacts.valid() || contacts.grasp_object_by_arm) return false;
    touched |= contacts.removable;
    return true;
  };
  if (!check(goal.lift.front())) return std::nullopt;
  for (std::size_t i = 1; i < goal.lift.size(); ++i) {
    const Eigen::VectorXd& a = goal.lift[i - 1];
    const Eigen::VectorXd& b = goal.lift[i];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / resolution)));
    for (int k = 1; k <= steps; ++k) {
      if (!check(a + (b - a) * (static_cast<double>(k) / steps))) return std::nullopt;
    }
  }
  touched.erase(object_index);
  return touched;
}

}  // namespace reachgraph
