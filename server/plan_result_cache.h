#pragma once

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "planning/detail/lru_cache.h"

namespace reachgraph::server {

/// Result documents of plans already made, by the canonical text of their
/// request (parsed and written again: key order and spacing aside). A plan
/// is a function of its request: seeded, its budgets counted in checks, not
/// seconds. So a gateway that sends the same table again gets the same plan
/// without planning it again. Keys are compared in full, never by a digest
/// alone; the least recently used go first past `max_bytes`.
class PlanResultCache {
 public:
  struct Stats {
    std::size_t entries = 0;
    std::size_t bytes = 0;
    std::uint64_t hits = 0;
    std::uint64_t misses = 0;
  };

  explicit PlanResultCache(std::size_t max_bytes) : entries_(max_bytes) {}

  /// The result kept for this request, if any (counted as a hit or a miss).
  std::optional<std::string> find(const std::string& canonical_request);
  /// Keeps a result; one larger than the whole budget is not kept.
  void keep(const std::string& canonical_request, std::string result_json);
  Stats stats() const;

 private:
  mutable std::mutex mutex_;
  detail::LruCache<std::string, std::string> entries_;  // cost: request and result bytes
  Stats stats_;
};

}  // namespace reachgraph::server
