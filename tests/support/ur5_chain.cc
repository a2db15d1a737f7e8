#include "tests/support/ur5_chain.h"

#include <cmath>

namespace reachgraph::testing {

Eigen::VectorXd configuration(std::initializer_list<double> values) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double v : values) q[i++] = v;
  return q;
}

ChainJoint revolute(const std::string& name, const Pose& X_PJ, const Eigen::Vector3d& axis,
                    double limit) {
  ChainJoint joint;
  joint.name = name;
  joint.X_PJ = X_PJ;
  joint.axis = axis;
  joint.lower = -limit;
  joint.upper = limit;
  joint.velocity = 3.15;
  return joint;
}

KinematicChain ur5Chain(const Pose& X_WB, const Pose& X_FT, const Eigen::Vector3d& elbow_axis) {
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  std::vector<ChainJoint> joints = {
      revolute("shoulder_pan_joint", X_WB * makePoseRpy({0, 0, 0.089159}, 0, 0, 0), z, 2 * M_PI),
      revolute("shoulder_lift_joint", makePoseRpy({0, 0.13585, 0}, 0, M_PI / 2, 0), y, 2 * M_PI),
      revolute("elbow_joint", makePoseRpy({0, -0.1197, 0.425}, 0, 0, 0), elbow_axis, M_PI),
      revolute("wrist_1_joint", makePoseRpy({0, 0, 0.39225}, 0, M_PI / 2, 0), y, 2 * M_PI),
      revolute("wrist_2_joint", makePoseRpy({0, 0.093, 0}, 0, 0, 0), z, 2 * M_PI),
      revolute("wrist_3_joint", makePoseRpy({0, 0, 0.09465}, 0, 0, 0), y, 2 * M_PI),
  };
  return KinematicChain(std::move(joints), makePoseRpy({0, 0.0823, 0}, -M_PI / 2, 0, 0) * X_FT);
}

}  // namespace reachgraph::testing
