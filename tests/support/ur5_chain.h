#pragma once

#include <initializer_list>
#include <string>

#include "planning/kinematics/kinematic_chain.h"

namespace reachgraph::testing {

/// Joint values written out, e.g. configuration({0, -1.57, 1.57, 0, 0, 0}).
Eigen::VectorXd configuration(std::initializer_list<double> values);

/// A revolute joint with limits +-limit and the UR5's 3.15 rad/s.
ChainJoint revolute(const std::string& name, const Pose& X_PJ, const Eigen::Vector3d& axis,
                    double limit);

/// The classic ur_description UR5 straight from the joint origins of
/// shared/ur5.md (arm stretched along +x at q = 0; limits +-2 pi, the elbow
/// +-pi), with an optional base pose folded into the first joint's origin,
/// an optional tip below tool0, and an elbow axis a test may tilt to break
/// the UR structure.
KinematicChain ur5Chain(const Pose& X_WB = Pose::Identity(), const Pose& X_FT = Pose::Identity(),
                        const Eigen::Vector3d& elbow_axis = Eigen::Vector3d::UnitY());

}  // namespace reachgraph::testing
