#include "server/plan_result_cache.h"

namespace reachgraph::server {

std::optional<std::string> PlanResultCache::find(const std::string& canonical_request) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = entries_.find(canonical_request);
  if (found == entries_.end()) {
    ++stats_.misses;
    return std::nullopt;
  }
  ++stats_.hits;
  ages_.splice(ages_.begin(), ages_, found->second.age);
  return found->second.result;
}

void PlanResultCache::keep(const std::string& canonical_request, std::string result_json) {
  const std::size_t size = canonical_request.size() + result_json.size();
  std::lock_guard<std::mutex> lock(mutex_);
  if (size > max_bytes_ || entries_.count(canonical_request)) return;
  while (stats_.bytes + size > max_bytes_ && !ages_.empty()) {
    const auto oldest = entries_.find(*ages_.back());
    stats_.bytes -= oldest->first.size() + oldest->second.result.size();
    ages_.pop_back();
    entries_.erase(oldest);
  }
  const auto [kept, inserted] =
      entries_.emplace(canonical_request, Entry{std::move(result_json), {}});
  (void)inserted;
  ages_.push_front(&kept->first);  // node-based map: the key stays where it is
  kept->second.age = ages_.begin();
  stats_.bytes += size;
}

PlanResultCache::Stats PlanResultCache::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Stats stats = stats_;
  stats.entries = entries_.size();
  return stats;
}

PlanResultCache& PlanResultCache::shared() {
  static PlanResultCache cache(std::size_t{64} << 20);
  return cache;
}

}  // namespace reachgraph::server
