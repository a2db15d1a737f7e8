#include "planning/kinematics/kinematic_chain.h"

#include <cmath>
#include <stdexcept>

namespace reachgraph {

namespace {
Pose jointMotion(const ChainJoint& joint, double value) {
  Pose motion = Pose::Identity();
  if (joint.type == JointType::kRevolute) {
    if (joint.axis.x() == 0.0 && joint.axis.y() == 0.0) {
      // About z, as every UR joint is in its own frame: no general
      // axis-angle conversion in the innermost loop of every check.
      const double c = std::cos(value), s = std::sin(value) * (joint.axis.z() > 0 ? 1.0 : -1.0);
      motion.linear() << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
    } else {
      motion.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
    }
  } else {
    motion.translation() = joint.axis * value;
  }
  return motion;
}
}  // namespace

KinematicChain::KinematicChain(std::vector<ChainJoint> joints, const Pose& X_NT)
    : joints_(std::move(joints)), X_NT_(X_NT) {
  for (auto& joint : joints_) {
    if (joint.axis.norm() < 1e-12)
      throw std::invalid_argument("joint " + joint.name + " has a zero axis");
    joint.axis.normalize();
  }
}

void KinematicChain::framePoses(const Eigen::VectorXd& q, std::vector<Pose>* X_BF) const {
  if (q.size() != dof()) throw std::invalid_argument("configuration size does not match the chain");
  X_BF->resize(joints_.size() + 1);
  (*X_BF)[0] = Pose::Identity();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    (*X_BF)[i + 1] = (*X_BF)[i] * joints_[i].X_PJ * jointMotion(joints_[i], q[i]);
  }
}

Pose KinematicChain::tipPose(const Eigen::VectorXd& q) const {
  if (q.size() != dof()) throw std::invalid_argument("configuration size does not match the chain");
  Pose X_BF = Pose::Identity();
  for (std::size_t i = 0; i < joints_.size(); ++i)
    X_BF = X_BF * joints_[i].X_PJ * jointMotion(joints_[i], q[i]);
  return X_BF * X_NT_;
}

Eigen::MatrixXd KinematicChain::jacobian(const Eigen::VectorXd& q) const {
  std::vector<Pose> X_BF;
  framePoses(q, &X_BF);
  const Eigen::Vector3d p_tip = (X_BF.back() * X_NT_).translation();
  Eigen::MatrixXd J(6, dof());
  for (int i = 0; i < dof(); ++i) {
    // Joint i's axis is fixed in the frame after its origin transform.
    const Pose X_BJ = X_BF[i] * joints_[i].X_PJ;
    const Eigen::Vector3d axis = X_BJ.linear() * joints_[i].axis;
    if (joints_[i].type == JointType::kRevolute) {
      J.block<3, 1>(0, i) = axis.cross(p_tip - X_BJ.translation());
      J.block<3, 1>(3, i) = axis;
    } else {
      J.block<3, 1>(0, i) = axis;
      J.block<3, 1>(3, i).setZero();
    }
  }
  return J;
}

bool KinematicChain::withinLimits(const Eigen::VectorXd& q, double tolerance) const {
  if (q.size() != dof()) return false;
  for (int i = 0; i < dof(); ++i) {
    if (q[i] < joints_[i].lower - tolerance || q[i] > joints_[i].upper + tolerance) return false;
  }
  return true;
}

Eigen::VectorXd KinematicChain::lowerLimits() const {
  Eigen::VectorXd limits(dof());
  for (int i = 0; i < dof(); ++i) limits[i] = joints_[i].lower;
  return limits;
}

Eigen::VectorXd KinematicChain::upperLimits() const {
  Eigen::VectorXd limits(dof());
  for (int i = 0; i < dof(); ++i) limits[i] = joints_[i].upper;
  return limits;
}

}  // namespace reachgraph
