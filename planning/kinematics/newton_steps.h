#pragma once

#include "planning/geometry/pose.h"
#include "planning/kinematics/kinematic_chain.h"

#include <Eigen/Core>

namespace reachgraph {

/// Damped Gauss-Newton steps of the chain's tip towards X_BT, starting at
/// *q: at most `steps`, each kept only while it lowers the pose error, none
/// once the error is below `stop_below`. Returns the error's norm at the
/// end. Local by design: it follows the branch *q is on, and honours no
/// joint limits (callers check).
double newtonSteps(const KinematicChain& chain, const Pose& X_BT, int steps, Eigen::VectorXd* q,
                   double damping = 1e-6, double stop_below = 1e-13);

}  // namespace reachgraph
