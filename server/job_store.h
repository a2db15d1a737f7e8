#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "server/job_status.h"

struct sqlite3;

namespace reachgraph::server {

/// One plan job as the store keeps it.
struct JobRecord {
  std::string id;
  JobStatus status = JobStatus::kQueued;
  std::string request_json;
  std::string request_digest;
  std::uint64_t seed = 0;
  std::string idempotency_key;                        ///< empty when none was given
  int attempts = 0;                                   ///< times a worker started it
  std::string result_json;                            ///< when succeeded
  std::string error_json;                             ///< when failed: a problem document
  std::string submitted_at, started_at, finished_at;  ///< RFC 3339, empty until set
  std::int64_t sequence = 0;                          ///< insertion order: the list cursor
};

/// Thrown when the database cannot be opened or written; the message says which.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The durable job store: SQLite in WAL mode with synchronous=FULL, so a job
/// is on disk before insert() returns and survives a crash of the process.
/// Safe to use from several threads (one connection behind a mutex).
class JobStore {
 public:
  /// Opens (or creates) the database at `path`; ":memory:" for tests.
  explicit JobStore(const std::string& path);
  ~JobStore();
  JobStore(const JobStore&) = delete;
  JobStore& operator=(const JobStore&) = delete;

  /// Stores a new queued job and returns its id, durably.
  std::string insert(const std::string& request_json, const std::string& digest, std::uint64_t seed,
                     const std::string& idempotency_key);
  std::optional<JobRecord> get(const std::string& id) const;
  /// The job created with this Idempotency-Key, if any.
  std::optional<JobRecord> findByIdempotencyKey(const std::string& key) const;

  /// queued -> running, counting the attempt; false when it was not queued.
  bool markRunning(const std::string& id);
  /// running -> succeeded or failed with its result or problem document.
  bool markFinished(const std::string& id, JobStatus status, const std::string& result_json,
                    const std::string& error_json);
  /// queued or running -> cancelled; false when it had finished already.
  bool cancel(const std::string& id);
  /// running -> queued: a shutdown that left it unfinished.
  bool requeue(const std::string& id);

  /// After a restart: jobs that were running go back to the queue (or fail
  /// once they have had `max_attempts`); returns every queued id, oldest first.
  std::vector<std::string> recover(int max_attempts);

  /// Newest first; `status` nullopt for all; `before` a sequence (0: from the newest).
  std::vector<JobRecord> list(std::optional<JobStatus> status, int limit,
                              std::int64_t before) const;
  /// Counts by status.
  std::vector<std::pair<JobStatus, long>> countByStatus() const;
  /// Deletes finished jobs beyond the newest `keep`; returns how many.
  long purgeFinished(long keep);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The current time in RFC 3339 (UTC, milliseconds).
std::string nowRfc3339();

}  // namespace reachgraph::server
