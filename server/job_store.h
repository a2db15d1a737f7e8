#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "server/job_change_feed.h"
#include "server/job_status.h"

namespace reachgraph::server {

/// One plan job as the store keeps it.
struct JobRecord {
  std::string id;
  JobStatus status = JobStatus::kQueued;
  std::string request_json;
  std::string request_digest;
  std::uint64_t seed = 0;
  std::string idempotency_key;                        ///< empty when none was given
  int attempts = 0;                                   ///< times a worker claimed it
  std::string result_json;                            ///< when succeeded
  std::string error_json;                             ///< when failed: a problem document
  std::string submitted_at, started_at, finished_at;  ///< RFC 3339, empty until set
  std::int64_t sequence = 0;                          ///< insertion order: the list cursor
  std::string lease_owner;       ///< the replica whose worker holds it; empty when none does
  std::int64_t lease_token = 0;  ///< the fencing token: one more at every claim
};

/// A job to store, as a client submitted it.
struct NewJob {
  std::string request_json;
  std::string request_digest;
  std::uint64_t seed = 0;
  std::string idempotency_key;  ///< empty: none
};

/// What submit() did: stored the job, found the key's job, or refused.
enum class SubmitOutcome { kCreated, kExisting, kQueueFull };

struct Submitted {
  SubmitOutcome outcome = SubmitOutcome::kCreated;
  std::optional<JobRecord> job;  ///< the new or existing job; none when refused
};

/// Thrown when the database cannot be opened, reached or written; the
/// message says which. The server answers 503 to it: nothing was accepted.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The durable job store, and the shared queue the workers claim from.
/// Every write is committed before the call returns. A running job is held
/// by a lease (a replica's id, an expiry, a fencing token); its result is
/// written only with the token of the lease that holds it, so a worker
/// whose lease lapsed and was claimed again cannot overwrite the newer
/// attempt's. Safe to use from several threads. Two backends:
/// SqliteJobStore (one process) and PostgresJobStore (several replicas).
class JobStore {
 public:
  virtual ~JobStore() = default;

  /// Stores a new queued job, unless its idempotency key names a stored job
  /// (kExisting, that job) or `max_queued` jobs are queued already
  /// (kQueueFull): decided atomically, for every process on the database.
  virtual Submitted submit(const NewJob& job, std::size_t max_queued) = 0;
  virtual std::optional<JobRecord> get(const std::string& id) const = 0;
  /// The job created with this Idempotency-Key, if any.
  virtual std::optional<JobRecord> findByIdempotencyKey(const std::string& key) const = 0;

  /// The oldest queued job, now running under a lease of `owner` for
  /// `lease`, counting the attempt; nullopt when none is queued.
  virtual std::optional<JobRecord> claim(const std::string& owner,
                                         std::chrono::milliseconds lease) = 0;
  /// Extends the lease `token` holds by `lease` from now; false when the
  /// job is no longer running under that token (cancelled, or lapsed and
  /// taken back): the worker then stops and writes nothing.
  virtual bool renew(const std::string& id, std::int64_t token,
                     std::chrono::milliseconds lease) = 0;
  /// running -> succeeded or failed with its result or problem document,
  /// only while `token` holds the lease; false (nothing written) otherwise.
  virtual bool finish(const std::string& id, std::int64_t token, JobStatus status,
                      const std::string& result_json, const std::string& error_json) = 0;
  /// running -> queued, for a shutdown that left it unfinished; only while
  /// `token` holds the lease.
  virtual bool release(const std::string& id, std::int64_t token) = 0;
  /// queued or running -> cancelled; false when it had finished already.
  virtual bool cancel(const std::string& id) = 0;
  /// Running jobs whose lease has lapsed go back to the queue, or fail
  /// with attempts-exhausted once they have had `max_attempts`; returns
  /// how many were touched.
  virtual long requeueExpired(int max_attempts) = 0;

  /// At start: jobs no live worker holds go back to the queue (or fail after
  /// `max_attempts`), as requeueExpired, and SQLite's store, which only one
  /// process opens, takes every running job for orphaned; returns every
  /// queued id, oldest first.
  virtual std::vector<std::string> recover(int max_attempts) = 0;

  /// Newest first; `status` nullopt for all; `before` a sequence (0: from the newest).
  virtual std::vector<JobRecord> list(std::optional<JobStatus> status, int limit,
                                      std::int64_t before) const = 0;
  /// Counts by status.
  virtual std::vector<std::pair<JobStatus, long>> countByStatus() const = 0;
  /// Queued jobs, across every process on the database.
  virtual std::size_t queuedCount() const = 0;
  /// Deletes finished jobs beyond the newest `keep`; returns how many.
  virtual long purgeFinished(long keep) = 0;
  /// Whether the database answers now (a round trip for a remote one).
  virtual bool reachable() const = 0;

  /// Every change of a job's status, by this process or (through the
  /// database) any other: waits for a job's end and cancels wake on it.
  virtual JobChangeFeed& changes() = 0;

  /// submit() with no queue bound: the job's id (the existing job's for a key used before).
  std::string insert(const std::string& request_json, const std::string& digest, std::uint64_t seed,
                     const std::string& idempotency_key) {
    return submit(NewJob{request_json, digest, seed, idempotency_key}, SIZE_MAX).job->id;
  }
};

/// Opens the store the database setting names: a `postgresql://` (or
/// `postgres://`) URL for PostgreSQL, anything else a SQLite file
/// (":memory:" for tests). Throws StoreError.
std::unique_ptr<JobStore> openJobStore(const std::string& db);
/// Whether `db` names a PostgreSQL database rather than a file.
bool isPostgresUrl(const std::string& db);
/// `db` with any password in it replaced by "***", for the log.
std::string redactedDatabase(const std::string& db);

/// The current time in RFC 3339 (UTC, milliseconds).
std::string nowRfc3339();
/// A new job id: 128 bits from the kernel's random source, in hex.
std::string newJobId();
/// The problem document of a job that failed because its attempts ran out.
std::string attemptsExhaustedProblem();

}  // namespace reachgraph::server
