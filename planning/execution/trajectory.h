#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace reachgraph {

/// One timed configuration; `t` counts from the start of its step.
struct TrajectoryPoint {
  double t = 0.0;
  Eigen::VectorXd q;
};

/// The parts of an action, in the order a `remove` runs them; a `grasp`
/// stops after the lift and holds.
enum class SegmentKind { kApproach, kGrasp, kLift, kTransport, kRelease, kRetreat };

/// "approach", "grasp", "lift", "transport", "release", "retreat".
const char* segmentKindName(SegmentKind kind);
/// The kind with this name, or nullopt.
std::optional<SegmentKind> segmentKindFromName(const std::string& name);

struct TrajectorySegment {
  SegmentKind kind = SegmentKind::kApproach;
  std::vector<TrajectoryPoint> points;
};

/// kRemove: to the disposal pose; kGrasp: a target, held to the end;
/// kDeliver: a target put down at its place (the hand leaves it there).
enum class ActionKind { kRemove, kGrasp, kDeliver };

/// What one arm does in one step, timed: segments follow each other without
/// gaps, the first point may come after t = 0 (the arm waits that long).
struct ArmAction {
  ActionKind kind = ActionKind::kRemove;
  int object = -1;                     ///< scene index
  int grasp = -1;                      ///< index into the object's grasps
  std::vector<int> obstacles_cleared;  ///< the SO that earlier steps removed for it
  std::vector<TrajectorySegment> segments;

  double startTime() const {
    return segments.empty() || segments.front().points.empty() ? 0.0
                                                               : segments.front().points.front().t;
  }
  double endTime() const {
    return segments.empty() || segments.back().points.empty() ? 0.0
                                                              : segments.back().points.back().t;
  }
};

/// One step of an executable sequence: per robot its action or nullopt (it
/// waits where it is).
struct PlanStep {
  std::vector<std::optional<ArmAction>> arms;
  double duration_s = 0.0;
  /// The step the scheduler planned had both arms acting, and no timing
  /// kept them apart: it ran as two steps, this is one of them.
  bool split = false;
};

/// The sequence a cell runs: steps one after another.
struct ExecutablePlan {
  std::vector<PlanStep> steps;

  double duration() const {
    double total = 0.0;
    for (const PlanStep& step : steps) total += step.duration_s;
    return total;
  }
};

}  // namespace reachgraph
