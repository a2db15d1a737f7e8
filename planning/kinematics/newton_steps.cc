#include "planning/kinematics/newton_steps.h"

#include <Eigen/Dense>

namespace reachgraph {

double newtonSteps(const KinematicChain& chain, const Pose& X_BT, int steps, Eigen::VectorXd* q,
                   double damping, double stop_below) {
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  Vector6d error = poseError(X_BT, chain.tipPose(*q));
  double norm = error.norm();
  for (int step = 0; step < steps && norm > stop_below; ++step) {
    const Eigen::MatrixXd J = chain.jacobian(*q);
    const Eigen::Matrix<double, 6, 6> JJt =
        J * J.transpose() + damping * damping * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::VectorXd candidate = *q + J.transpose() * JJt.ldlt().solve(error);
    if (!candidate.allFinite()) break;
    const Vector6d candidate_error = poseError(X_BT, chain.tipPose(candidate));
    const double candidate_norm = candidate_error.norm();
    if (!(candidate_norm < norm)) break;
    *q = candidate;
    error = candidate_error;
    norm = candidate_norm;
  }
  return norm;
}

}  // namespace reachgraph
