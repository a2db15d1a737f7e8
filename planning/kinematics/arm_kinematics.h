#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planning/geometry/pose.h"
#include "planning/kinematics/inverse_kinematics.h"
#include "planning/kinematics/kinematic_chain.h"
#include "planning/kinematics/kinematics_memory.h"

#include <Eigen/Core>

namespace reachgraph {

/// What planners ask of an arm's kinematics: its IK solutions, the solution
/// on a given branch, and joint paths that move the tip on a straight line
/// (approaches, lifts, climbs). Each answer is kept in a KinematicsMemory
/// under the arm's full description and the question's numbers, so that
/// the same question, from this request or a later one, is answered
/// without solving again — and identically.
class ArmKinematics {
 public:
  /// `memory`: where answers are kept (PlanningCaches::kinematics); nullptr
  /// for none, every question solved.
  explicit ArmKinematics(const KinematicChain& chain, const IkOptions& options = {},
                         KinematicsMemory* memory = nullptr);

  const KinematicChain& chain() const { return chain_; }
  /// The solver's name ("ur_analytic", "numeric_dls").
  std::string solverName() const { return solver_->name(); }

  /// Every IK solution of the tip pose X_BT (base frame), as
  /// InverseKinematics::solve gives them.
  std::vector<Eigen::VectorXd> solve(const Pose& X_BT) const;

  /// The solution of X_BT on the branch of `seed`, a configuration that
  /// nearly reaches it (a grasp 10 cm from its pre-grasp, a line's
  /// midpoint): nullopt when that branch does not reach X_BT within the
  /// joint limits.
  std::optional<Eigen::VectorXd> solveOnBranch(const Pose& X_BT, const Eigen::VectorXd& seed) const;

  /// Joint waypoints qa ... qb along which the tip follows the straight line
  /// from X_a to X_b (position interpolated, orientation slerped) within
  /// 1 mm and 5 mrad, on one IK branch; nullopt when the line leaves it.
  std::optional<std::vector<Eigen::VectorXd>> straightLine(const Eigen::VectorXd& qa,
                                                           const Pose& X_a,
                                                           const Eigen::VectorXd& qb,
                                                           const Pose& X_b) const;

  /// From q, whose tip is at X_B, the tip moved by `offset_B` (base frame)
  /// on a straight line, on q's branch: waypoints, q first.
  std::optional<std::vector<Eigen::VectorXd>> straightMove(const Eigen::VectorXd& q,
                                                           const Pose& X_B,
                                                           const Eigen::Vector3d& offset_B) const;

 private:
  enum class Question { kSolve = 1, kOnBranch = 2, kLine = 3 };
  KinematicsMemory::Key key(Question question) const;

  KinematicChain chain_;
  std::unique_ptr<InverseKinematics> solver_;
  KinematicsMemory* memory_;
  double arm_id_ = 0.0;
};

}  // namespace reachgraph
