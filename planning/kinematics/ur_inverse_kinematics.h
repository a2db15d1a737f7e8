#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "planning/geometry/pose.h"
#include "planning/kinematics/inverse_kinematics.h"
#include "planning/kinematics/kinematic_chain.h"

#include <Eigen/Core>

namespace reachgraph {

/// A UR-family arm in Universal Robots' DH convention (alpha = pi/2, 0, 0,
/// pi/2, -pi/2, 0; a1 = a4 = a5 = a6 = 0; d2 = d3 = 0), recovered from a chain.
struct UrDhParameters {
  double d1 = 0.0;               ///< base frame 0 to the shoulder, along axis 1 (m)
  double a2 = 0.0;               ///< upper arm length, signed (m)
  double a3 = 0.0;               ///< forearm length, signed (m)
  double d4 = 0.0;               ///< total offset along the parallel axes 2, 3, 4 (m)
  double d5 = 0.0;               ///< axis 4 to axis 6, along axis 5 (m)
  double d6 = 0.0;               ///< axis 5 to DH frame 6, along axis 6 (m)
  Pose X_B0 = Pose::Identity();  ///< DH frame 0 in the chain's base frame
  Pose X_6T = Pose::Identity();  ///< the chain's tip in DH frame 6
  /// DH joint angle from the chain's joint value: theta_i = sign[i] * q_i + offset[i].
  std::array<double, 6> sign{{1, 1, 1, 1, 1, 1}};
  std::array<double, 6> offset{{0, 0, 0, 0, 0, 0}};  ///< radians, see `sign`
};

/// The tip pose, in the chain's base frame, that the DH model gives for the
/// chain's joint values q (6 of them).
Pose urDhTipPose(const UrDhParameters& dh, const Eigen::VectorXd& q);

/// Closed-form inverse kinematics of a UR-family arm (Hawkins 2013): up to 8
/// solutions, each joint at its copy nearest zero within limits, or with
/// IkOptions::all_turns every 2 pi-shifted copy within limits.
class UrInverseKinematics : public InverseKinematics {
 public:
  /// The solver for `chain`, or nullptr when the chain's geometry is not a UR
  /// arm's or its forward kinematics differs from the derived DH model by more
  /// than 1e-9; throws std::invalid_argument for non-positive tolerances.
  static std::unique_ptr<UrInverseKinematics> tryCreate(const KinematicChain& chain,
                                                        const IkOptions& options = {});

  /// All solutions for the tip pose X_BT; none when it is out of reach.
  std::vector<Eigen::VectorXd> solve(const Pose& X_BT) const override;
  std::string name() const override { return "ur_analytic"; }

  /// The DH model derived from the chain's geometry.
  const UrDhParameters& parameters() const { return dh_; }

 private:
  UrInverseKinematics(const KinematicChain& chain, const IkOptions& options,
                      const UrDhParameters& dh);

  bool reproduces(const Eigen::VectorXd& q, const Pose& X_BT) const;
  double polish(const Pose& X_BT, Eigen::VectorXd* q) const;
  void appendTurns(const Eigen::VectorXd& q, std::vector<Eigen::VectorXd>* solutions) const;

  KinematicChain chain_;
  IkOptions options_;
  UrDhParameters dh_;
};

}  // namespace reachgraph
