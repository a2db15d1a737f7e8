#pragma once

#include <cstddef>

#include "planning/collision/self_collision_filter.h"
#include "planning/kinematics/kinematics_memory.h"
#include "planning/motion/roadmap_cache.h"

namespace reachgraph {

/// What planning keeps from one request to the next, owned by whoever
/// plans: the server holds one for its life, a command-line run one, a
/// test its own. Each part is bounded and says its limit. (The contacts of
/// roadmap edges with each object live in their roadmap, bounded there.)
struct PlanningCaches {
  /// Enough for every grasp of a few hundred objects by two arms, with
  /// their pre-grasps and lines (an object's 35 grasps take about 100 kB).
  static constexpr std::size_t kDefaultKinematicsBytes = std::size_t{64} << 20;

  explicit PlanningCaches(std::size_t roadmaps = RoadmapCache::kDefaultCapacity,
                          std::size_t kinematics_bytes = kDefaultKinematicsBytes,
                          std::size_t robots = SelfCollisionMemory::kDefaultRobots)
      : roadmaps(roadmaps), kinematics(kinematics_bytes), self_collision(robots) {}
  PlanningCaches(const PlanningCaches&) = delete;
  PlanningCaches& operator=(const PlanningCaches&) = delete;

  RoadmapCache roadmaps;
  KinematicsMemory kinematics;
  SelfCollisionMemory self_collision;

  /// The caches of callers that hold none (benchmarks, most tests): one per
  /// process, made on first use.
  static PlanningCaches& process();
};

}  // namespace reachgraph
