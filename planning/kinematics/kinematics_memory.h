#pragma once

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

#include "planning/detail/double_hash.h"
#include "planning/detail/lru_cache.h"

#include <Eigen/Core>

namespace reachgraph {

/// Answers of arms' kinematics kept across requests. An IK solution or a
/// straight tip line depends only on the arm's chain, its solver and the
/// question's numbers, never on what stands on the table: a gateway that
/// sends the same table again, or with an object gone, asks none of them
/// twice. Keys are full values (an arm's number from armId, the kind of
/// question, then its numbers), compared in full: the hash only finds the
/// bucket. The least recently asked answers go first past `max_bytes`.
/// Shared by every thread.
class KinematicsMemory {
 public:
  using Key = std::vector<double>;
  /// A list of configurations (IK solutions, a line's waypoints), or
  /// nullopt: the question has no answer.
  using Answer = std::optional<std::vector<Eigen::VectorXd>>;

  struct Stats {
    std::size_t answers = 0;
    std::size_t bytes = 0;
    std::size_t max_bytes = 0;
    std::size_t arms = 0;
    std::uint64_t hits = 0;
    std::uint64_t misses = 0;
  };

  explicit KinematicsMemory(std::size_t max_bytes);
  KinematicsMemory(const KinematicsMemory&) = delete;
  KinematicsMemory& operator=(const KinematicsMemory&) = delete;

  /// A number for the arm whose full description is `description` (its
  /// chain's and solver's numbers): the same description, the same number.
  /// Numbers are never reused, so answers of an arm forgotten here (past
  /// kMaxArms) are never taken for another's; they age out.
  double armId(const std::vector<double>& description);

  /// The kept answer to `key`, if any (and it becomes the most recent).
  std::optional<Answer> find(const Key& key);
  void insert(Key key, const Answer& answer);

  Stats stats() const;

  static constexpr std::size_t kMaxArms = 256;

 private:
  // An answer in one block: whether there is one, then each configuration's
  // size and values. Kept answers are many and small; a vector of vectors
  // made a dozen allocations of each, and the heap they fragmented slowed
  // every allocation after them.
  using Packed = std::vector<double>;
  static Packed pack(const Answer& answer);
  static Answer unpack(const Packed& packed);

  mutable std::mutex mutex_;
  detail::LruCache<Key, Packed, detail::DoubleVectorHash> answers_;
  std::unordered_map<Key, double, detail::DoubleVectorHash> arms_;
  double next_arm_ = 1.0;
  std::uint64_t hits_ = 0;
  std::uint64_t misses_ = 0;
};

}  // namespace reachgraph
