#pragma once

#include <vector>

#include "planning/execution/trajectory.h"
#include "planning/robot/robot_model.h"

#include <Eigen/Core>

namespace reachgraph {

/// What an arm's joints may do: per joint a speed (rad/s), one acceleration
/// for all (rad/s²); and the controller's cycle, on which its points fall.
struct JointLimits {
  Eigen::VectorXd velocity;
  double acceleration = kDefaultJointAcceleration;
  double control_period = kDefaultControlPeriod;  ///< s
};

/// The URDF's velocity limits, the cell's acceleration limit and control period.
JointLimits jointLimitsOf(const RobotModel& robot);

/// The time between trajectory points: UR controllers servo at 125 Hz; a
/// point every 5 periods keeps results small and is fine enough to follow.
/// (Points fall on whole control periods: this, rounded to a number of them.)
constexpr double kSampleInterval = 0.04;
/// `seconds` rounded up to a whole number of control periods `period`, so
/// that servo and wait times add up on the controller exactly as planned.
double ceilToControlPeriod(double seconds, double period);
/// The most time between two moving points: about servoj's lookahead, the
/// horizon over which a controller smooths what it is sent.
constexpr double kMaxPointInterval = 0.1;

/// Times a waypoint path so it runs within `limits`, starting and ending at
/// rest: between corners sharper than 0.15 rad the faster of a trapezoidal
/// (or triangular) profile from rest to rest on each straight piece, all
/// joints in step, and one profile along the run's arc length that passes
/// its gentle bends moving, stretched until the finite-difference speeds and
/// accelerations of the points (what a servoing controller follows, and
/// what the plan checker measures) are within the limits. Points come every
/// `sample_dt` or closer, and at every waypoint; the first is `path.front()`
/// at `t0`, and every point's time is `t0` plus a whole number of
/// `limits.control_period`. Repeated waypoints are dropped.
std::vector<TrajectoryPoint> timePath(const std::vector<Eigen::VectorXd>& path,
                                      const JointLimits& limits, double t0,
                                      double sample_dt = kSampleInterval);

/// The arm standing still at `q` from `t0` for `duration` (the gripper
/// closing or opening): two points.
std::vector<TrajectoryPoint> holdStill(const Eigen::VectorXd& q, double t0, double duration);

}  // namespace reachgraph
