#pragma once

#include <string>
#include <vector>

#include "planning/geometry/pose.h"

#include <Eigen/Core>

namespace reachgraph {

enum class JointType { kRevolute, kPrismatic };

/// One moving joint of a serial chain.
struct ChainJoint {
  std::string name;
  JointType type = JointType::kRevolute;
  /// The joint frame in the previous moving link's frame (fixed joints between
  /// them folded in), at zero joint value.
  Pose X_PJ = Pose::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit axis in the joint frame
  double lower = -M_PI;                             ///< position limit (rad or m)
  double upper = M_PI;                              ///< position limit (rad or m)
  double velocity = 1.0;                            ///< speed limit (rad/s or m/s)
};

/// A serial chain from a base link to a tip link: frame 0 is the base link,
/// frame i (1..n) the link moved by joint i, and the tip is fixed to frame n.
class KinematicChain {
 public:
  KinematicChain() = default;
  KinematicChain(std::vector<ChainJoint> joints, const Pose& X_NT);

  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<ChainJoint>& joints() const { return joints_; }
  /// The tip in the last moving link's frame.
  const Pose& tipOffset() const { return X_NT_; }

  /// Poses of frames 0..n in the base frame (frame 0 is the identity).
  void framePoses(const Eigen::VectorXd& q, std::vector<Pose>* X_BF) const;
  /// The tip in the base frame.
  Pose tipPose(const Eigen::VectorXd& q) const;
  /// The 6 x n geometric Jacobian of the tip in the base frame (rows:
  /// linear velocity, then angular velocity).
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const;

  /// True when every joint value is within its limits (with `tolerance`).
  bool withinLimits(const Eigen::VectorXd& q, double tolerance = 1e-9) const;
  Eigen::VectorXd lowerLimits() const;
  Eigen::VectorXd upperLimits() const;

 private:
  std::vector<ChainJoint> joints_;
  Pose X_NT_ = Pose::Identity();
};

}  // namespace reachgraph
