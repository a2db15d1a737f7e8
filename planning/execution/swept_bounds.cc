#include "planning/execution/swept_bounds.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace reachgraph {

namespace {

// Added to the reach bound for what the travel of one piece can add to it.
constexpr double kReachSlack = 0.1;  // m

}  // namespace

SweptBounds::SweptBounds(const CollisionWorld& world, int robot, const ArmMotion& arm,
                         double window_s)
    : window_s_(window_s) {
  const double end = arm.duration();
  const int windows = std::max(1, static_cast<int>(std::ceil(end / window_s)));
  boxes_.assign(static_cast<std::size_t>(windows), Eigen::AlignedBox3d());
  std::vector<double> times;
  for (int k = 0; k <= windows; ++k) times.push_back(std::min(end, k * window_s));
  for (const TrajectoryPoint& point : arm.points()) times.push_back(std::clamp(point.t, 0.0, end));
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());

  std::vector<Eigen::VectorXd> q;
  q.reserve(times.size());
  for (double t : times) q.push_back(arm.at(t));
  // Each key moment's bound, posed with what the arm holds during the piece
  // that starts there; a piece's end reuses the next one's when that holds
  // the same.
  std::vector<std::optional<HeldObject>> held(times.size());
  std::vector<CollisionWorld::RobotBound> at(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    held[i] = arm.heldDuring(times[i], times[std::min(i + 1, times.size() - 1)]);
    at[i] = world.robotBound(robot, q[i], held[i]);
    ++bounds_;
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    // The piece from times[i] to the next (the last key moment: a piece of
    // no length, the arm standing there).
    const std::size_t next = std::min(i + 1, times.size() - 1);
    const CollisionWorld::RobotBound& a = at[i];
    const bool same_hold = held[next].has_value() == held[i].has_value();
    const CollisionWorld::RobotBound b =
        same_hold ? at[next] : world.robotBound(robot, q[next], held[i]);
    if (!same_hold) ++bounds_;
    if (!(a.min.array() <= a.max.array()).all()) continue;  // no bodies
    const double travel = (q[next] - q[i]).cwiseAbs().sum();
    const double margin = std::max(1.0, std::max(a.reach, b.reach) + kReachSlack) * travel;
    Eigen::AlignedBox3d piece(a.min, a.max);
    piece.extend(b.min);
    piece.extend(b.max);
    piece.min().array() -= margin;
    piece.max().array() += margin;
    // Every window the piece's moments fall in.
    const int first = std::clamp(static_cast<int>(std::floor(times[i] / window_s)), 0, windows - 1);
    const int last =
        std::clamp(static_cast<int>(std::floor(times[next] / window_s)), 0, windows - 1);
    for (int k = first; k <= last; ++k) boxes_[static_cast<std::size_t>(k)].extend(piece);
  }
}

const Eigen::AlignedBox3d& SweptBounds::at(double t) const {
  const int k = std::clamp(static_cast<int>(std::floor(t / window_s_)), 0,
                           static_cast<int>(boxes_.size()) - 1);
  return boxes_[static_cast<std::size_t>(k)];
}

}  // namespace reachgraph
