#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planning/geometry/pose.h"
#include "planning/kinematics/inverse_kinematics.h"
#include "planning/kinematics/kinematic_chain.h"

#include <Eigen/Core>

namespace reachgraph {

/// Damped-least-squares (Levenberg-Marquardt) inverse kinematics for any
/// serial chain: one start at zero (clamped into the limits) and
/// options.restarts random starts from a generator seeded with options.seed on
/// every call, so the same pose always gives the same solutions.
class NumericInverseKinematics : public InverseKinematics {
 public:
  /// Throws std::invalid_argument for a chain without joints or for
  /// non-positive tolerances, negative restarts or no iterations.
  explicit NumericInverseKinematics(const KinematicChain& chain, const IkOptions& options = {});

  /// The distinct solutions the starts converge to, in the order found.
  std::vector<Eigen::VectorXd> solve(const Pose& X_BT) const override;
  std::string name() const override { return "numeric_dls"; }

  /// The solution reached from `seed` alone when that converges, else all of
  /// solve()'s, nearest `seed` first; throws std::invalid_argument when the
  /// seed's size is not the chain's dof.
  std::vector<Eigen::VectorXd> solveNear(const Pose& X_BT, const Eigen::VectorXd& seed) const;

 private:
  std::optional<Eigen::VectorXd> descend(const Pose& X_BT, Eigen::VectorXd q) const;
  bool reproduces(const Pose& X_BT_reached, const Pose& X_BT) const;
  Eigen::VectorXd intoLimits(Eigen::VectorXd q, const Eigen::VectorXd& lower,
                             const Eigen::VectorXd& upper) const;

  KinematicChain chain_;
  IkOptions options_;
};

}  // namespace reachgraph
