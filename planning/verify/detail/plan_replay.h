#pragma once

// The plan checker's replay, shared by its two files: plan_checker.cc
// checks each action (its shape, grasp, release and limits) and walks the
// steps; plan_collision_replay.cc replays a step's motions over time
// against the arms and the table as they are at that moment.

#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/verify/plan_checker.h"

#include <Eigen/Core>

namespace reachgraph::detail {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr double kSameConfiguration = 1e-6;  // rad: where an action must start

inline std::string fixed3(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

enum class Place { kOnTable, kHeld, kGone, kPlaced };

struct ObjectState {
  Place place = Place::kOnTable;
  int robot = -1;  // holding it
  HeldObject held;
  Pose X_WO_placed = Pose::Identity();  // kPlaced: where it was put down
};

// One arm's action in one step, flattened for replay.
struct Replay {
  const ArmAction* action = nullptr;
  std::vector<TrajectoryPoint> points;
  std::vector<SegmentKind> kinds;        // of each point's segment
  double grasp_end = kInfinity;          // the hand has closed
  double release_end = kInfinity;        // the hand has opened at the disposal pose (or the place)
  Pose X_WO_release = Pose::Identity();  // a delivery: where the hand lets the object go
  Pose X_WO_rest = Pose::Identity();     // a delivery: the place it comes to rest at
  Eigen::Vector3d release_tip = Eigen::Vector3d::Zero();  // a delivery: the tip at the release
  // A delivery: where the tip ends backing off along its approach. While the
  // tip keeps to the line from the release to there, the hand may touch the
  // part it let go; once it leaves the line or reaches its end, no more.
  Eigen::Vector3d backed_off_tip = Eigen::Vector3d::Zero();
  bool departed = false;  // latched
  double z_grasp = 0.0;   // tip height at the grasp
  HeldObject held;
  bool lifted = false;  // latched when the object leaves its support

  double end() const { return points.empty() ? 0.0 : points.back().t; }

  // Linear in time between points; the first point before, the last after.
  Eigen::VectorXd at(double t) const {
    if (t <= points.front().t) return points.front().q;
    if (t >= points.back().t) return points.back().q;
    const std::size_t i = static_cast<std::size_t>(
        std::lower_bound(points.begin(), points.end(), t,
                         [](const TrajectoryPoint& p, double v) { return p.t < v; }) -
        points.begin());
    const double span = points[i].t - points[i - 1].t;
    if (span <= 0.0) return points[i].q;
    return points[i - 1].q + (points[i].q - points[i - 1].q) * ((t - points[i - 1].t) / span);
  }
  // The segment running at t; at a boundary, the one that begins there.
  SegmentKind kindAt(double t) const {
    const auto after = std::upper_bound(points.begin(), points.end(), t,
                                        [](double v, const TrajectoryPoint& p) { return v < p.t; });
    return kinds[after == points.begin() ? 0
                                         : static_cast<std::size_t>(after - points.begin()) - 1];
  }
};

class PlanReplay {
 public:
  PlanReplay(const PlanRequest& request, const PlanCheckOptions& options, PlanCheckReport* report);

  void run(const ExecutablePlan& plan);

 private:
  void add(int step, const std::string& robot, double t, ViolationKind kind,
           std::vector<std::string> objects, const std::string& message);

  const std::string& id(int object) const { return request_.objects[object].id; }
  const std::string& name(int robot) const { return cell_.robots[robot].name; }

  Pose tipPose(int robot, const Eigen::VectorXd& q) const {
    return cell_.robots[robot].X_WB * cell_.robots[robot].chain.tipPose(q);
  }

  bool prepare(int step, int robot, const ArmAction& action, Replay* replay);
  bool checkLimits(int step, int robot, const Replay& replay);
  void runStep(int step, const PlanStep& plan_step);
  Eigen::VectorXd configuration(int robot, const std::optional<Replay>& replay, double t) const;
  void replayCollisions(int step, std::vector<std::optional<Replay>>& replays, double end);

  const PlanRequest& request_;
  const Cell& cell_;
  const PlanCheckOptions& options_;
  PlanCheckReport* report_;
  CollisionWorld world_;
  std::vector<ObjectState> objects_;
  std::vector<Eigen::VectorXd> arms_;
};

}  // namespace reachgraph::detail
