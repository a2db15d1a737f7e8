#include "server/job_store.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <mutex>
#include <sys/random.h>

#include "api/json_text.h"
#include "api/problem.h"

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
  ~Statement() { sqlite3_finalize(statement_); }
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
    "error_json, "
    "submitted_at, started_at, finished_at, sequence";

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
  return record;
}

std::string newJobId() {
  // 128 bits from the kernel's random source: a job id is the only thing
  // between a client and another client's plan, so it must not be guessable
  // from ids seen before (as a seeded generator's are). The planners' seeds
  // never come from here.
  unsigned char bits[16];
  std::size_t filled = 0;
  while (filled < sizeof bits) {
    const ssize_t n = getrandom(bits + filled, sizeof bits - filled, 0);
    if (n < 0 && errno != EINTR)
      throw StoreError(std::string("no random bytes for a job id: ") + std::strerror(errno));
    if (n > 0) filled += static_cast<std::size_t>(n);
  }
  static const char* hex = "0123456789abcdef";
  std::string id;
  for (const unsigned char byte : bits) {
    id += hex[byte >> 4];
    id += hex[byte & 15];
  }
  return id;
}

}  // namespace

std::string nowRfc3339() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char buffer[40];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%S", &utc);
  char out[48];
  std::snprintf(out, sizeof out, "%s.%03dZ", buffer, static_cast<int>(millis));
  return out;
}

struct JobStore::Impl {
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
};

JobStore::JobStore(const std::string& path) : impl_(std::make_unique<Impl>()) {
  if (sqlite3_open_v2(path.c_str(), &impl_->db,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string message = impl_->db ? sqlite3_errmsg(impl_->db) : "out of memory";
    sqlite3_close(impl_->db);
    throw StoreError("job store: cannot open " + path + ": " + message);
  }
  sqlite3_busy_timeout(impl_->db, 5000);
  // WAL for concurrent readers; FULL so a committed job survives power loss.
  impl_->exec("PRAGMA journal_mode=WAL;");
  impl_->exec("PRAGMA synchronous=FULL;");
  impl_->exec(
      "CREATE TABLE IF NOT EXISTS jobs ("
      " sequence INTEGER PRIMARY KEY AUTOINCREMENT,"
      " id TEXT NOT NULL UNIQUE, status TEXT NOT NULL, request_json TEXT NOT NULL,"
      " request_digest TEXT NOT NULL, seed INTEGER NOT NULL, idempotency_key TEXT NOT NULL DEFAULT "
      "'',"
      " attempts INTEGER NOT NULL DEFAULT 0, result_json TEXT NOT NULL DEFAULT '',"
      " error_json TEXT NOT NULL DEFAULT '', submitted_at TEXT NOT NULL, started_at TEXT NOT NULL "
      "DEFAULT '',"
      " finished_at TEXT NOT NULL DEFAULT '');"
      "CREATE INDEX IF NOT EXISTS jobs_status ON jobs(status);"
      "CREATE UNIQUE INDEX IF NOT EXISTS jobs_idempotency ON jobs(idempotency_key) WHERE "
      "idempotency_key != '';");
}

JobStore::~JobStore() {
  sqlite3_close(impl_->db);
}

std::string JobStore::insert(const std::string& request_json, const std::string& digest,
                             std::uint64_t seed, const std::string& idempotency_key) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::string id = newJobId();
  Statement insert(impl_->db,
                   "INSERT INTO jobs (id, status, request_json, request_digest, seed, "
                   "idempotency_key, submitted_at)"
                   " VALUES (?, 'queued', ?, ?, ?, ?, ?);");
  insert.bind(1, id).bind(2, request_json).bind(3, digest).bind(4, static_cast<std::int64_t>(seed));
  insert.bind(5, idempotency_key).bind(6, nowRfc3339());
  insert.step();
  return id;
}

std::optional<JobRecord> JobStore::get(const std::string& id) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement select(impl_->db,
                   (std::string("SELECT ") + kColumns + " FROM jobs WHERE id = ?;").c_str());
  select.bind(1, id);
  if (!select.step()) return std::nullopt;
  return readRecord(select);
}

std::optional<JobRecord> JobStore::findByIdempotencyKey(const std::string& key) const {
  if (key.empty()) return std::nullopt;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement select(
      impl_->db,
      (std::string("SELECT ") + kColumns + " FROM jobs WHERE idempotency_key = ?;").c_str());
  select.bind(1, key);
  if (!select.step()) return std::nullopt;
  return readRecord(select);
}

bool JobStore::markRunning(const std::string& id) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement update(impl_->db,
                   "UPDATE jobs SET status = 'running', attempts = attempts + 1, started_at = ?"
                   " WHERE id = ? AND status = 'queued';");
  update.bind(1, nowRfc3339()).bind(2, id);
  update.step();
  return update.changes() == 1;
}

bool JobStore::markFinished(const std::string& id, JobStatus status, const std::string& result_json,
                            const std::string& error_json) {
  if (status != JobStatus::kSucceeded && status != JobStatus::kFailed)
    throw std::invalid_argument(std::string("not a final status: ") + jobStatusName(status));
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement update(impl_->db,
                   "UPDATE jobs SET status = ?, result_json = ?, error_json = ?, finished_at = ?"
                   " WHERE id = ? AND status = 'running';");
  update.bind(1, std::string(jobStatusName(status)))
      .bind(2, result_json)
      .bind(3, error_json)
      .bind(4, nowRfc3339())
      .bind(5, id);
  update.step();
  return update.changes() == 1;
}

bool JobStore::cancel(const std::string& id) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement update(impl_->db,
                   "UPDATE jobs SET status = 'cancelled', finished_at = ?"
                   " WHERE id = ? AND status IN ('queued', 'running');");
  update.bind(1, nowRfc3339()).bind(2, id);
  update.step();
  return update.changes() == 1;
}

bool JobStore::requeue(const std::string& id) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement update(impl_->db,
                   "UPDATE jobs SET status = 'queued' WHERE id = ? AND status = 'running';");
  update.bind(1, id);
  update.step();
  return update.changes() == 1;
}

std::vector<std::string> JobStore::recover(int max_attempts) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->exec("BEGIN IMMEDIATE;");
  try {
    Statement fail(impl_->db,
                   "UPDATE jobs SET status = 'failed', finished_at = ?, error_json = ?"
                   " WHERE status = 'running' AND attempts >= ?;");
    fail.bind(1, nowRfc3339())
        .bind(2, api::jsonText(api::problemDocument(
                     "attempts-exhausted", "The job was interrupted too often", 500,
                     "the server stopped while running this job on each of its attempts")))
        .bind(3, static_cast<std::int64_t>(max_attempts));
    fail.step();
    Statement requeue(impl_->db, "UPDATE jobs SET status = 'queued' WHERE status = 'running';");
    requeue.step();
    impl_->exec("COMMIT;");
  } catch (...) {
    impl_->exec("ROLLBACK;");
    throw;
  }
  Statement select(impl_->db, "SELECT id FROM jobs WHERE status = 'queued' ORDER BY sequence;");
  std::vector<std::string> ids;
  while (select.step()) ids.push_back(select.text(0));
  return ids;
}

std::vector<JobRecord> JobStore::list(std::optional<JobStatus> status, int limit,
                                      std::int64_t before) const {
  const std::string wanted = status ? jobStatusName(*status) : "";
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement select(impl_->db, (std::string("SELECT ") + kColumns +
                               " FROM jobs WHERE (? = '' OR status = ?) AND (? = 0 OR sequence < ?)"
                               " ORDER BY sequence DESC LIMIT ?;")
                                  .c_str());
  select.bind(1, wanted).bind(2, wanted).bind(3, before).bind(4, before).bind(
      5, static_cast<std::int64_t>(limit));
  std::vector<JobRecord> out;
  while (select.step()) out.push_back(readRecord(select));
  return out;
}

std::vector<std::pair<JobStatus, long>> JobStore::countByStatus() const {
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

long JobStore::purgeFinished(long keep) {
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
