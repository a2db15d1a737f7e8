#pragma once

#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/execution/trajectory.h"
#include "planning/robot/robot_model.h"

#include <Eigen/Core>

namespace reachgraph {

/// One arm through one step: where it is and what it holds at any time,
/// the points interpolated linearly in time as a controller servoing
/// through them does.
class ArmMotion {
 public:
  /// An arm standing still all step, holding `held` if anything.
  static ArmMotion still(const Eigen::VectorXd& q, std::optional<HeldObject> held = std::nullopt);
  /// An arm running `points` (t from 0), holding `held` from `held_from`
  /// until `held_until` (infinity: to the end and after).
  ArmMotion(std::vector<TrajectoryPoint> points, std::optional<HeldObject> held, double held_from,
            double held_until = std::numeric_limits<double>::infinity());

  double duration() const { return points_.back().t; }
  bool moves() const { return points_.size() > 1; }
  /// The configuration `t` seconds into the step when the arm starts `delay` late.
  Eigen::VectorXd at(double t, double delay = 0.0) const;
  std::optional<HeldObject> heldAt(double t, double delay = 0.0) const;
  /// What it holds at any moment of [from, to] of its own time, if anything.
  std::optional<HeldObject> heldDuring(double from, double to) const;
  const std::vector<TrajectoryPoint>& points() const { return points_; }

 private:
  std::vector<TrajectoryPoint> points_;
  std::optional<HeldObject> held_;
  double held_from_ = 0.0;
  double held_until_ = 0.0;
};

struct CoordinationOptions {
  double delay_step_s = 0.096;  ///< delays tried: multiples of this (12 UR control cycles)
  /// Each arm's control cycle: a delay is rounded up to whole cycles of the
  /// arm it delays, so its points stay on its controller's grid.
  std::array<double, 2> control_period_s{{kDefaultControlPeriod, kDefaultControlPeriod}};
  double joint_resolution = 0.01;  ///< rad of joint motion between two checks, at most
  double max_joint_speed = 3.15;   ///< rad/s: with the resolution, the time between checks
  /// Skip the exact check at moments the arms' swept boxes keep them apart
  /// (SweptBounds): the same timings, found with fewer checks.
  bool sweep_screen = true;
};

/// How a step's two arms are kept apart.
struct Coordination {
  bool feasible = false;  ///< some timing keeps them apart
  int delayed = -1;       ///< the robot that starts late, or -1
  double delay_s = 0.0;
  double duration_s = 0.0;  ///< the step's length with that timing
  long checks = 0;
  long screened = 0;  ///< moments the arms' swept boxes kept apart, not checked
  long bounds = 0;    ///< robot bounds computed to sweep them
};

/// The shortest timing of one step in which robots 0 and 1 (with hands and
/// held objects) never touch: both starting at once, else one starting
/// later, the delays ordered by the step's length, never so late that the
/// arms run one after the other (the caller splits the step then). Each
/// candidate is screened coarsely and confirmed at the full resolution.
Coordination coordinateArms(const CollisionWorld& world, const ArmMotion& arm0,
                            const ArmMotion& arm1, const CoordinationOptions& options = {});

/// True when the two arms, each started after its delay, never touch
/// during the step; checks at `resolution_s` intervals, both ends included.
bool armsStayApart(const CollisionWorld& world, const ArmMotion& arm0, double delay0,
                   const ArmMotion& arm1, double delay1, double resolution_s, long* checks);

}  // namespace reachgraph
