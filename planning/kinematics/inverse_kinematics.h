#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planning/geometry/pose.h"
#include "planning/kinematics/kinematic_chain.h"

#include <Eigen/Core>

namespace reachgraph {

/// Options shared by the inverse-kinematics solvers.
struct IkOptions {
  double position_tolerance = 1e-9;  ///< metres: a solution must reproduce the pose this closely
  double rotation_tolerance = 1e-9;  ///< radians
  int restarts = 12;                 ///< numeric solver: random starts besides the seed
  int max_iterations = 200;          ///< numeric solver: iterations per start
  unsigned seed = 0;                 ///< numeric solver: seed of its own generator
  /// Closed-form solver: also return every copy of a solution shifted by
  /// whole turns within the joint limits (up to 8 * 2^5 for a UR5's +-2 pi).
  /// Off by default: one solution per branch, each joint at the copy nearest
  /// zero, is what grasp checks and goal sets want.
  bool all_turns = false;
};

/// Solves the tip pose for joint values. Every returned solution is within
/// the chain's joint limits and reproduces the pose to the tolerances; the
/// solutions are distinct.
class InverseKinematics {
 public:
  virtual ~InverseKinematics() = default;
  /// All solutions found for the tip pose X_BT in the chain's base frame.
  virtual std::vector<Eigen::VectorXd> solve(const Pose& X_BT) const = 0;
  /// "ur_analytic" or "numeric_dls": reported to users with the results.
  virtual std::string name() const = 0;
};

/// The closed-form solver when the chain is a UR-family arm (checked
/// numerically against the chain's forward kinematics), else the numeric
/// damped-least-squares solver. Throws std::invalid_argument for a chain
/// that is not 6 revolute joints and not solvable numerically (dof < 1).
std::unique_ptr<InverseKinematics> makeInverseKinematics(const KinematicChain& chain,
                                                         const IkOptions& options = {});

}  // namespace reachgraph
