#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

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

  explicit PlanResultCache(std::size_t max_bytes) : max_bytes_(max_bytes) {}

  /// The result kept for this request, if any (counted as a hit or a miss).
  std::optional<std::string> find(const std::string& canonical_request);
  /// Keeps a result; one larger than the whole budget is not kept.
  void keep(const std::string& canonical_request, std::string result_json);
  Stats stats() const;

  /// The process's cache, shared by the workers (64 MiB).
  static PlanResultCache& shared();

 private:
  struct Entry {
    std::string result;
    std::list<const std::string*>::iterator age;
  };
  std::size_t max_bytes_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, Entry> entries_;
  std::list<const std::string*> ages_;  // keys, most recently used first
  Stats stats_;
};

}  // namespace reachgraph::server
