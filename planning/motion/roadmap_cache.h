#pragma once

#include <atomic>
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "planning/collision/collision_world.h"
#include "planning/detail/sha256.h"
#include "planning/motion/roadmap.h"
#include "planning/robot/robot_model.h"

namespace reachgraph {

/// Roadmaps read from a cache's directory, and written to it.
struct RoadmapFileStats {
  long loaded = 0;
  long saved = 0;
  long refused = 0;  ///< files that did not check out (and were rebuilt)
};

/// Roadmaps by the digest of everything they depend on (roadmapDigest and
/// the build options), built once and shared by every question planned
/// with this cache; the most recently used `capacity` are kept in memory.
/// With a directory, one built is also written there, and one not in
/// memory is read from there first (checked: its key, its checksum, its
/// sizes), so that a restarted server or a new CLI process starts warm.
/// Owned by whoever plans (PlanningCaches); safe to share between threads.
class RoadmapCache {
 public:
  explicit RoadmapCache(std::size_t capacity = kDefaultCapacity);
  RoadmapCache(const RoadmapCache&) = delete;
  RoadmapCache& operator=(const RoadmapCache&) = delete;

  /// The roadmap for `digest`: kept, read from the directory, or built now
  /// (`built` says which: true only when built). Built under the lock: two
  /// requests for a new cell wait for one build.
  std::shared_ptr<const Roadmap> get(const Digest256& digest, const CollisionWorld& world,
                                     int robot, const RobotModel& model,
                                     const RoadmapOptions& options, bool* built = nullptr);

  /// Where roadmaps are kept on disk ("" for nowhere, the default); made
  /// when first written to.
  void setDirectory(const std::string& directory);
  std::string directory() const;

  RoadmapFileStats fileStats() const;
  std::size_t size() const;
  std::size_t capacity() const { return capacity_; }

  static constexpr std::size_t kDefaultCapacity = 16;

 private:
  std::string pathOf(const Digest256& key) const;
  std::shared_ptr<Roadmap> load(const Digest256& key, int dof);
  void save(const Roadmap& roadmap, const Digest256& key);

  const std::size_t capacity_;
  mutable std::mutex mutex_;  // the kept roadmaps and the directory
  std::list<std::pair<Digest256, std::shared_ptr<const Roadmap>>> recent_;  // most recent first
  std::string directory_;
  std::atomic<long> loaded_{0}, saved_{0}, refused_{0};
};

}  // namespace reachgraph
