#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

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

  /// The process's memory: what planners use unless given another.
  static KinematicsMemory& shared();

  /// A number for the arm whose full description is `description` (its
  /// chain's and solver's numbers): the same description, the same number.
  /// Numbers are never reused, so answers of an arm forgotten here (past
  /// kMaxArms) are never taken for another's; they age out.
  double armId(const std::vector<double>& description);

  /// The kept answer to `key`, if any (and it becomes the most recent).
  std::optional<Answer> find(const Key& key);
  void insert(Key key, Answer answer);

  Stats stats() const;

  static constexpr std::size_t kMaxArms = 256;

 private:
  struct KeyHash {
    std::size_t operator()(const Key& key) const;
  };
  struct Entry {
    Answer answer;
    std::size_t bytes = 0;
    std::list<const Key*>::iterator age;
  };
  static std::size_t bytesOf(const Key& key, const Answer& answer);

  const std::size_t max_bytes_;
  mutable std::mutex mutex_;
  std::unordered_map<Key, Entry, KeyHash> entries_;
  std::list<const Key*> ages_;  // most recently asked first
  std::size_t bytes_ = 0;
  std::unordered_map<Key, double, KeyHash> arms_;
  double next_arm_ = 1.0;
  std::uint64_t hits_ = 0;
  std::uint64_t misses_ = 0;
};

}  // namespace reachgraph
