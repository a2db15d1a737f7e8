#include "planning/kinematics/numeric_inverse_kinematics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace reachgraph {

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

constexpr double kInitialDamping = 1e-2;
constexpr double kMinDamping = 1e-12;
constexpr double kMaxDamping = 1e6;  // a start that needs more is stuck
// Converged starts agree to about tolerance / smallest singular value.
constexpr double kDuplicateTolerance = 1e-6;
constexpr double kTwoPi = 2.0 * M_PI;
// Steps longer than this (rad or m) leave the region where the linear model holds.
constexpr double kMaxStep = 0.5;
// Random starts cover two turns of a joint at most, however wide its limits.
constexpr double kSampleRange = kTwoPi;
// A start that fails costs all its iterations (a pose out of reach leaves
// every start crawling toward a local minimum, 200 iterations each). Over
// each run of this many steps taken its pace is measured: a start that at
// that pace would need several times the iterations left to reach the
// tolerance is given up. (A few that would have made it go too: about one
// in eight on a 7-joint arm's grasps, for a fifth of the time.)
constexpr int kPaceWindow = 10;
constexpr double kPaceSlack = 3.0;

// Uniform in [0, 1) from the top 53 bits: the same on every standard library,
// unlike std::uniform_real_distribution.
double unitUniform(std::mt19937_64* rng) {
  return static_cast<double>((*rng)() >> 11) * 0x1.0p-53;
}

bool sameSolution(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() <= kDuplicateTolerance;
}

}  // namespace

NumericInverseKinematics::NumericInverseKinematics(const KinematicChain& chain,
                                                   const IkOptions& options)
    : chain_(chain), options_(options) {
  if (chain_.dof() < 1) throw std::invalid_argument("numeric IK needs a chain with joints");
  if (!(options.position_tolerance > 0) || !(options.rotation_tolerance > 0)) {
    throw std::invalid_argument("IK tolerances must be positive");
  }
  if (options.restarts < 0) throw std::invalid_argument("IK restarts must not be negative");
  if (options.max_iterations < 1) throw std::invalid_argument("IK needs at least one iteration");
}

std::vector<Eigen::VectorXd> NumericInverseKinematics::solve(const Pose& X_BT) const {
  const int n = chain_.dof();
  const Eigen::VectorXd lower = chain_.lowerLimits();
  const Eigen::VectorXd upper = chain_.upperLimits();
  std::vector<Eigen::VectorXd> solutions;
  const auto keep = [&](const std::optional<Eigen::VectorXd>& q) {
    if (!q) return;
    const bool duplicate =
        std::any_of(solutions.begin(), solutions.end(),
                    [&](const Eigen::VectorXd& s) { return sameSolution(s, *q); });
    if (!duplicate) solutions.push_back(*q);
  };

  keep(descend(X_BT, Eigen::VectorXd::Zero(n)));
  std::mt19937_64 rng(options_.seed);
  Eigen::VectorXd start(n);
  for (int restart = 0; restart < options_.restarts; ++restart) {
    for (int i = 0; i < n; ++i) {
      double lo = std::max(lower[i], -kSampleRange);
      double hi = std::min(upper[i], kSampleRange);
      if (lo > hi) {  // limits entirely beyond two turns: sample their first two turns
        lo = lower[i];
        hi = std::min(upper[i], lower[i] + 2.0 * kSampleRange);
      }
      start[i] = lo + (hi - lo) * unitUniform(&rng);
    }
    keep(descend(X_BT, start));
  }
  return solutions;
}

std::vector<Eigen::VectorXd> NumericInverseKinematics::solveNear(
    const Pose& X_BT, const Eigen::VectorXd& seed) const {
  if (seed.size() != chain_.dof()) {
    throw std::invalid_argument("IK seed has " + std::to_string(seed.size()) +
                                " values; the chain has " + std::to_string(chain_.dof()) +
                                " joints");
  }
  if (std::optional<Eigen::VectorXd> q = descend(X_BT, seed)) return {*q};
  std::vector<Eigen::VectorXd> solutions = solve(X_BT);
  std::stable_sort(solutions.begin(), solutions.end(),
                   [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
                     return (a - seed).norm() < (b - seed).norm();
                   });
  return solutions;
}

// Joints with a full turn of range wrap instead of sticking at a limit: a
// start that crosses +-pi still reaches the solution on the other side.
Eigen::VectorXd NumericInverseKinematics::intoLimits(Eigen::VectorXd q,
                                                     const Eigen::VectorXd& lower,
                                                     const Eigen::VectorXd& upper) const {
  for (int i = 0; i < q.size(); ++i) {
    const bool full_turn =
        chain_.joints()[i].type == JointType::kRevolute && upper[i] - lower[i] >= kTwoPi;
    if (full_turn && q[i] > upper[i]) q[i] -= kTwoPi * std::ceil((q[i] - upper[i]) / kTwoPi);
    if (full_turn && q[i] < lower[i]) q[i] += kTwoPi * std::ceil((lower[i] - q[i]) / kTwoPi);
    q[i] = std::clamp(q[i], lower[i], upper[i]);
  }
  return q;
}

std::optional<Eigen::VectorXd> NumericInverseKinematics::descend(const Pose& X_BT,
                                                                 Eigen::VectorXd q) const {
  const Eigen::VectorXd lower = chain_.lowerLimits();
  const Eigen::VectorXd upper = chain_.upperLimits();
  const int n = chain_.dof();
  q = intoLimits(q, lower, upper);
  Pose X_BT_reached = chain_.tipPose(q);
  Vector6d error = poseError(X_BT, X_BT_reached);
  double cost = error.squaredNorm();
  double damping = kInitialDamping;
  Eigen::MatrixXd J = chain_.jacobian(q);
  const double tolerance = std::min(options_.position_tolerance, options_.rotation_tolerance);
  const double converged_cost = tolerance * tolerance;
  std::array<double, kPaceWindow> recent{};  // the cost after each of the last steps taken
  recent[0] = cost;
  int taken = 0;
  for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
    if (reproduces(X_BT_reached, X_BT)) return q;
    // Levenberg-Marquardt: damping grows on a failed step, shrinks on success,
    // so the method is gradient descent far away and Gauss-Newton close in.
    const Eigen::MatrixXd A = J.transpose() * J + damping * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd step = A.ldlt().solve(J.transpose() * error);
    const double longest = step.cwiseAbs().maxCoeff();
    const Eigen::VectorXd candidate =
        intoLimits(q + step * std::min(1.0, kMaxStep / longest), lower, upper);
    const Pose X_BT_candidate = chain_.tipPose(candidate);
    const Vector6d candidate_error = poseError(X_BT, X_BT_candidate);
    const double candidate_cost = candidate_error.squaredNorm();
    if (candidate.allFinite() && candidate_cost < cost) {
      q = candidate;
      X_BT_reached = X_BT_candidate;
      error = candidate_error;
      cost = candidate_cost;
      J = chain_.jacobian(q);
      damping = std::max(damping * 0.2, kMinDamping);
      double& window_start = recent[static_cast<std::size_t>(++taken % kPaceWindow)];
      if (taken >= kPaceWindow) {
        const double pace = cost / window_start;  // < 1: the cost fell
        const double needed = kPaceWindow * std::log(converged_cost / cost) / std::log(pace);
        if (needed > kPaceSlack * (options_.max_iterations - iteration)) break;
      }
      window_start = cost;
    } else {
      damping *= 10.0;
      if (damping > kMaxDamping) break;
    }
  }
  if (reproduces(X_BT_reached, X_BT)) return q;
  return std::nullopt;
}

bool NumericInverseKinematics::reproduces(const Pose& X_BT_reached, const Pose& X_BT) const {
  return translationDistance(X_BT_reached, X_BT) <= options_.position_tolerance &&
         rotationDistance(X_BT_reached, X_BT) <= options_.rotation_tolerance;
}

}  // namespace reachgraph
