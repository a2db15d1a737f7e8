#include "planning/motion/object_contacts.h"

#include <algorithm>

#include "planning/detail/double_hash.h"
#include "planning/detail/overloaded.h"

namespace reachgraph {

namespace {

std::atomic<std::uint64_t> from_cache_count{0};
std::atomic<std::uint64_t> swept_count{0};
std::atomic<std::size_t> objects_kept{0};
std::atomic<std::size_t> segments_named{0};
std::atomic<std::size_t> blocks_kept{0};

}  // namespace

ObjectContacts::~ObjectContacts() {
  for (auto& block : blocks_) delete block.load();
  blocks_kept -= blocks_made_.load();
}

void ObjectContacts::setEntry(int segment, std::uint8_t value) {
  std::atomic<Block*>& slot = blocks_[static_cast<std::size_t>(segment) / kBlock];
  Block* block = slot.load(std::memory_order_acquire);
  if (!block) {
    auto made = std::make_unique<Block>();
    for (auto& entry : *made) entry.store(0, std::memory_order_relaxed);
    Block* expected = nullptr;
    if (slot.compare_exchange_strong(expected, made.get(), std::memory_order_acq_rel)) {
      block = made.release();
      ++blocks_made_;
      ++blocks_kept;
    } else {
      block = expected;  // another writer made it first
    }
  }
  (*block)[static_cast<std::size_t>(segment) % kBlock].store(value, std::memory_order_relaxed);
}

ObjectContactStats objectContactStats() {
  ObjectContactStats stats;
  stats.objects = objects_kept.load();
  stats.bytes = blocks_kept.load() * ObjectContacts::kBlock;
  stats.segments = segments_named.load();
  stats.from_cache = from_cache_count.load();
  stats.swept = swept_count.load();
  return stats;
}

namespace detail {
void countObjectContacts(std::uint64_t from_cache, std::uint64_t swept) {
  if (from_cache) from_cache_count.fetch_add(from_cache, std::memory_order_relaxed);
  if (swept) swept_count.fetch_add(swept, std::memory_order_relaxed);
}
}  // namespace detail

std::size_t ObjectContactCache::SegmentHash::operator()(const SegmentKey& key) const {
  detail::DoubleHash h;
  h.add(key.ends.data(), static_cast<std::size_t>(key.size));
  h.add(key.midpoints_of);
  return static_cast<std::size_t>(h.value());
}

ObjectContactCache::ObjectContactCache(int vertices, int edges, std::size_t max_objects)
    : edges_(edges), vertices_(vertices), max_objects_(max_objects) {}

ObjectContactCache::~ObjectContactCache() {
  objects_kept -= entries_.size();
  segments_named -= segments_.size() + lifts_.size();
}

std::optional<ObjectContactCache::SegmentKey> ObjectContactCache::keyOf(const Eigen::VectorXd& a,
                                                                        const Eigen::VectorXd& b,
                                                                        double midpoints_of) {
  if (a.size() + b.size() > kMaxEnds) return std::nullopt;
  const bool a_first =
      std::lexicographical_compare(a.data(), a.data() + a.size(), b.data(), b.data() + b.size());
  const Eigen::VectorXd& first = a_first ? a : b;
  const Eigen::VectorXd& second = a_first ? b : a;
  SegmentKey key;
  key.size = static_cast<int>(a.size() + b.size());
  key.midpoints_of = midpoints_of;
  std::copy(first.data(), first.data() + first.size(), key.ends.begin());
  std::copy(second.data(), second.data() + second.size(), key.ends.begin() + first.size());
  return key;
}

template <class Names, class Key>
int ObjectContactCache::nameIn(std::uint64_t epoch, Names* names, Key key) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (epoch != epoch_) return -1;
  if (const auto found = names->find(key); found != names->end()) return found->second;
  const int next = nextNumber();
  if (next < 0) return -1;
  names->emplace(std::move(key), next);
  ++segments_named;
  return next;
}

int ObjectContactCache::segment(std::uint64_t epoch, const Eigen::VectorXd& a,
                                const Eigen::VectorXd& b, double midpoints_of) {
  std::optional<SegmentKey> key = keyOf(a, b, midpoints_of);
  return key ? nameIn(epoch, &segments_, *key) : -1;
}

int ObjectContactCache::nextNumber() {
  const std::size_t names = segments_.size() + lifts_.size();
  const std::size_t next = static_cast<std::size_t>(edges_ + vertices_) + names;
  if (names < kMaxNames && next < ObjectContacts::kBlock * ObjectContacts::kMaxBlocks)
    return static_cast<int>(next);
  // Start over: holders of the old tables keep them (and their numbers)
  // until they are done; asked with the old epoch, nothing more is named.
  objects_kept -= entries_.size();
  segments_named -= names;
  entries_.clear();
  ages_.clear();
  segments_.clear();
  lifts_.clear();
  lift_valid_.clear();
  ++epoch_;
  return -1;
}

std::uint64_t ObjectContactCache::epoch() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return epoch_;
}

int ObjectContactCache::liftSegment(std::uint64_t epoch,
                                    const std::vector<Eigen::VectorXd>& waypoints,
                                    const SceneObject& target, double resolution) {
  std::optional<ObjectKey> key = objectKey(target);
  if (!key) return -1;
  key->push_back(resolution);
  for (const Eigen::VectorXd& q : waypoints) {
    key->push_back(static_cast<double>(q.size()));
    key->insert(key->end(), q.data(), q.data() + q.size());
  }
  return nameIn(epoch, &lifts_, std::move(*key));
}

std::optional<bool> ObjectContactCache::liftValid(std::uint64_t epoch, int lift) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (epoch != epoch_) return std::nullopt;
  const auto found = lift_valid_.find(lift);
  if (found == lift_valid_.end()) return std::nullopt;
  return found->second;
}

void ObjectContactCache::setLiftValid(std::uint64_t epoch, int lift, bool valid) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (epoch != epoch_) return;  // the number names another lift now, or none
  lift_valid_[lift] = valid;
}

int ObjectContactCache::namedSegment(std::uint64_t epoch, const Eigen::VectorXd& a,
                                     const Eigen::VectorXd& b) {
  const std::optional<SegmentKey> key = keyOf(a, b, 0.0);
  if (!key) return -1;
  std::lock_guard<std::mutex> lock(mutex_);
  if (epoch != epoch_) return -1;
  const auto found = segments_.find(*key);
  return found == segments_.end() ? -1 : found->second;
}

std::optional<ObjectContactCache::ObjectKey> ObjectContactCache::objectKey(
    const SceneObject& object) {
  ObjectKey key;
  const bool kept = std::visit(detail::Overloaded{
                                   [&](const Cylinder& c) {
                                     key = {1.0, c.radius, c.height};
                                     return true;
                                   },
                                   [&](const Box& b) {
                                     key = {2.0, b.size.x(), b.size.y(), b.size.z()};
                                     return true;
                                   },
                                   [&](const Sphere& s) {
                                     key = {3.0, s.radius};
                                     return true;
                                   },
                                   [&](const Mesh&) { return false; },
                               },
                               object.shape);
  if (!kept) return std::nullopt;
  const Eigen::Matrix<double, 3, 4> pose = object.X_WO.matrix().topRows<3>();
  key.insert(key.end(), pose.data(), pose.data() + pose.size());
  return key;
}

std::shared_ptr<ObjectContacts> ObjectContactCache::contactsOf(const SceneObject& object) {
  std::optional<ObjectKey> made = objectKey(object);
  if (!made) return nullptr;
  ObjectKey& key = *made;

  std::lock_guard<std::mutex> lock(mutex_);
  if (auto found = entries_.find(key); found != entries_.end()) {
    ages_.splice(ages_.begin(), ages_, found->second.age);
    return found->second.contacts;
  }
  while (entries_.size() >= max_objects_ && !ages_.empty()) {
    const auto oldest = entries_.find(*ages_.back());
    --objects_kept;
    ages_.pop_back();
    entries_.erase(oldest);
  }
  auto contacts = std::make_shared<ObjectContacts>();
  const auto [entry, inserted] = entries_.emplace(std::move(key), Entry{contacts, {}});
  (void)inserted;
  ages_.push_front(&entry->first);
  entry->second.age = ages_.begin();
  ++objects_kept;
  return contacts;
}

}  // namespace reachgraph
