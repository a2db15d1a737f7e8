#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/detail/double_hash.h"
#include "planning/detail/lru_cache.h"
#include "planning/detail/sha256.h"
#include "planning/motion/object_contacts.h"
#include "planning/robot/robot_model.h"
#include "planning/scene/scene_object.h"

#include <Eigen/Core>

namespace reachgraph {

struct RoadmapOptions {
  int vertices = 1500;  ///< configurations free of fixed geometry and of the arm
  int neighbours = 12;  ///< edges per vertex to its nearest neighbours
  std::uint64_t seed = 1;
};

struct RoadmapEdge {
  int to = 0;
  int id = 0;  ///< index of the undirected edge
  double length = 0.0;
};

/// A lazy joint-space roadmap of one arm against fixed geometry only: its
/// vertices are checked when sampled, its edges when a search first uses
/// them (the verdict is kept, for every later request with the same digest).
/// Shared between requests: the edge cache is atomic, the rest immutable.
class Roadmap {
 public:
  /// Samples `options.vertices` valid configurations within the joint limits
  /// (each joint also within +-pi: the turn IK goals and homes live in) and
  /// links each to its nearest neighbours with OMPL's GNAT.
  static std::shared_ptr<Roadmap> build(const CollisionWorld& world, int robot,
                                        const RobotModel& model, const RoadmapOptions& options);

  int vertexCount() const { return static_cast<int>(vertices_.size()); }
  int edgeCount() const { return edge_count_; }
  const Eigen::VectorXd& vertex(int index) const { return vertices_[index]; }
  const std::vector<RoadmapEdge>& edges(int vertex) const { return adjacency_[vertex]; }
  /// Indices of the `count` vertices nearest to q (Euclidean in joint space),
  /// nearest first. Safe from several threads: its scratch distances are
  /// the calling thread's own (thread_local, as long as the longest roadmap).
  std::vector<int> nearest(const Eigen::VectorXd& q, int count) const;
  /// nearest(), kept (by q's and count's full values, a few MiB, least
  /// recently asked first out) for configurations that come again in later
  /// requests: a pre-grasp is the same in every request on the same table,
  /// and finding its neighbours again was a tenth of a warm plan. Not for
  /// random samples, which would only push those out.
  std::vector<int> keptNearest(const Eigen::VectorXd& q, int count) const;
  /// How many keptNearest() answers are kept.
  std::size_t keptNearestCount() const;

  /// Whether a configuration is clear of fixed geometry and of the arm
  /// itself (what the roadmap's own vertices are), as far as keepValidity
  /// was told: a goal's configurations are the same in every request on
  /// the same table. Kept like keptNearest.
  std::optional<bool> keptValidity(const Eigen::VectorXd& q) const;
  void keepValidity(const Eigen::VectorXd& q, bool valid) const;

  enum class EdgeState : std::int8_t { kUnknown = 0, kFree = 1, kBlocked = 2 };
  EdgeState edgeState(int edge) const {
    return static_cast<EdgeState>(edge_state_[edge].load(std::memory_order_relaxed));
  }
  void setEdgeState(int edge, EdgeState state) const {
    edge_state_[edge].store(static_cast<std::int8_t>(state), std::memory_order_relaxed);
  }

  /// What each edge and vertex touches of each removable object swept so
  /// far, kept with the roadmap for every later request.
  ObjectContactCache& objectContacts() const { return *object_contacts_; }

  double buildSeconds() const { return build_seconds_; }
  std::size_t memoryBytes() const;

  /// The roadmap as bytes: its key, vertices and edges (not what was learnt
  /// of them since), then a SHA-256 of all before it.
  std::string serialized(const Digest256& key) const;
  /// A roadmap from serialized() bytes; nullptr unless they are whole, say
  /// `key`, hold configurations of `dof` joints and edges between them.
  static std::shared_ptr<Roadmap> deserialized(const std::string& bytes, const Digest256& key,
                                               int dof);

 private:
  void finish();  // what build and load both make from vertices and edges
  std::vector<Eigen::VectorXd> vertices_;
  std::vector<double> packed_;  // joint by joint, every vertex's value of it: nearest()'s scan
  std::vector<std::vector<RoadmapEdge>> adjacency_;
  int edge_count_ = 0;
  std::unique_ptr<std::atomic<std::int8_t>[]> edge_state_;
  std::unique_ptr<ObjectContactCache> object_contacts_;
  double build_seconds_ = 0.0;
  // Some 16 000 answers: the pre-grasps of a few dozen objects' grasps.
  static constexpr std::size_t kKeptBytes = 4u << 20;
  mutable std::mutex kept_mutex_;
  mutable detail::LruCache<std::vector<double>, std::vector<int>, detail::DoubleVectorHash>
      nearest_kept_{kKeptBytes};
  mutable detail::LruCache<std::vector<double>, bool, detail::DoubleVectorHash> validity_kept_{
      kKeptBytes};
};

/// A digest of everything a roadmap depends on: the robot (URDF, links, base
/// pose, hand, limits) and the fixed objects it must avoid.
Digest256 roadmapDigest(const RobotModel& model, const std::vector<const SceneObject*>& fixed);

}  // namespace reachgraph
