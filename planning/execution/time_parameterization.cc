#include "planning/execution/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace reachgraph {

namespace {

// Position along one piece, s in [0, 1], of a rest-to-rest profile with peak
// speed `v` and acceleration `a` (in s per second) lasting `total`.
struct Profile {
  double v = 0.0;
  double a = 0.0;
  double accelerate = 0.0;  // duration of each ramp
  double total = 0.0;

  static Profile of(double v_max, double a_max) {
    Profile p;
    p.a = a_max;
    if (v_max * v_max / a_max >= 1.0) {  // never reaches full speed: a triangle
      p.accelerate = std::sqrt(1.0 / a_max);
      p.v = a_max * p.accelerate;
      p.total = 2.0 * p.accelerate;
    } else {
      p.v = v_max;
      p.accelerate = v_max / a_max;
      p.total = 2.0 * p.accelerate + (1.0 - v_max * v_max / a_max) / v_max;
    }
    return p;
  }

  double at(double tau) const {
    if (tau <= 0.0) return 0.0;
    if (tau >= total) return 1.0;
    if (tau < accelerate) return 0.5 * a * tau * tau;
    const double ramp = 0.5 * a * accelerate * accelerate;
    if (tau <= total - accelerate) return ramp + v * (tau - accelerate);
    const double left = total - tau;
    return 1.0 - 0.5 * a * left * left;
  }
};

}  // namespace

JointLimits jointLimitsOf(const RobotModel& robot) {
  JointLimits limits;
  const auto& joints = robot.chain.joints();
  limits.velocity.resize(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t j = 0; j < joints.size(); ++j) limits.velocity[static_cast<Eigen::Index>(j)] = joints[j].velocity;
  limits.acceleration = robot.max_joint_acceleration;
  return limits;
}

std::vector<TrajectoryPoint> timePath(const std::vector<Eigen::VectorXd>& path, const JointLimits& limits,
                                      double t0, double sample_dt) {
  if (path.empty()) return {};
  if (!(limits.acceleration > 0) || !(sample_dt > 0) || (limits.velocity.array() <= 0).any()) {
    throw std::invalid_argument("timePath: limits and sample interval must be > 0");
  }
  std::vector<TrajectoryPoint> points{{t0, path.front()}};
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (path[i].size() != limits.velocity.size() || path[0].size() != limits.velocity.size())
      throw std::invalid_argument("timePath: waypoint of the wrong size");
    const Eigen::VectorXd a = points.back().q;
    const Eigen::VectorXd delta = path[i] - a;
    // The joint that needs longest sets the pace; the others follow in step.
    double v_max = std::numeric_limits<double>::infinity();
    double a_max = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < delta.size(); ++j) {
      const double d = std::abs(delta[j]);
      if (d == 0.0) continue;
      v_max = std::min(v_max, limits.velocity[j] / d);
      a_max = std::min(a_max, limits.acceleration / d);
    }
    if (!std::isfinite(a_max)) continue;  // the same waypoint again
    const Profile profile = Profile::of(v_max, a_max);
    const int samples = std::max(1, static_cast<int>(std::ceil(profile.total / sample_dt - 1e-9)));
    const double start = points.back().t;
    for (int k = 1; k <= samples; ++k) {
      const double tau = profile.total * k / samples;
      const double s = k == samples ? 1.0 : profile.at(tau);
      points.push_back({start + tau, k == samples ? Eigen::VectorXd(path[i]) : Eigen::VectorXd(a + s * delta)});
    }
  }
  return points;
}

std::vector<TrajectoryPoint> holdStill(const Eigen::VectorXd& q, double t0, double duration) {
  return {{t0, q}, {t0 + duration, q}};
}

}  // namespace reachgraph
