#pragma once

// The database a job-store test runs on. The same test files build two
// suites: reachgraph_server_tests on SQLite, and reachgraph_postgres_tests
// (REACHGRAPH_TEST_POSTGRES defined) on the PostgreSQL that the CTest
// fixture postgres:start starts in a temporary directory
// (scripts/test-postgres.sh), whose URL it writes to the file
// $REACHGRAPH_TEST_POSTGRES_FILE.

#include <memory>
#include <string>

#include "server/job_store.h"

namespace reachgraph::server {

/// Whether this suite's stores are PostgreSQL's.
constexpr bool kPostgresSuite =
#ifdef REACHGRAPH_TEST_POSTGRES
    true;
#else
    false;
#endif

/// A fresh, empty database for one test, gone with it: a SQLite file in a
/// temporary directory, or a new database on the test PostgreSQL (dropped,
/// with whatever is still connected to it).
class TestDatabase {
 public:
  TestDatabase();
  ~TestDatabase();
  TestDatabase(const TestDatabase&) = delete;
  TestDatabase& operator=(const TestDatabase&) = delete;

  /// What openJobStore() and --db take.
  const std::string& url() const { return url_; }
  std::unique_ptr<JobStore> open() const { return openJobStore(url_); }
  /// Runs SQL over a connection of its own: for rows the store never writes.
  void execute(const std::string& sql) const;
  /// The table of jobs in this backend's schema.
  static const char* jobsTable() { return kPostgresSuite ? "reachgraph_jobs" : "jobs"; }
  /// The SQL that sets the schema's version number to `version`.
  static std::string setSchemaVersion(int version);
  /// A database setting this backend cannot open, and what its error says.
  static const char* unopenable() {
    return kPostgresSuite ? "postgresql://nobody@127.0.0.1:1/nowhere"
                          : "/nonexistent-directory/jobs.db";
  }
  static const char* unopenableMessage() {
    return kPostgresSuite ? "cannot reach PostgreSQL" : "/nonexistent-directory/jobs.db";
  }

 private:
  std::string directory_;  // SQLite's file is in it
  std::string name_;       // PostgreSQL's database
  std::string url_;
};

/// The URL of the test PostgreSQL's maintenance database; the test fails
/// when the fixture did not start one.
std::string testPostgresServer();

}  // namespace reachgraph::server
