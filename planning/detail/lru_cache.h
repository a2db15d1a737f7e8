#pragma once

#include <cstddef>
#include <functional>
#include <list>
#include <unordered_map>
#include <utility>

namespace reachgraph::detail {

/// Values by key, within a budget of cost (bytes, or entries at cost 1):
/// past it the least recently asked go first. Keys are compared in full;
/// the hash only finds the bucket. Not locked: its owner serializes.
template <class Key, class Value, class Hash = std::hash<Key>>
class LruCache {
 public:
  explicit LruCache(std::size_t max_cost) : max_cost_(max_cost) {}
  LruCache(const LruCache&) = delete;
  LruCache& operator=(const LruCache&) = delete;

  /// The value kept for `key`, now the most recent; nullptr when none.
  /// Valid until the next insert or clear.
  const Value* find(const Key& key) {
    const auto found = entries_.find(key);
    if (found == entries_.end()) return nullptr;
    ages_.splice(ages_.begin(), ages_, found->second.age);
    return &found->second.value;
  }

  /// Keeps `value` under `key` at `cost`, dropping the least recent until
  /// it fits. False (nothing changes) when the key is kept already, the
  /// value alone is over the budget, or the key does not equal itself (a
  /// NaN in it: it could never be found, nor dropped).
  bool insert(Key key, Value value, std::size_t cost) {
    if (cost > max_cost_ || !(key == key) || entries_.count(key)) return false;
    while (cost_ + cost > max_cost_ && !ages_.empty()) {
      const auto oldest = entries_.find(*ages_.back());
      cost_ -= oldest->second.cost;
      ages_.pop_back();
      entries_.erase(oldest);
    }
    const auto placed = entries_.emplace(std::move(key), Entry{std::move(value), cost, {}}).first;
    ages_.push_front(&placed->first);  // node-based: the key's address outlives rehashing
    placed->second.age = ages_.begin();
    cost_ += cost;
    return true;
  }

  void clear() {
    entries_.clear();
    ages_.clear();
    cost_ = 0;
  }

  std::size_t size() const { return entries_.size(); }
  std::size_t cost() const { return cost_; }
  std::size_t maxCost() const { return max_cost_; }

 private:
  struct Entry {
    Value value;
    std::size_t cost = 0;
    typename std::list<const Key*>::iterator age;
  };
  std::size_t max_cost_;
  std::size_t cost_ = 0;
  std::unordered_map<Key, Entry, Hash> entries_;
  std::list<const Key*> ages_;  // most recently asked first
};

}  // namespace reachgraph::detail
