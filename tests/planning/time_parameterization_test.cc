#include "planning/execution/time_parameterization.h"

#include <cmath>

#include "planning/robot/builtin_cells.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

// Finite differences as a controller servoing through the points sees them.
struct Derivatives {
  double max_speed_share = 0.0;  // of each joint's own limit
  double max_acceleration = 0.0;
  double first_speed = 0.0, last_speed = 0.0;
  double first_dt = 0.0, last_dt = 0.0;
};

Derivatives derivativesOf(const std::vector<TrajectoryPoint>& points, const JointLimits& limits) {
  Derivatives out;
  Eigen::VectorXd previous;
  double previous_dt = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double dt = points[i].t - points[i - 1].t;
    REQUIRE(dt > 0.0);
    const Eigen::VectorXd v = (points[i].q - points[i - 1].q) / dt;
    out.max_speed_share =
        std::max(out.max_speed_share, (v.cwiseAbs().array() / limits.velocity.array()).maxCoeff());
    if (i == 1)
      out.first_speed = v.cwiseAbs().maxCoeff(), out.first_dt = dt;
    else
      out.max_acceleration =
          std::max(out.max_acceleration,
                   ((v - previous) / (0.5 * (dt + previous_dt))).cwiseAbs().maxCoeff());
    previous = v;
    previous_dt = dt;
    out.last_speed = v.cwiseAbs().maxCoeff(), out.last_dt = dt;
  }
  return out;
}

JointLimits ur5Limits() {
  return jointLimitsOf(builtinCell("dual_ur5")->robots[0]);
}

TEST_CASE("timed paths stay within velocity and acceleration limits and start and end at rest",
          "[timing]") {
  const JointLimits limits = ur5Limits();
  REQUIRE(limits.acceleration == Approx(1.4));
  REQUIRE(limits.velocity[0] == Approx(3.15));
  // A long move that reaches full speed, a short one that cannot, a corner.
  Eigen::VectorXd a = Eigen::VectorXd::Zero(6);
  a[0] = -6.0;
  Eigen::VectorXd b = a, c = a;
  b[0] = 6.0;
  b[1] = -1.0;
  c = b;
  c[2] = 0.05;
  const std::vector<TrajectoryPoint> points = timePath({a, b, c, a}, limits, 2.0, 0.04);
  REQUIRE(points.front().t == 2.0);
  CHECK(points.front().q == a);
  CHECK(points.back().q == a);
  const Derivatives d = derivativesOf(points, limits);
  CHECK(d.max_speed_share <= 1.0 + 1e-9);
  CHECK(d.max_speed_share > 0.99);  // the long move runs at the limit of joint 0
  CHECK(d.max_acceleration <= limits.acceleration * (1 + 1e-9));
  CHECK(d.first_speed <= 0.5 * limits.acceleration * d.first_dt * (1 + 1e-9));
  CHECK(d.last_speed <= 0.5 * limits.acceleration * d.last_dt * (1 + 1e-9));
  // Every waypoint is a point, and no two points are further apart than the interval.
  int waypoints_hit = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].q == b || points[i].q == c) ++waypoints_hit;
    if (i > 0) CHECK(points[i].t - points[i - 1].t <= 0.04 + 1e-12);
  }
  CHECK(waypoints_hit == 2);
  // The long piece: 12 rad, at 3.15 rad/s between ramps of 3.15/1.4 s.
  const double ramp = 3.15 / 1.4;
  const double long_piece = 2 * ramp + (12.0 - 3.15 * ramp) / 3.15;
  CHECK(points.back().t - 2.0 > long_piece);
}

TEST_CASE(
    "gentle bends (a Cartesian line in joint space) are taken moving: faster, still within limits",
    "[timing]") {
  const JointLimits limits = ur5Limits();
  // Twelve pieces of 0.03 rad, each turned 0.02 rad from the last.
  std::vector<Eigen::VectorXd> path = {Eigen::VectorXd::Zero(6)};
  for (int i = 0; i < 12; ++i) {
    Eigen::VectorXd step = Eigen::VectorXd::Zero(6);
    step[1] = 0.03 * std::cos(0.02 * i);
    step[2] = 0.03 * std::sin(0.02 * i);
    path.push_back(path.back() + step);
  }
  const std::vector<TrajectoryPoint> points = timePath(path, limits, 0.0);
  double stopping = 0.0;  // rest to rest on each piece: 2 sqrt(d / a)
  for (std::size_t i = 1; i < path.size(); ++i)
    stopping += 2 * std::sqrt((path[i] - path[i - 1]).norm() / limits.acceleration);
  CHECK(points.back().t < 0.5 * stopping);
  const Derivatives d = derivativesOf(points, limits);
  CHECK(d.max_speed_share <= 1.0 + 1e-9);
  CHECK(d.max_acceleration <= limits.acceleration * (1 + 1e-6));
  CHECK(d.first_speed <= 0.5 * limits.acceleration * d.first_dt * (1 + 1e-6));
  CHECK(d.last_speed <= 0.5 * limits.acceleration * d.last_dt * (1 + 1e-6));
  // Through every waypoint: the controller follows the checked path exactly.
  for (const Eigen::VectorXd& waypoint : path) {
    bool hit = false;
    for (const TrajectoryPoint& point : points) hit = hit || point.q == waypoint;
    CHECK(hit);
  }
}

// How far `t` is from a whole number of `period`s, in periods.
double offGrid(double t, double period) {
  const double cycles = t / period;
  return std::abs(cycles - std::round(cycles));
}

TEST_CASE("every point falls on the arm's own control period, whatever it is", "[timing]") {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(6), b = a, c = a;
  b[0] = 1.3;
  c = b;
  c[1] = 0.4;
  for (const double period : {0.008, 0.004, 0.002, 0.001, 0.012}) {
    JointLimits limits = ur5Limits();
    limits.control_period = period;
    const std::vector<TrajectoryPoint> points = timePath({a, b, c, a}, limits, 0.0, 0.04);
    REQUIRE(points.size() > 3);
    for (const TrajectoryPoint& point : points) CHECK(offGrid(point.t, period) < 1e-6);
    const Derivatives d = derivativesOf(points, limits);
    CHECK(d.max_speed_share <= 1.0 + 1e-9);
    CHECK(d.max_acceleration <= limits.acceleration * (1 + 1e-6));
    // Never sparser than the sample interval, give or take the rounding to
    // whole periods (a period that does not divide it).
    for (std::size_t i = 1; i < points.size(); ++i)
      CHECK(points[i].t - points[i - 1].t <= 0.04 + period + 1e-12);
  }
  // A finer grid takes no longer than the UR's: the profile is rounded up
  // to whole periods, less on a finer one.
  JointLimits fine = ur5Limits();
  fine.control_period = 0.001;
  const double on_fine = timePath({a, b}, fine, 0.0).back().t;
  const double on_ur = timePath({a, b}, ur5Limits(), 0.0).back().t;
  CHECK(on_fine <= on_ur + 1e-12);
  CHECK(offGrid(on_ur, 0.008) < 1e-6);
  // The gripper's wait, too, is whole periods of the arm's own.
  CHECK(ceilToControlPeriod(0.5, 0.008) == Approx(0.504));
  CHECK(ceilToControlPeriod(0.5, 0.001) == Approx(0.5));
  CHECK(ceilToControlPeriod(0.5, 0.012) == Approx(0.504));
  JointLimits broken = ur5Limits();
  broken.control_period = 0.0;
  CHECK_THROWS_AS(timePath({a, b}, broken, 0.0), std::invalid_argument);
}

TEST_CASE("a repeated waypoint adds no time, and a single point is a still trajectory",
          "[timing]") {
  const JointLimits limits = ur5Limits();
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(6, 0.3);
  CHECK(timePath({a}, limits, 1.0).size() == 1);
  const auto still = timePath({a, a, a}, limits, 1.0);
  REQUIRE(still.size() == 1);
  CHECK(still.front().t == 1.0);
  const auto hold = holdStill(a, 1.0, 0.5);
  REQUIRE(hold.size() == 2);
  CHECK(hold.back().t == 1.5);
  CHECK(hold.back().q == a);
  CHECK_THROWS_AS(timePath({a, Eigen::VectorXd::Zero(5)}, limits, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace reachgraph
