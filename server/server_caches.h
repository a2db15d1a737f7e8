#pragma once

#include <cstddef>

#include "planning/planning_caches.h"
#include "server/plan_result_cache.h"

namespace reachgraph::server {

/// What the server keeps from one job to the next, owned by main for the
/// process's life and reported by /metrics: planning's caches, and the
/// results of the plans already made.
struct ServerCaches {
  /// A result of 80 objects is about 1 MB of trajectories; most are 50 kB.
  static constexpr std::size_t kDefaultPlanResultBytes = std::size_t{64} << 20;

  explicit ServerCaches(std::size_t plan_result_bytes = kDefaultPlanResultBytes)
      : results(plan_result_bytes) {}
  ServerCaches(const ServerCaches&) = delete;
  ServerCaches& operator=(const ServerCaches&) = delete;

  PlanningCaches planning;
  PlanResultCache results;

  /// The caches of callers that hold none (tests, benchmarks): one per
  /// process, made on first use.
  static ServerCaches& process();
};

}  // namespace reachgraph::server
