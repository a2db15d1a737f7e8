#pragma once

#include <memory>
#include <string>

#include "server/job_store.h"

namespace reachgraph::server {

/// The job store of one process: SQLite in WAL mode with synchronous=FULL,
/// so a job is on disk before submit() returns and survives a crash. Leases
/// run on this process's clock; the change feed hears this store's own
/// writes. One connection behind a mutex.
class SqliteJobStore : public JobStore {
 public:
  /// Opens (or creates, or migrates to the current schema version) the
  /// database at `path`; ":memory:" for tests. Throws StoreError.
  explicit SqliteJobStore(const std::string& path);
  ~SqliteJobStore() override;
  SqliteJobStore(const SqliteJobStore&) = delete;
  SqliteJobStore& operator=(const SqliteJobStore&) = delete;

  /// The schema version this code writes (PRAGMA user_version).
  static constexpr int kSchemaVersion = 2;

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
  bool reachable() const override { return true; }
  JobChangeFeed& changes() override { return changes_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  JobChangeFeed changes_;
};

}  // namespace reachgraph::server
