#include "planning/kinematics/kinematics_memory.h"

#include "planning/detail/double_hash.h"

namespace reachgraph {

namespace {

// Enough for every grasp of a few hundred objects by two arms, with their
// pre-grasps and lines (an object's 35 grasps take about 100 kB).
constexpr std::size_t kSharedBytes = 64u << 20;

// What the containers add to each kept answer, roughly: the map's node and
// bucket, the age list's node, each vector's own block header.
constexpr std::size_t kEntryOverhead = 128;
constexpr std::size_t kVectorOverhead = 32;

}  // namespace

KinematicsMemory::KinematicsMemory(std::size_t max_bytes) : max_bytes_(max_bytes) {}

KinematicsMemory& KinematicsMemory::shared() {
  static KinematicsMemory memory(kSharedBytes);
  return memory;
}

std::size_t KinematicsMemory::KeyHash::operator()(const Key& key) const {
  detail::DoubleHash h;
  h.add(key.data(), key.size());
  return static_cast<std::size_t>(h.value());
}

std::size_t KinematicsMemory::bytesOf(const Key& key, const Answer& answer) {
  std::size_t bytes = kEntryOverhead + key.size() * sizeof(double);
  if (answer)
    for (const Eigen::VectorXd& q : *answer) bytes += kVectorOverhead + static_cast<std::size_t>(q.size()) * sizeof(double);
  return bytes;
}

double KinematicsMemory::armId(const std::vector<double>& description) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (const auto known = arms_.find(description); known != arms_.end()) return known->second;
  if (arms_.size() >= kMaxArms) arms_.clear();  // inline robots vary; their answers age out
  const double id = next_arm_;
  next_arm_ += 1.0;
  arms_.emplace(description, id);
  return id;
}

std::optional<KinematicsMemory::Answer> KinematicsMemory::find(const Key& key) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = entries_.find(key);
  if (found == entries_.end()) {
    ++misses_;
    return std::nullopt;
  }
  ++hits_;
  ages_.splice(ages_.begin(), ages_, found->second.age);
  return found->second.answer;
}

void KinematicsMemory::insert(Key key, Answer answer) {
  const std::size_t bytes = bytesOf(key, answer);
  std::lock_guard<std::mutex> lock(mutex_);
  if (bytes > max_bytes_ || entries_.count(key)) return;  // another thread answered it first
  while (bytes_ + bytes > max_bytes_ && !ages_.empty()) {
    const auto oldest = entries_.find(*ages_.back());
    bytes_ -= oldest->second.bytes;
    ages_.pop_back();
    entries_.erase(oldest);
  }
  const auto placed = entries_.emplace(std::move(key), Entry{std::move(answer), bytes, {}}).first;
  ages_.push_front(&placed->first);
  placed->second.age = ages_.begin();
  bytes_ += bytes;
}

KinematicsMemory::Stats KinematicsMemory::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Stats stats;
  stats.answers = entries_.size();
  stats.bytes = bytes_;
  stats.max_bytes = max_bytes_;
  stats.arms = arms_.size();
  stats.hits = hits_;
  stats.misses = misses_;
  return stats;
}

}  // namespace reachgraph
