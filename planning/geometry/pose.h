#pragma once

#include <Eigen/Geometry>

namespace reachgraph {

/// A rigid transform. Names carry their frames, Drake style: X_WB is the pose
/// of frame B measured in frame W, so X_WC = X_WB * X_BC composes correctly.
using Pose = Eigen::Isometry3d;

/// A pose from a translation and a unit quaternion (w, x, y, z order).
inline Pose makePose(const Eigen::Vector3d& translation,
                     const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity()) {
  Pose pose = Pose::Identity();
  pose.linear() = rotation.normalized().toRotationMatrix();
  pose.translation() = translation;
  return pose;
}

/// A pose from a translation and URDF roll-pitch-yaw (fixed axes x, y, z).
inline Pose makePoseRpy(const Eigen::Vector3d& translation, double roll, double pitch, double yaw) {
  Pose pose = Pose::Identity();
  pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  pose.translation() = translation;
  return pose;
}

/// The rotation angle (radians, in [0, pi]) between two orientations.
inline double rotationDistance(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

/// The 6-vector that moves pose X towards X_goal: translation difference,
/// then the rotation X_goal * X^-1 as axis times angle (both in the common frame).
inline Eigen::Matrix<double, 6, 1> poseError(const Pose& X_goal, const Pose& X) {
  Eigen::Matrix<double, 6, 1> error;
  error.head<3>() = X_goal.translation() - X.translation();
  const Eigen::AngleAxisd rotation(X_goal.linear() * X.linear().transpose());
  error.tail<3>() = rotation.angle() * rotation.axis();
  return error;
}

/// The distance (metres) between two poses' origins.
inline double translationDistance(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm();
}

}  // namespace reachgraph
