#pragma once

#include <cstddef>
#include <mutex>
#include <utility>
#include <vector>

#include "planning/detail/lru_cache.h"
#include "planning/detail/sha256.h"
#include "planning/robot/robot_model.h"

namespace reachgraph {

/// Pairs of a robot's bodies (indices into model.bodies, first < second)
/// that cannot touch at any joint values, proven rather than sampled: bodies
/// on frames two revolute joints apart, where over a whole turn of both
/// joints, cell by cell of a grid refined where needed, the near body misses
/// the far one grown by how far those joints can move it within the cell.
/// A pair is left out unless every cell is proven clear (within a budget).
/// Adjacent bodies (already allowed) are not listed.
std::vector<std::pair<int, int>> pairsThatNeverTouch(const RobotModel& model);

/// pairsThatNeverTouch kept per distinct robot (by its digest), for whoever
/// builds collision worlds request after request: PlanningCaches holds one.
/// Proving a UR5's pairs takes tens of milliseconds, as much as a plan.
/// Past `max_robots` the least recently asked go first. Thread-safe.
class SelfCollisionMemory {
 public:
  using Pairs = std::vector<std::pair<int, int>>;
  /// Inline cells vary from request to request; a site runs a few robots.
  static constexpr std::size_t kDefaultRobots = 64;

  explicit SelfCollisionMemory(std::size_t max_robots = kDefaultRobots) : robots_(max_robots) {}

  Pairs pairsThatNeverTouch(const RobotModel& model);
  std::size_t size() const;
  std::size_t capacity() const { return robots_.maxCost(); }

 private:
  mutable std::mutex mutex_;
  detail::LruCache<Digest256, Pairs, detail::Digest256Hash> robots_;
};

}  // namespace reachgraph
