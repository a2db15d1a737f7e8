#include "server/sqlite_job_store.h"

#include <chrono>
#include <mutex>

#include <sqlite3.h>

namespace reachgraph::server {

namespace {

// A prepared statement that finalizes itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK) {
      throw StoreError(std::string("job store: cannot prepare statement: ") + sqlite3_errmsg(db));
    }
  }
  Statement(sqlite3* db, const std::string& sql) : Statement(db, sql.c_str()) {}
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& bind(int index, const std::string& text) {
    sqlite3_bind_text(statement_, index, text.data(), static_cast<int>(text.size()),
                      SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int index, std::int64_t value) {
    sqlite3_bind_int64(statement_, index, value);
    return *this;
  }
  // True while rows come; throws on an error.
  bool step() {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw StoreError(std::string("job store: ") + sqlite3_errmsg(db_));
  }
  std::string text(int column) const {
    const auto* data = sqlite3_column_text(statement_, column);
    return data ? std::string(reinterpret_cast<const char*>(data),
                              sqlite3_column_bytes(statement_, column))
                : std::string();
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(statement_, column); }
  int changes() const { return sqlite3_changes(db_); }

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

constexpr const char* kColumns =
    "id, status, request_json, request_digest, seed, idempotency_key, attempts, result_json, "
    "error_json, submitted_at, started_at, finished_at, sequence, lease_owner, lease_token";

JobRecord readRecord(const Statement& row) {
  JobRecord record;
  record.id = row.text(0);
  const std::string status = row.text(1);
  const std::optional<JobStatus> known = jobStatusFromName(status);
  if (!known)
    throw StoreError("job " + record.id + " has a status the store does not know: '" + status +
                     "'");
  record.status = *known;
  record.request_json = row.text(2);
  record.request_digest = row.text(3);
  record.seed = static_cast<std::uint64_t>(row.integer(4));
  record.idempotency_key = row.text(5);
  record.attempts = static_cast<int>(row.integer(6));
  record.result_json = row.text(7);
  record.error_json = row.text(8);
  record.submitted_at = row.text(9);
  record.started_at = row.text(10);
  record.finished_at = row.text(11);
  record.sequence = row.integer(12);
  record.lease_owner = row.text(13);
  record.lease_token = row.integer(14);
  return record;
}

// Leases are kept in milliseconds of this process's clock since the epoch.
std::int64_t nowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// What each schema version adds, in order; version N is the first N steps.
constexpr const char* kMigrations[] = {
    // 1: the jobs (the first servers made this table without a version).
    "CREATE TABLE IF NOT EXISTS jobs ("
    " sequence INTEGER PRIMARY KEY AUTOINCREMENT,"
    " id TEXT NOT NULL UNIQUE, status TEXT NOT NULL, request_json TEXT NOT NULL,"
    " request_digest TEXT NOT NULL, seed INTEGER NOT NULL,"
    " idempotency_key TEXT NOT NULL DEFAULT '', attempts INTEGER NOT NULL DEFAULT 0,"
    " result_json TEXT NOT NULL DEFAULT '', error_json TEXT NOT NULL DEFAULT '',"
    " submitted_at TEXT NOT NULL, started_at TEXT NOT NULL DEFAULT '',"
    " finished_at TEXT NOT NULL DEFAULT '');"
    "CREATE INDEX IF NOT EXISTS jobs_status ON jobs(status);"
    "CREATE UNIQUE INDEX IF NOT EXISTS jobs_idempotency ON jobs(idempotency_key)"
    " WHERE idempotency_key != '';",
    // 2: leases, claimed from the oldest queued job.
    "ALTER TABLE jobs ADD COLUMN lease_owner TEXT NOT NULL DEFAULT '';"
    "ALTER TABLE jobs ADD COLUMN lease_token INTEGER NOT NULL DEFAULT 0;"
    "ALTER TABLE jobs ADD COLUMN lease_expires_ms INTEGER NOT NULL DEFAULT 0;"
    "CREATE INDEX IF NOT EXISTS jobs_queued ON jobs(sequence) WHERE status = 'queued';",
};
static_assert(std::size(kMigrations) == SqliteJobStore::kSchemaVersion);

// A change to tell the feed once the store's lock is released.
struct Change {
  std::string id;
  JobStatus status;
};

}  // namespace

struct SqliteJobStore::Impl {
  sqlite3* db = nullptr;
  mutable std::mutex mutex;

  void exec(const char* sql) {
    char* message = nullptr;
    if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string text = message ? message : "unknown error";
      sqlite3_free(message);
      throw StoreError("job store: " + text);
    }
  }
  // Runs `body` in one write transaction, rolled back when it throws.
  template <class Body>
  auto transaction(Body&& body) {
    exec("BEGIN IMMEDIATE;");
    try {
      auto out = body();
      exec("COMMIT;");
      return out;
    } catch (...) {
      exec("ROLLBACK;");
      throw;
    }
  }
  void migrate(const std::string& path) {
    Statement version(db, "PRAGMA user_version;");
    version.step();
    const int found = static_cast<int>(version.integer(0));
    if (found > kSchemaVersion)
      throw StoreError("job store: " + path + " has schema version " + std::to_string(found) +
                       ", newer than this server's " + std::to_string(kSchemaVersion));
    transaction([&] {
      for (int step = found; step < kSchemaVersion; ++step) exec(kMigrations[step]);
      exec(("PRAGMA user_version = " + std::to_string(kSchemaVersion) + ";").c_str());
      return 0;
    });
  }
};

SqliteJobStore::SqliteJobStore(const std::string& path) : impl_(std::make_unique<Impl>()) {
  if (sqlite3_open_v2(path.c_str(), &impl_->db,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string message = impl_->db ? sqlite3_errmsg(impl_->db) : "out of memory";
    sqlite3_close(impl_->db);
    throw StoreError("job store: cannot open " + path + ": " + message);
  }
  try {
    sqlite3_busy_timeout(impl_->db, 5000);
    // WAL for concurrent readers; FULL so a committed job survives power loss.
    impl_->exec("PRAGMA journal_mode=WAL;");
    impl_->exec("PRAGMA synchronous=FULL;");
    impl_->migrate(path);
  } catch (...) {
    sqlite3_close(impl_->db);
    throw;
  }
}

SqliteJobStore::~SqliteJobStore() {
  sqlite3_close(impl_->db);
}

Submitted SqliteJobStore::submit(const NewJob& job, std::size_t max_queued) {
  Submitted out;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    out = impl_->transaction([&] {
      Submitted submitted;
      if (!job.idempotency_key.empty()) {
        Statement existing(
            impl_->db, std::string("SELECT ") + kColumns + " FROM jobs WHERE idempotency_key = ?;");
        existing.bind(1, job.idempotency_key);
        if (existing.step()) return Submitted{SubmitOutcome::kExisting, readRecord(existing)};
      }
      Statement queued(impl_->db, "SELECT COUNT(*) FROM jobs WHERE status = 'queued';");
      queued.step();
      if (static_cast<std::uint64_t>(queued.integer(0)) >= max_queued)
        return Submitted{SubmitOutcome::kQueueFull, std::nullopt};
      Statement insert(impl_->db, std::string("INSERT INTO jobs (id, status, request_json, "
                                              "request_digest, seed, idempotency_key, "
                                              "submitted_at) VALUES (?, 'queued', ?, ?, ?, ?, ?)"
                                              " RETURNING ") +
                                      kColumns + ";");
      insert.bind(1, newJobId()).bind(2, job.request_json).bind(3, job.request_digest);
      insert.bind(4, static_cast<std::int64_t>(job.seed))
          .bind(5, job.idempotency_key)
          .bind(6, nowRfc3339());
      insert.step();
      submitted.job = readRecord(insert);
      while (insert.step()) {
      }
      return submitted;
    });
  }
  if (out.outcome == SubmitOutcome::kCreated) changes_.publish(out.job->id, JobStatus::kQueued);
  return out;
}

std::optional<JobRecord> SqliteJobStore::get(const std::string& id) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement select(impl_->db, std::string("SELECT ") + kColumns + " FROM jobs WHERE id = ?;");
  select.bind(1, id);
  if (!select.step()) return std::nullopt;
  return readRecord(select);
}

std::optional<JobRecord> SqliteJobStore::findByIdempotencyKey(const std::string& key) const {
  if (key.empty()) return std::nullopt;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement select(impl_->db,
                   std::string("SELECT ") + kColumns + " FROM jobs WHERE idempotency_key = ?;");
  select.bind(1, key);
  if (!select.step()) return std::nullopt;
  return readRecord(select);
}

std::optional<JobRecord> SqliteJobStore::claim(const std::string& owner,
                                               std::chrono::milliseconds lease) {
  std::optional<JobRecord> job;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    // One statement: the oldest queued job is taken whole or not at all.
    Statement update(impl_->db,
                     std::string("UPDATE jobs SET status = 'running', attempts = attempts + 1,"
                                 " lease_token = lease_token + 1, lease_owner = ?,"
                                 " lease_expires_ms = ?, started_at = ?"
                                 " WHERE sequence = (SELECT sequence FROM jobs"
                                 "  WHERE status = 'queued' ORDER BY sequence LIMIT 1)"
                                 " RETURNING ") +
                         kColumns + ";");
    update.bind(1, owner).bind(2, nowMs() + lease.count()).bind(3, nowRfc3339());
    if (update.step()) job = readRecord(update);
    while (update.step()) {
    }
  }
  if (job) changes_.publish(job->id, JobStatus::kRunning);
  return job;
}

bool SqliteJobStore::renew(const std::string& id, std::int64_t token,
                           std::chrono::milliseconds lease) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement update(impl_->db,
                   "UPDATE jobs SET lease_expires_ms = ?"
                   " WHERE id = ? AND lease_token = ? AND status = 'running';");
  update.bind(1, nowMs() + lease.count()).bind(2, id).bind(3, token);
  update.step();
  return update.changes() == 1;
}

bool SqliteJobStore::finish(const std::string& id, std::int64_t token, JobStatus status,
                            const std::string& result_json, const std::string& error_json) {
  if (status != JobStatus::kSucceeded && status != JobStatus::kFailed)
    throw std::invalid_argument(std::string("not a final status: ") + jobStatusName(status));
  bool written = false;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    Statement update(impl_->db,
                     "UPDATE jobs SET status = ?, result_json = ?, error_json = ?, finished_at = ?,"
                     " lease_owner = '' WHERE id = ? AND lease_token = ? AND status = 'running';");
    update.bind(1, std::string(jobStatusName(status)))
        .bind(2, result_json)
        .bind(3, error_json)
        .bind(4, nowRfc3339())
        .bind(5, id)
        .bind(6, token);
    update.step();
    written = update.changes() == 1;
  }
  if (written) changes_.publish(id, status);
  return written;
}

bool SqliteJobStore::release(const std::string& id, std::int64_t token) {
  bool released = false;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    Statement update(impl_->db,
                     "UPDATE jobs SET status = 'queued', lease_owner = ''"
                     " WHERE id = ? AND lease_token = ? AND status = 'running';");
    update.bind(1, id).bind(2, token);
    update.step();
    released = update.changes() == 1;
  }
  if (released) changes_.publish(id, JobStatus::kQueued);
  return released;
}

bool SqliteJobStore::cancel(const std::string& id) {
  bool cancelled = false;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    Statement update(impl_->db,
                     "UPDATE jobs SET status = 'cancelled', finished_at = ?, lease_owner = ''"
                     " WHERE id = ? AND status IN ('queued', 'running');");
    update.bind(1, nowRfc3339()).bind(2, id);
    update.step();
    cancelled = update.changes() == 1;
  }
  if (cancelled) changes_.publish(id, JobStatus::kCancelled);
  return cancelled;
}

namespace {

// Running jobs that match `condition` (bound from index 4 by `bind`) back to
// the queue, or failed once they have had `max_attempts`.
template <class Bind>
std::vector<Change> requeueWhere(sqlite3* db, const std::string& condition, int max_attempts,
                                 Bind&& bind) {
  Statement update(db,
                   "UPDATE jobs SET lease_owner = '',"
                   " status = CASE WHEN attempts >= ?1 THEN 'failed' ELSE 'queued' END,"
                   " error_json = CASE WHEN attempts >= ?1 THEN ?2 ELSE error_json END,"
                   " finished_at = CASE WHEN attempts >= ?1 THEN ?3 ELSE finished_at END"
                   " WHERE status = 'running' AND " +
                       condition + " RETURNING id, status;");
  update.bind(1, static_cast<std::int64_t>(max_attempts))
      .bind(2, attemptsExhaustedProblem())
      .bind(3, nowRfc3339());
  bind(update);
  std::vector<Change> changes;
  while (update.step())
    changes.push_back(
        {update.text(0), jobStatusFromName(update.text(1)).value_or(JobStatus::kQueued)});
  return changes;
}

}  // namespace

long SqliteJobStore::requeueExpired(int max_attempts) {
  std::vector<Change> changes;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    changes = requeueWhere(impl_->db, "lease_expires_ms < ?4", max_attempts,
                           [](Statement& update) { update.bind(4, nowMs()); });
  }
  for (const Change& change : changes) changes_.publish(change.id, change.status);
  return static_cast<long>(changes.size());
}

std::vector<std::string> SqliteJobStore::recover(int max_attempts) {
  std::vector<std::string> ids;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    // One process opens this file: whatever was running, its worker is gone.
    impl_->transaction(
        [&] { return requeueWhere(impl_->db, "1 = 1", max_attempts, [](Statement&) {}); });
    Statement select(impl_->db, "SELECT id FROM jobs WHERE status = 'queued' ORDER BY sequence;");
    while (select.step()) ids.push_back(select.text(0));
  }
  changes_.publish("", std::nullopt);
  return ids;
}

std::vector<JobRecord> SqliteJobStore::list(std::optional<JobStatus> status, int limit,
                                            std::int64_t before) const {
  const std::string wanted = status ? jobStatusName(*status) : "";
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement select(impl_->db, std::string("SELECT ") + kColumns +
                                  " FROM jobs WHERE (? = '' OR status = ?) AND (? = 0 OR sequence "
                                  "< ?) ORDER BY sequence DESC LIMIT ?;");
  select.bind(1, wanted).bind(2, wanted).bind(3, before).bind(4, before).bind(
      5, static_cast<std::int64_t>(limit));
  std::vector<JobRecord> out;
  while (select.step()) out.push_back(readRecord(select));
  return out;
}

std::vector<std::pair<JobStatus, long>> SqliteJobStore::countByStatus() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement select(impl_->db, "SELECT status, COUNT(*) FROM jobs GROUP BY status ORDER BY status;");
  std::vector<std::pair<JobStatus, long>> out;
  while (select.step()) {
    const std::optional<JobStatus> status = jobStatusFromName(select.text(0));
    if (!status)
      throw StoreError("jobs with a status the store does not know: '" + select.text(0) + "'");
    out.emplace_back(*status, static_cast<long>(select.integer(1)));
  }
  return out;
}

std::size_t SqliteJobStore::queuedCount() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement select(impl_->db, "SELECT COUNT(*) FROM jobs WHERE status = 'queued';");
  select.step();
  return static_cast<std::size_t>(select.integer(0));
}

long SqliteJobStore::purgeFinished(long keep) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement purge(
      impl_->db,
      "DELETE FROM jobs WHERE status IN ('succeeded', 'failed', 'cancelled') AND sequence NOT IN"
      " (SELECT sequence FROM jobs WHERE status IN ('succeeded', 'failed', 'cancelled')"
      "  ORDER BY sequence DESC LIMIT ?);");
  purge.bind(1, static_cast<std::int64_t>(keep));
  purge.step();
  return purge.changes();
}

}  // namespace reachgraph::server
