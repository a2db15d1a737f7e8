#include "planning/kinematics/kinematics_memory.h"

namespace reachgraph {

namespace {

// What the containers add to each kept answer, roughly: the map's node and
// bucket, the age list's node, the blocks' headers.
constexpr std::size_t kEntryOverhead = 128;

}  // namespace

KinematicsMemory::KinematicsMemory(std::size_t max_bytes) : answers_(max_bytes) {}

KinematicsMemory::Packed KinematicsMemory::pack(const Answer& answer) {
  Packed packed;
  if (!answer) return packed;
  std::size_t size = 1;
  for (const Eigen::VectorXd& q : *answer) size += 1 + static_cast<std::size_t>(q.size());
  packed.reserve(size);
  packed.push_back(static_cast<double>(answer->size()));
  for (const Eigen::VectorXd& q : *answer) {
    packed.push_back(static_cast<double>(q.size()));
    packed.insert(packed.end(), q.data(), q.data() + q.size());
  }
  return packed;
}

KinematicsMemory::Answer KinematicsMemory::unpack(const Packed& packed) {
  if (packed.empty()) return std::nullopt;
  std::vector<Eigen::VectorXd> configurations(static_cast<std::size_t>(packed[0]));
  std::size_t at = 1;
  for (Eigen::VectorXd& q : configurations) {
    const auto size = static_cast<Eigen::Index>(packed[at++]);
    q = Eigen::Map<const Eigen::VectorXd>(packed.data() + at, size);
    at += static_cast<std::size_t>(size);
  }
  return configurations;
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
  const Packed* packed = answers_.find(key);
  if (!packed) {
    ++misses_;
    return std::nullopt;
  }
  ++hits_;
  return unpack(*packed);
}

void KinematicsMemory::insert(Key key, const Answer& answer) {
  Packed packed = pack(answer);
  const std::size_t bytes = kEntryOverhead + (key.size() + packed.size()) * sizeof(double);
  std::lock_guard<std::mutex> lock(mutex_);
  answers_.insert(std::move(key), std::move(packed),
                  bytes);  // false: another thread answered it first
}

KinematicsMemory::Stats KinematicsMemory::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Stats stats;
  stats.answers = answers_.size();
  stats.bytes = answers_.cost();
  stats.max_bytes = answers_.maxCost();
  stats.arms = arms_.size();
  stats.hits = hits_;
  stats.misses = misses_;
  return stats;
}

}  // namespace reachgraph
