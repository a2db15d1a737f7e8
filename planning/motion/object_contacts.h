#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

#include "planning/detail/double_hash.h"
#include "planning/scene/scene_object.h"

#include <Eigen/Core>

namespace reachgraph {

/// What an arm touches of one removable object along the segments of one
/// roadmap's space (its edges, its vertices, and any other segment a query
/// swept whole), as far as they have been swept. It depends only on the
/// roadmap and on the object's shape and pose, never on the other objects
/// or the question, so it outlives the request that swept it: a gateway
/// that sends the same table again, or with an object gone or added,
/// sweeps only what it has not asked before. Several workers write and read
/// at once: each entry is one atomic byte, in blocks made as first written.
class ObjectContacts {
 public:
  /// An entry: 0 not swept yet, else kSwept with the parts that touched.
  enum : std::uint8_t { kSwept = 1, kByHand = 2, kByArm = 4 };
  static constexpr std::size_t kBlock = 4096;
  static constexpr std::size_t kMaxBlocks = 128;  ///< segments: kBlock * kMaxBlocks

  ObjectContacts() = default;
  ~ObjectContacts();
  ObjectContacts(const ObjectContacts&) = delete;
  ObjectContacts& operator=(const ObjectContacts&) = delete;

  std::uint8_t entry(int segment) const {
    const Block* block =
        blocks_[static_cast<std::size_t>(segment) / kBlock].load(std::memory_order_acquire);
    return block ? (*block)[static_cast<std::size_t>(segment) % kBlock].load(
                       std::memory_order_relaxed)
                 : 0;
  }
  void setEntry(int segment, std::uint8_t value);
  std::size_t bytes() const { return blocks_made_.load() * kBlock; }

 private:
  using Block = std::array<std::atomic<std::uint8_t>, kBlock>;
  std::array<std::atomic<Block*>, kMaxBlocks> blocks_{};
  std::atomic<std::size_t> blocks_made_{0};
};

/// Counts of the sweeps the contact caches saved, over the process.
struct ObjectContactStats {
  std::size_t objects = 0;  ///< objects kept, over every roadmap
  std::size_t bytes = 0;
  std::size_t segments = 0;      ///< segments named beyond the roadmaps' own edges and vertices
  std::uint64_t from_cache = 0;  ///< sweeps answered without a check
  std::uint64_t swept = 0;       ///< sweeps made, and kept
};
ObjectContactStats objectContactStats();

/// One roadmap's ObjectContacts, by the full value of each object's shape
/// and pose (compared in full, not by a digest), with the numbering of the
/// segments they share: the roadmap's edges, then its vertices, then any
/// other segment by its two ends (either way), dense midpoints and lifts.
/// The least recently asked objects go first past `max_objects`. Names are
/// never given back one by one: past kMaxNames the whole cache starts over
/// (every table and name dropped, the epoch counted on), so a long-lived
/// roadmap's memory stays bounded and it keeps learning. A name is asked
/// with the epoch its caller's tables came from, and is -1 across a start
/// over: old tables never meet new numbers. Mesh objects are not kept.
class ObjectContactCache {
 public:
  /// Segments named beyond the edges and vertices before starting over:
  /// some 60 MB of names and, per object, a table of 220 000 bytes at most.
  static constexpr std::size_t kMaxNames = 200000;

  ObjectContactCache(int vertices, int edges, std::size_t max_objects);
  ~ObjectContactCache();

  /// The object's contacts, made empty when new; nullptr for a mesh. The
  /// caller's pointer keeps them alive if they are dropped meanwhile.
  std::shared_ptr<ObjectContacts> contactsOf(const SceneObject& object);
  /// How many times the cache started over: a caller's tables and the names
  /// it asks for agree while this is what it was when it took the tables.
  std::uint64_t epoch() const;

  int edgeSegment(int edge) const { return edge; }
  int vertexSegment(int vertex) const { return edges_ + vertex; }
  /// The number of the segment a -> b (or b -> a) at the search's
  /// resolution; -1 when no more can be named. `midpoints_of` > 0 names
  /// instead the samples halfway between those of its sweep at that
  /// resolution: what a dense recheck adds.
  int segment(std::uint64_t epoch, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
              double midpoints_of = 0.0);
  /// segment()'s number when the segment was named before, else -1 (and it
  /// stays unnamed).
  int namedSegment(std::uint64_t epoch, const Eigen::VectorXd& a, const Eigen::VectorXd& b);

  /// The number of a lift, the arm carrying `target` along `waypoints`
  /// checked at `resolution`: what each other object's entry says is what
  /// the lift touches of it. -1 for a mesh target, or when no more can be
  /// named. Whether the lift can be made at all (clear of fixed geometry,
  /// of the arm itself, the target held by the hand alone) depends on no
  /// other object: liftValid, kept beside it.
  int liftSegment(std::uint64_t epoch, const std::vector<Eigen::VectorXd>& waypoints,
                  const SceneObject& target, double resolution);
  std::optional<bool> liftValid(std::uint64_t epoch, int lift) const;
  void setLiftValid(std::uint64_t epoch, int lift, bool valid);

 private:
  using ObjectKey = std::vector<double>;  // shape type, sizes, then the pose's 12 numbers
  struct Entry {
    std::shared_ptr<ObjectContacts> contacts;
    std::list<const ObjectKey*>::iterator age;
  };
  // The lesser end first, then the other; in place (no allocation per
  // lookup: the search asks for every segment it begins to sweep).
  static constexpr int kMaxEnds = 32;  // two ends of up to 16 joints
  struct SegmentKey {
    std::array<double, kMaxEnds> ends{};
    int size = 0;
    double midpoints_of = 0.0;
    bool operator==(const SegmentKey& other) const {
      return size == other.size && midpoints_of == other.midpoints_of &&
             std::equal(ends.begin(), ends.begin() + size, other.ends.begin());
    }
  };
  struct SegmentHash {
    std::size_t operator()(const SegmentKey& key) const;
  };
  /// Shape type, sizes, then the pose's 12 numbers; nullopt for a mesh.
  static std::optional<ObjectKey> objectKey(const SceneObject& object);
  int nextNumber();  // the next number free, or -1 (then the cache starts over); under mutex_
  // The number `key` has in `names` (segments_ or lifts_), named now if new.
  template <class Names, class Key>
  int nameIn(std::uint64_t epoch, Names* names, Key key);
  static std::optional<SegmentKey> keyOf(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                         double midpoints_of);
  int edges_;
  int vertices_;
  std::size_t max_objects_;
  mutable std::mutex mutex_;
  std::map<ObjectKey, Entry> entries_;
  std::list<const ObjectKey*> ages_;  // most recently asked first
  std::unordered_map<SegmentKey, int, SegmentHash> segments_;
  std::unordered_map<std::vector<double>, int, detail::DoubleVectorHash> lifts_;
  std::unordered_map<int, bool> lift_valid_;
  std::uint64_t epoch_ = 0;
};

namespace detail {
/// ContactMemo's count of sweeps answered from the caches, or made and kept.
void countObjectContacts(std::uint64_t from_cache, std::uint64_t swept);
}  // namespace detail

}  // namespace reachgraph
