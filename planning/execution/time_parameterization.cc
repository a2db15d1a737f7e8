#include "planning/execution/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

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

double ceilToControlPeriod(double seconds, double period) {
  return std::ceil(seconds / period - 1e-9) * period;
}

JointLimits jointLimitsOf(const RobotModel& robot) {
  JointLimits limits;
  const auto& joints = robot.chain.joints();
  limits.velocity.resize(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t j = 0; j < joints.size(); ++j)
    limits.velocity[static_cast<Eigen::Index>(j)] = joints[j].velocity;
  limits.acceleration = robot.max_joint_acceleration;
  limits.control_period = robot.control_period_s;
  return limits;
}

namespace {

// Corners sharper than this always stop the arm; gentler ones (the small
// bends of a Cartesian line in joint space) may be taken moving.
constexpr double kBlendAngle = 0.15;  // rad

// Each piece rest to rest: within the limits by construction.
std::vector<TrajectoryPoint> stopAtEachWaypoint(const std::vector<Eigen::VectorXd>& run,
                                                const JointLimits& limits, double t0,
                                                double sample_dt) {
  std::vector<TrajectoryPoint> points{{t0, run.front()}};
  for (std::size_t i = 1; i < run.size(); ++i) {
    const Eigen::VectorXd a = points.back().q;
    const Eigen::VectorXd delta = run[i] - a;
    // The joint that needs longest sets the pace; the others follow in step.
    double v_max = std::numeric_limits<double>::infinity();
    double a_max = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < delta.size(); ++j) {
      const double d = std::abs(delta[j]);
      if (d == 0.0) continue;
      v_max = std::min(v_max, limits.velocity[j] / d);
      a_max = std::min(a_max, limits.acceleration / d);
    }
    const Profile profile = Profile::of(v_max, a_max);
    // Slowed to last whole control periods, sampled on them.
    const double total = ceilToControlPeriod(profile.total, limits.control_period);
    const int samples = std::max(1, static_cast<int>(std::ceil(total / sample_dt - 1e-9)));
    const double start = points.back().t;
    for (int k = 1; k <= samples; ++k) {
      const double tau = k == samples ? total
                                      : std::round(total * k / samples / limits.control_period) *
                                            limits.control_period;
      const double s = k == samples ? 1.0 : profile.at(tau * profile.total / total);
      points.push_back(
          {start + tau, k == samples ? Eigen::VectorXd(run[i]) : Eigen::VectorXd(a + s * delta)});
    }
  }
  return points;
}

// How far the points exceed the limits as a servoing controller sees them
// (finite differences, as the plan checker computes them): the factor by
// which time must stretch to bring them within, 1 when they are.
double stretchNeeded(const std::vector<TrajectoryPoint>& p, const JointLimits& limits) {
  double stretch = 1.0;
  Eigen::VectorXd previous;
  double previous_dt = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double dt = p[i].t - p[i - 1].t;
    const Eigen::VectorXd v = (p[i].q - p[i - 1].q) / dt;
    stretch =
        std::max(stretch, (v.cwiseAbs().array() / limits.velocity.array()).maxCoeff());  // v ~ 1/k
    // Accelerations (and the rest at each end) scale as 1/k².
    const double a = i == 1 ? v.cwiseAbs().maxCoeff() / (0.5 * dt)
                            : ((v - previous) / (0.5 * (dt + previous_dt))).cwiseAbs().maxCoeff();
    stretch = std::max(stretch, std::sqrt(a / limits.acceleration));
    previous = v;
    previous_dt = dt;
  }
  if (p.size() > 1)
    stretch = std::max(stretch, std::sqrt(previous.cwiseAbs().maxCoeff() / (0.5 * previous_dt) /
                                          limits.acceleration));
  return stretch;
}

// The whole run as one rest-to-rest profile along its arc length, through
// every waypoint (each is a point), stretched in time until the bends are
// within the acceleration limit.
std::vector<TrajectoryPoint> blendRun(const std::vector<Eigen::VectorXd>& run,
                                      const JointLimits& limits, double t0, double sample_dt) {
  std::vector<double> at_waypoint = {0.0};  // arc length
  double v_max = std::numeric_limits<double>::infinity();
  double a_max = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < run.size(); ++i) {
    const Eigen::VectorXd delta = run[i] - run[i - 1];
    const double length = delta.norm();
    at_waypoint.push_back(at_waypoint.back() + length);
    for (Eigen::Index j = 0; j < delta.size(); ++j) {
      const double share = std::abs(delta[j]) / length;
      if (share == 0.0) continue;
      v_max = std::min(v_max, limits.velocity[j] / share);
      a_max = std::min(a_max, limits.acceleration / share);
    }
  }
  const double total = at_waypoint.back();
  const Profile profile = Profile::of(v_max / total, a_max / total);
  auto timeAt = [&](double s) {  // the profile is monotone: bisect
    double lo = 0.0, hi = profile.total;
    for (int k = 0; k < 60; ++k) (profile.at(0.5 * (lo + hi)) < s ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
  };
  std::vector<double> waypoint_time;  // on the unstretched profile
  for (std::size_t w = 0; w < run.size(); ++w)
    waypoint_time.push_back(w == 0 ? 0.0 : timeAt(at_waypoint[w] / total));
  waypoint_time.back() = profile.total;
  const long long grid = std::max(
      1LL, std::llround(sample_dt / limits.control_period));  // periods between grid points

  // The profile slowed by `stretch`, on whole control periods: every
  // waypoint at its nearest period (at least one after the one before),
  // grid points between them, none closer
  // to a waypoint than half the grid (the finite differences there would
  // see a bend over too short a time).
  auto timed = [&](double stretch) {
    const long long end = std::max(
        1LL,
        static_cast<long long>(std::ceil(profile.total * stretch / limits.control_period - 1e-9)));
    const double scale = profile.total / (static_cast<double>(end) *
                                          limits.control_period);  // profile time per real second
    std::vector<std::pair<long long, int>> ticks;                  // (period, waypoint or -1)
    for (std::size_t w = 0; w < run.size(); ++w) {
      long long tick = w + 1 == run.size()
                           ? end
                           : std::llround(waypoint_time[w] / scale / limits.control_period);
      if (!ticks.empty())
        tick = std::max(tick, ticks.back().first + 1);  // waypoints close together: a period each
      ticks.emplace_back(tick, static_cast<int>(w));
    }
    std::vector<std::pair<long long, int>> all;
    for (std::size_t w = 0; w + 1 < ticks.size(); ++w) {
      all.push_back(ticks[w]);
      for (long long tick = ticks[w].first + grid; tick + grid / 2 < ticks[w + 1].first;
           tick += grid)
        all.emplace_back(tick, -1);
    }
    all.push_back(ticks.back());
    std::vector<TrajectoryPoint> points;
    std::size_t piece = 1;
    for (const auto& [tick, waypoint] : all) {
      const double t = static_cast<double>(tick) * limits.control_period;
      if (waypoint >= 0) {
        points.push_back({t, run[waypoint]});
        continue;
      }
      const double s = profile.at(t * scale) * total;
      while (piece + 1 < at_waypoint.size() && at_waypoint[piece] < s) ++piece;
      const double span = at_waypoint[piece] - at_waypoint[piece - 1];
      const double u = span > 0 ? (s - at_waypoint[piece - 1]) / span : 1.0;
      points.push_back(
          {t, run[piece - 1] + (run[piece] - run[piece - 1]) * std::clamp(u, 0.0, 1.0)});
    }
    return points;
  };
  double stretch = 1.0;
  for (int attempt = 0; attempt < 12; ++attempt) {
    std::vector<TrajectoryPoint> points = timed(stretch);
    if (points.empty()) return {};
    const double needed = stretchNeeded(points, limits);
    if (needed <= 1.0) {
      for (TrajectoryPoint& point : points) point.t += t0;
      return points;
    }
    stretch *= std::max(needed, 1.01);
  }
  return {};  // no luck: the caller stops at each waypoint
}

double angleBetween(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

}  // namespace

std::vector<TrajectoryPoint> timePath(const std::vector<Eigen::VectorXd>& path,
                                      const JointLimits& limits, double t0, double sample_dt) {
  if (path.empty()) return {};
  if (!(limits.acceleration > 0) || !(limits.control_period > 0) ||
      !(sample_dt >= limits.control_period) || (limits.velocity.array() <= 0).any()) {
    throw std::invalid_argument(
        "timePath: limits must be > 0 and the sample interval at least one control period");
  }
  std::vector<Eigen::VectorXd> waypoints;
  for (const Eigen::VectorXd& q : path) {
    if (q.size() != limits.velocity.size())
      throw std::invalid_argument("timePath: waypoint of the wrong size");
    if (waypoints.empty() || q != waypoints.back()) waypoints.push_back(q);
  }
  std::vector<TrajectoryPoint> points{{t0, waypoints.front()}};
  // Runs between sharp corners; each the faster of stopping at every
  // waypoint and blending through them.
  std::size_t begin = 0;
  while (begin + 1 < waypoints.size()) {
    std::size_t end = begin + 1;
    while (end + 1 < waypoints.size() &&
           angleBetween(waypoints[end] - waypoints[end - 1], waypoints[end + 1] - waypoints[end]) <=
               kBlendAngle)
      ++end;
    const std::vector<Eigen::VectorXd> run(waypoints.begin() + begin, waypoints.begin() + end + 1);
    const double start = points.back().t;
    std::vector<TrajectoryPoint> timed = stopAtEachWaypoint(run, limits, start, sample_dt);
    if (run.size() > 2) {
      std::vector<TrajectoryPoint> blended = blendRun(run, limits, start, sample_dt);
      // Stretched far, its points would be too sparse to say what the arm does.
      double widest = 0.0;
      for (std::size_t i = 1; i < blended.size(); ++i)
        widest = std::max(widest, blended[i].t - blended[i - 1].t);
      if (!blended.empty() && blended.back().t < timed.back().t && widest <= kMaxPointInterval)
        timed = std::move(blended);
    }
    points.insert(points.end(), timed.begin() + 1, timed.end());
    begin = end;
  }
  return points;
}

std::vector<TrajectoryPoint> holdStill(const Eigen::VectorXd& q, double t0, double duration) {
  return {{t0, q}, {t0 + duration, q}};
}

}  // namespace reachgraph
