#pragma once

#include <memory>
#include <string>

#include "server/job_store.h"

namespace reachgraph::server {

/// The job store that several replicas share: PostgreSQL through libpq.
/// Workers claim the oldest queued job with FOR UPDATE SKIP LOCKED; leases
/// run on the database's clock; a trigger NOTIFYs every change of a job's
/// status, which a thread of each replica LISTENs to and feeds changes()
/// with. Submissions are serialised by an advisory lock, so the queue's
/// bound and the idempotency keys (also a unique index) hold across
/// replicas. A lost connection is opened again on the next call; until then
/// calls throw StoreError.
class PostgresJobStore : public JobStore {
 public:
  /// Connects to `url` (postgresql://user@host:port/dbname) and creates or
  /// migrates the schema. Throws StoreError when it cannot.
  explicit PostgresJobStore(const std::string& url);
  ~PostgresJobStore() override;
  PostgresJobStore(const PostgresJobStore&) = delete;
  PostgresJobStore& operator=(const PostgresJobStore&) = delete;

  /// The schema version this code writes (the table reachgraph_schema).
  static constexpr int kSchemaVersion = 1;

  Submitted submit(const NewJob& job, std::size_t max_queued) override;
  std::optional<JobRecord> get(const std::string& id) const override;
  std::optional<JobRecord> findByIdempotencyKey(const std::string& key) const override;
  std::optional<JobRecord> claim(const std::string& owner,
                                 std::chrono::milliseconds lease) override;
  bool renew(const std::string& id, std::int64_t token, std::chrono::milliseconds lease) override;
  bool finish(const std::string& id, std::int64_t token, JobStatus status,
              const std::string& result_json, const std::string& error_json) override;
  bool release(const std::string& id, std::int64_t token) override;
  bool cancel(const std::string& id) override;
  long requeueExpired(int max_attempts) override;
  std::vector<std::string> recover(int max_attempts) override;
  std::vector<JobRecord> list(std::optional<JobStatus> status, int limit,
                              std::int64_t before) const override;
  std::vector<std::pair<JobStatus, long>> countByStatus() const override;
  std::size_t queuedCount() const override;
  long purgeFinished(long keep) override;
  bool reachable() const override;
  JobChangeFeed& changes() override { return changes_; }

 private:
  struct Impl;
  JobChangeFeed changes_;  // before impl_: its listener thread publishes here until it stops
  std::unique_ptr<Impl> impl_;
};

}  // namespace reachgraph::server
