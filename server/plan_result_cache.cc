#include "server/plan_result_cache.h"

namespace reachgraph::server {

std::optional<std::string> PlanResultCache::find(const std::string& canonical_request) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string* kept = entries_.find(canonical_request);
  if (kept == nullptr) {
    ++stats_.misses;
    return std::nullopt;
  }
  ++stats_.hits;
  return *kept;
}

void PlanResultCache::keep(const std::string& canonical_request, std::string result_json) {
  const std::size_t size = canonical_request.size() + result_json.size();
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.insert(canonical_request, std::move(result_json), size);
}

PlanResultCache::Stats PlanResultCache::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Stats stats = stats_;
  stats.entries = entries_.size();
  stats.bytes = entries_.cost();
  return stats;
}

}  // namespace reachgraph::server
