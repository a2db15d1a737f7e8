#pragma once

#include <atomic>
#include <string>

#include "server/server_caches.h"
#include "server/worker_pool.h"

namespace reachgraph::server {

/// Runs a stored plan job: reads its request, plans it under its time limit
/// and the cancel flag, and gives the result document (or a problem).
/// Plans the job with `caches`, the server's: a request planned before is
/// answered from its kept result.
JobOutcome planJob(const JobRecord& job, const std::atomic<bool>* cancel, ServerCaches& caches);
/// planJob with ServerCaches::process(): a JobRunner for tests and benchmarks.
JobOutcome runPlanJob(const JobRecord& job, const std::atomic<bool>* cancel);

/// A digest of the request bytes (FNV-1a, hex): logged with the seed so a
/// failure can be reproduced, and compared for Idempotency-Key reuse.
std::string requestDigest(const std::string& body);

}  // namespace reachgraph::server
