#include "server/postgres_job_store.h"

#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <functional>
#include <libpq-fe.h>
#include <mutex>
#include <poll.h>
#include <thread>

namespace reachgraph::server {

namespace {

// Advisory lock keys (arbitrary, fixed): one for migrating the schema, one
// that serialises submissions so the queue's bound holds across replicas.
constexpr const char* kMigrationLock = "7340031001";
constexpr const char* kSubmitLock = "7340031002";
// Connections a replica keeps for its threads, besides the listener's.
constexpr std::size_t kConnections = 4;

constexpr const char* kColumns =
    "id, status, request_json, request_digest, seed, idempotency_key, attempts, result_json, "
    "error_json, submitted_at, started_at, finished_at, sequence, lease_owner, lease_token";

// What each schema version adds, in order; version N is the first N steps.
constexpr const char* kMigrations[] = {
    // 1: the jobs, their leases, and a NOTIFY for every change of status.
    "CREATE TABLE reachgraph_jobs ("
    " sequence bigserial PRIMARY KEY,"
    " id text NOT NULL UNIQUE, status text NOT NULL, request_json text NOT NULL,"
    " request_digest text NOT NULL, seed bigint NOT NULL,"
    " idempotency_key text NOT NULL DEFAULT '', attempts integer NOT NULL DEFAULT 0,"
    " result_json text NOT NULL DEFAULT '', error_json text NOT NULL DEFAULT '',"
    " submitted_at text NOT NULL, started_at text NOT NULL DEFAULT '',"
    " finished_at text NOT NULL DEFAULT '',"
    " lease_owner text NOT NULL DEFAULT '', lease_token bigint NOT NULL DEFAULT 0,"
    " lease_expires timestamptz);"
    "CREATE INDEX reachgraph_jobs_status ON reachgraph_jobs(status);"
    "CREATE INDEX reachgraph_jobs_queued ON reachgraph_jobs(sequence) WHERE status = 'queued';"
    "CREATE UNIQUE INDEX reachgraph_jobs_idempotency ON reachgraph_jobs(idempotency_key)"
    " WHERE idempotency_key <> '';"
    "CREATE FUNCTION reachgraph_job_changed() RETURNS trigger LANGUAGE plpgsql AS $$"
    " BEGIN"
    "  IF TG_OP = 'UPDATE' AND OLD.status = NEW.status THEN RETURN NULL; END IF;"
    "  PERFORM pg_notify('reachgraph_jobs', NEW.id || ' ' || NEW.status);"
    "  RETURN NULL;"
    " END $$;"
    "CREATE TRIGGER reachgraph_jobs_changed AFTER INSERT OR UPDATE OF status ON reachgraph_jobs"
    " FOR EACH ROW EXECUTE FUNCTION reachgraph_job_changed();",
};
static_assert(std::size(kMigrations) == PostgresJobStore::kSchemaVersion);

// A query's result, cleared when it goes.
class Result {
 public:
  explicit Result(PGresult* result) : result_(result) {}
  ~Result() { PQclear(result_); }
  Result(Result&& other) noexcept : result_(other.result_) { other.result_ = nullptr; }
  Result(const Result&) = delete;
  Result& operator=(const Result&) = delete;
  Result& operator=(Result&&) = delete;
  bool ok() const {
    const ExecStatusType status = PQresultStatus(result_);
    return status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK;
  }
  std::string error() const {
    std::string message = result_ ? PQresultErrorMessage(result_) : "no result";
    while (!message.empty() && message.back() == '\n') message.pop_back();
    return message;
  }
  int rows() const { return PQntuples(result_); }
  std::string text(int row, int column) const {
    return std::string(PQgetvalue(result_, row, column),
                       static_cast<std::size_t>(PQgetlength(result_, row, column)));
  }
  std::int64_t integer(int row, int column) const { return std::stoll(text(row, column)); }
  long affected() const { return std::atol(PQcmdTuples(result_)); }

 private:
  PGresult* result_;
};

JobRecord readRecord(const Result& rows, int row) {
  JobRecord record;
  record.id = rows.text(row, 0);
  const std::string status = rows.text(row, 1);
  const std::optional<JobStatus> known = jobStatusFromName(status);
  if (!known)
    throw StoreError("job " + record.id + " has a status the store does not know: '" + status +
                     "'");
  record.status = *known;
  record.request_json = rows.text(row, 2);
  record.request_digest = rows.text(row, 3);
  record.seed = static_cast<std::uint64_t>(rows.integer(row, 4));
  record.idempotency_key = rows.text(row, 5);
  record.attempts = static_cast<int>(rows.integer(row, 6));
  record.result_json = rows.text(row, 7);
  record.error_json = rows.text(row, 8);
  record.submitted_at = rows.text(row, 9);
  record.started_at = rows.text(row, 10);
  record.finished_at = rows.text(row, 11);
  record.sequence = rows.integer(row, 12);
  record.lease_owner = rows.text(row, 13);
  record.lease_token = rows.integer(row, 14);
  return record;
}

std::optional<JobRecord> firstRecord(const Result& rows) {
  if (rows.rows() == 0) return std::nullopt;
  return readRecord(rows, 0);
}

// Opens a connection: the URL's settings, a bounded connect time unless the
// URL says otherwise. Throws StoreError with libpq's reason.
PGconn* connectTo(const std::string& url) {
  const char* keywords[] = {"connect_timeout", "application_name", "dbname", nullptr};
  const char* values[] = {"3", "reachgraph-server", url.c_str(), nullptr};
  PGconn* connection = PQconnectdbParams(keywords, values, /*expand_dbname=*/1);
  if (!connection) throw StoreError("job store: out of memory connecting to PostgreSQL");
  if (PQstatus(connection) != CONNECTION_OK) {
    std::string message = PQerrorMessage(connection);
    PQfinish(connection);
    while (!message.empty() && message.back() == '\n') message.pop_back();
    throw StoreError("job store: cannot reach PostgreSQL: " + message);
  }
  PQsetNoticeProcessor(
      connection, [](void*, const char*) {}, nullptr);  // "already exists" notices are expected
  return connection;
}

// One connection taken from the pool for a few statements; back to the pool
// when it goes, or closed when it broke.
class Session {
 public:
  Session(PGconn* connection, std::function<void(PGconn*, bool broken)> give_back)
      : connection_(connection), give_back_(std::move(give_back)) {}
  ~Session() { give_back_(connection_, broken_); }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // One statement, its values as parameters (never spliced into the SQL).
  Result run(const char* sql, const std::vector<std::string>& parameters = {}) {
    std::vector<const char*> values;
    values.reserve(parameters.size());
    for (const std::string& parameter : parameters) values.push_back(parameter.c_str());
    Result result(PQexecParams(connection_, sql, static_cast<int>(values.size()), nullptr,
                               values.empty() ? nullptr : values.data(), nullptr, nullptr, 0));
    if (!result.ok()) {
      if (PQstatus(connection_) != CONNECTION_OK) {
        broken_ = true;
        throw StoreError("job store: lost the connection to PostgreSQL: " + result.error());
      }
      throw StoreError("job store: " + result.error());
    }
    return result;
  }
  // Statements without values (the schema's), several at once.
  void script(const char* sql) {
    Result result(PQexec(connection_, sql));
    if (!result.ok()) {
      if (PQstatus(connection_) != CONNECTION_OK) broken_ = true;
      throw StoreError("job store: " + result.error());
    }
  }
  // Runs `body` in one transaction, rolled back when it throws.
  template <class Body>
  auto transaction(Body&& body) {
    script("BEGIN");
    try {
      auto out = body();
      script("COMMIT");
      return out;
    } catch (...) {
      if (!broken_) {
        try {
          script("ROLLBACK");
        } catch (const StoreError&) {
        }
      }
      throw;
    }
  }

 private:
  PGconn* connection_;
  std::function<void(PGconn*, bool)> give_back_;
  bool broken_ = false;
};

std::string millis(std::chrono::milliseconds duration) {
  return std::to_string(duration.count());
}

}  // namespace

struct PostgresJobStore::Impl {
  std::string url;
  JobChangeFeed& changes;

  // Idle connections, and how many are out.
  std::mutex pool_mutex;
  std::condition_variable pool_freed;
  std::vector<PGconn*> idle;
  std::size_t open = 0;

  std::atomic<bool> stopping{false};
  std::atomic<bool> listening{false};
  std::thread listener;

  Impl(std::string u, JobChangeFeed& c) : url(std::move(u)), changes(c) {}
  ~Impl() {
    stopping = true;
    if (listener.joinable()) listener.join();
    for (PGconn* connection : idle) PQfinish(connection);
  }

  // A connection for a few statements: an idle one, a new one while fewer
  // than kConnections are open, else the next one given back.
  Session session() {
    std::unique_lock<std::mutex> lock(pool_mutex);
    pool_freed.wait(lock, [&] { return !idle.empty() || open < kConnections; });
    PGconn* connection = nullptr;
    if (!idle.empty()) {
      connection = idle.back();
      idle.pop_back();
    } else {
      ++open;
      lock.unlock();
      try {
        connection = connectTo(url);
      } catch (...) {
        lock.lock();
        --open;
        pool_freed.notify_one();
        throw;
      }
    }
    return Session(connection, [this](PGconn* given, bool broken) {
      std::lock_guard<std::mutex> guard(pool_mutex);
      if (broken || PQstatus(given) != CONNECTION_OK) {
        PQfinish(given);
        --open;
        // The others may have broken too (a restarted database): drop the idle ones.
        for (PGconn* other : idle) PQfinish(other);
        open -= idle.size();
        idle.clear();
      } else {
        idle.push_back(given);
      }
      pool_freed.notify_one();
    });
  }

  void migrate() {
    Session db = session();
    db.transaction([&] {
      db.run("SELECT pg_advisory_xact_lock($1::bigint)", {kMigrationLock});
      db.script("CREATE TABLE IF NOT EXISTS reachgraph_schema (version integer NOT NULL)");
      const Result version = db.run("SELECT version FROM reachgraph_schema");
      const int found = version.rows() == 0 ? 0 : static_cast<int>(version.integer(0, 0));
      if (found > kSchemaVersion)
        throw StoreError("job store: the database has schema version " + std::to_string(found) +
                         ", newer than this server's " + std::to_string(kSchemaVersion));
      for (int step = found; step < kSchemaVersion; ++step) db.script(kMigrations[step]);
      db.script("DELETE FROM reachgraph_schema");
      db.run("INSERT INTO reachgraph_schema (version) VALUES ($1::integer)",
             {std::to_string(kSchemaVersion)});
      return 0;
    });
  }

  // LISTENs on its own connection and feeds every notification to the
  // change feed; opens the connection again when it drops, and then tells
  // the feed that anything may have changed meanwhile.
  void listen() {
    PGconn* connection = nullptr;
    while (!stopping) {
      if (!connection) {
        try {
          connection = connectTo(url);
          Result listening_now(PQexec(connection, "LISTEN reachgraph_jobs"));
          if (!listening_now.ok()) throw StoreError(listening_now.error());
          listening = true;
          changes.publish("", std::nullopt);
        } catch (const StoreError&) {
          if (connection) PQfinish(connection);
          connection = nullptr;
          listening = false;
          std::this_thread::sleep_for(std::chrono::milliseconds(200));
          continue;
        }
      }
      pollfd socket{PQsocket(connection), POLLIN, 0};
      poll(&socket, 1, 200);
      if (PQconsumeInput(connection) == 0 || PQstatus(connection) != CONNECTION_OK) {
        PQfinish(connection);
        connection = nullptr;
        listening = false;
        continue;
      }
      while (PGnotify* notice = PQnotifies(connection)) {
        const std::string payload = notice->extra;
        PQfreemem(notice);
        const std::size_t space = payload.find(' ');
        changes.publish(payload.substr(0, space),
                        space == std::string::npos
                            ? std::nullopt
                            : jobStatusFromName(std::string_view(payload).substr(space + 1)));
      }
    }
    if (connection) PQfinish(connection);
  }

  // Running jobs matching `condition` back to the queue, or failed once
  // they have had $1 attempts; $2 the problem, $3 the time.
  long requeueWhere(const char* condition, int max_attempts) {
    Session db = session();
    const std::string sql =
        std::string(
            "UPDATE reachgraph_jobs SET lease_owner = '',"
            " status = CASE WHEN attempts >= $1::integer THEN 'failed' ELSE 'queued' END,"
            " error_json = CASE WHEN attempts >= $1::integer THEN $2::text ELSE error_json END,"
            " finished_at = CASE WHEN attempts >= $1::integer THEN $3::text ELSE finished_at END"
            " WHERE status = 'running' AND ") +
        condition;
    return db
        .run(sql.c_str(), {std::to_string(max_attempts), attemptsExhaustedProblem(), nowRfc3339()})
        .affected();
  }
};

PostgresJobStore::PostgresJobStore(const std::string& url)
    : impl_(std::make_unique<Impl>(url, changes_)) {
  impl_->migrate();
  impl_->listener = std::thread([this] { impl_->listen(); });
  // Listening before the first wait or claim: a change is not missed at start.
  for (int i = 0; i < 250 && !impl_->listening; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

PostgresJobStore::~PostgresJobStore() = default;

Submitted PostgresJobStore::submit(const NewJob& job, std::size_t max_queued) {
  Session db = impl_->session();
  return db.transaction([&] {
    // One submission at a time across replicas: the key and the bound hold.
    db.run("SELECT pg_advisory_xact_lock($1::bigint)", {kSubmitLock});
    if (!job.idempotency_key.empty()) {
      const Result existing = db.run(
          (std::string("SELECT ") + kColumns + " FROM reachgraph_jobs WHERE idempotency_key = $1")
              .c_str(),
          {job.idempotency_key});
      if (existing.rows() != 0) return Submitted{SubmitOutcome::kExisting, firstRecord(existing)};
    }
    const Result queued = db.run("SELECT COUNT(*) FROM reachgraph_jobs WHERE status = 'queued'");
    if (static_cast<std::uint64_t>(queued.integer(0, 0)) >= max_queued)
      return Submitted{SubmitOutcome::kQueueFull, std::nullopt};
    const Result inserted = db.run(
        (std::string("INSERT INTO reachgraph_jobs (id, status, request_json, request_digest, seed,"
                     " idempotency_key, submitted_at)"
                     " VALUES ($1, 'queued', $2, $3, $4::bigint, $5, $6) RETURNING ") +
         kColumns)
            .c_str(),
        {newJobId(), job.request_json, job.request_digest,
         std::to_string(static_cast<std::int64_t>(job.seed)), job.idempotency_key, nowRfc3339()});
    return Submitted{SubmitOutcome::kCreated, firstRecord(inserted)};
  });
}

std::optional<JobRecord> PostgresJobStore::get(const std::string& id) const {
  Session db = impl_->session();
  return firstRecord(db.run(
      (std::string("SELECT ") + kColumns + " FROM reachgraph_jobs WHERE id = $1").c_str(), {id}));
}

std::optional<JobRecord> PostgresJobStore::findByIdempotencyKey(const std::string& key) const {
  if (key.empty()) return std::nullopt;
  Session db = impl_->session();
  return firstRecord(db.run(
      (std::string("SELECT ") + kColumns + " FROM reachgraph_jobs WHERE idempotency_key = $1")
          .c_str(),
      {key}));
}

std::optional<JobRecord> PostgresJobStore::claim(const std::string& owner,
                                                 std::chrono::milliseconds lease) {
  Session db = impl_->session();
  // Workers of every replica claim at once: each skips the rows another
  // has locked instead of waiting for it.
  return firstRecord(db.run(
      (std::string("UPDATE reachgraph_jobs SET status = 'running', attempts = attempts + 1,"
                   " lease_token = lease_token + 1, lease_owner = $1,"
                   " lease_expires = now() + $2::bigint * interval '1 millisecond',"
                   " started_at = $3"
                   " WHERE sequence = (SELECT sequence FROM reachgraph_jobs"
                   "  WHERE status = 'queued' ORDER BY sequence LIMIT 1 FOR UPDATE SKIP LOCKED)"
                   " AND status = 'queued' RETURNING ") +
       kColumns)
          .c_str(),
      {owner, millis(lease), nowRfc3339()}));
}

bool PostgresJobStore::renew(const std::string& id, std::int64_t token,
                             std::chrono::milliseconds lease) {
  Session db = impl_->session();
  return db.run(
               "UPDATE reachgraph_jobs SET lease_expires = now() + $3::bigint * interval '1 "
               "millisecond' WHERE id = $1 AND lease_token = $2::bigint AND status = 'running'",
               {id, std::to_string(token), millis(lease)})
             .affected() == 1;
}

bool PostgresJobStore::finish(const std::string& id, std::int64_t token, JobStatus status,
                              const std::string& result_json, const std::string& error_json) {
  if (status != JobStatus::kSucceeded && status != JobStatus::kFailed)
    throw std::invalid_argument(std::string("not a final status: ") + jobStatusName(status));
  Session db = impl_->session();
  return db.run(
               "UPDATE reachgraph_jobs SET status = $3, result_json = $4, error_json = $5,"
               " finished_at = $6, lease_owner = ''"
               " WHERE id = $1 AND lease_token = $2::bigint AND status = 'running'",
               {id, std::to_string(token), jobStatusName(status), result_json, error_json,
                nowRfc3339()})
             .affected() == 1;
}

bool PostgresJobStore::release(const std::string& id, std::int64_t token) {
  Session db = impl_->session();
  return db.run(
               "UPDATE reachgraph_jobs SET status = 'queued', lease_owner = ''"
               " WHERE id = $1 AND lease_token = $2::bigint AND status = 'running'",
               {id, std::to_string(token)})
             .affected() == 1;
}

bool PostgresJobStore::cancel(const std::string& id) {
  Session db = impl_->session();
  return db.run(
               "UPDATE reachgraph_jobs SET status = 'cancelled', finished_at = $2,"
               " lease_owner = '' WHERE id = $1 AND status IN ('queued', 'running')",
               {id, nowRfc3339()})
             .affected() == 1;
}

long PostgresJobStore::requeueExpired(int max_attempts) {
  return impl_->requeueWhere("lease_expires < now()", max_attempts);
}

std::vector<std::string> PostgresJobStore::recover(int max_attempts) {
  // Other replicas' running jobs are theirs while their leases hold.
  requeueExpired(max_attempts);
  Session db = impl_->session();
  const Result queued =
      db.run("SELECT id FROM reachgraph_jobs WHERE status = 'queued' ORDER BY sequence");
  std::vector<std::string> ids;
  ids.reserve(static_cast<std::size_t>(queued.rows()));
  for (int row = 0; row < queued.rows(); ++row) ids.push_back(queued.text(row, 0));
  return ids;
}

std::vector<JobRecord> PostgresJobStore::list(std::optional<JobStatus> status, int limit,
                                              std::int64_t before) const {
  Session db = impl_->session();
  const Result rows =
      db.run((std::string("SELECT ") + kColumns +
              " FROM reachgraph_jobs WHERE ($1 = '' OR status = $1)"
              " AND ($2::bigint = 0 OR sequence < $2::bigint) ORDER BY sequence DESC"
              " LIMIT $3::bigint")
                 .c_str(),
             {status ? jobStatusName(*status) : "", std::to_string(before), std::to_string(limit)});
  std::vector<JobRecord> out;
  out.reserve(static_cast<std::size_t>(rows.rows()));
  for (int row = 0; row < rows.rows(); ++row) out.push_back(readRecord(rows, row));
  return out;
}

std::vector<std::pair<JobStatus, long>> PostgresJobStore::countByStatus() const {
  Session db = impl_->session();
  const Result rows = db.run(
      "SELECT status, COUNT(*) FROM reachgraph_jobs GROUP BY status ORDER BY status COLLATE \"C\"");
  std::vector<std::pair<JobStatus, long>> out;
  for (int row = 0; row < rows.rows(); ++row) {
    const std::optional<JobStatus> status = jobStatusFromName(rows.text(row, 0));
    if (!status)
      throw StoreError("jobs with a status the store does not know: '" + rows.text(row, 0) + "'");
    out.emplace_back(*status, static_cast<long>(rows.integer(row, 1)));
  }
  return out;
}

std::size_t PostgresJobStore::queuedCount() const {
  Session db = impl_->session();
  return static_cast<std::size_t>(
      db.run("SELECT COUNT(*) FROM reachgraph_jobs WHERE status = 'queued'").integer(0, 0));
}

long PostgresJobStore::purgeFinished(long keep) {
  Session db = impl_->session();
  return db
      .run(
          "DELETE FROM reachgraph_jobs WHERE sequence IN (SELECT sequence FROM "
          "reachgraph_jobs WHERE status IN ('succeeded', 'failed', 'cancelled')"
          " ORDER BY sequence DESC OFFSET $1::bigint)",
          {std::to_string(keep)})
      .affected();
}

bool PostgresJobStore::reachable() const {
  try {
    Session db = impl_->session();
    db.run("SELECT 1");
    return impl_->listening;
  } catch (const StoreError&) {
    return false;
  }
}

}  // namespace reachgraph::server
