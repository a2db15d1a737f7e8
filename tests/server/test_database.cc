#include "tests/server/test_database.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <libpq-fe.h>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>
#include <sqlite3.h>

namespace reachgraph::server {

namespace {

// Runs SQL on a PostgreSQL database, failing the test on an error.
void postgresExecute(const std::string& url, const std::string& sql) {
  PGconn* connection = PQconnectdb(url.c_str());
  const bool connected = PQstatus(connection) == CONNECTION_OK;
  INFO("connecting to " << url << ": " << PQerrorMessage(connection));
  if (!connected) PQfinish(connection);
  REQUIRE(connected);
  PGresult* result = PQexec(connection, sql.c_str());
  const ExecStatusType status = PQresultStatus(result);
  INFO(sql << ": " << PQresultErrorMessage(result));
  PQclear(result);
  PQfinish(connection);
  REQUIRE((status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK));
}

// postgresql://user@host:port/postgres -> .../NAME
std::string withDatabase(const std::string& server, const std::string& name) {
  return server.substr(0, server.rfind('/') + 1) + name;
}

}  // namespace

std::string testPostgresServer() {
  const char* file = std::getenv("REACHGRAPH_TEST_POSTGRES_FILE");
  INFO(
      "REACHGRAPH_TEST_POSTGRES_FILE names the file with the test PostgreSQL's URL; run "
      "through ctest, whose fixture postgres:start writes it");
  REQUIRE(file);
  std::ifstream in(file);
  std::string url;
  std::getline(in, url);
  INFO("no URL in " << file);
  REQUIRE(!url.empty());
  return url;
}

TestDatabase::TestDatabase() {
  if (kPostgresSuite) {
    name_ = "reachgraph_test_" + newJobId().substr(0, 16);
    const std::string server = testPostgresServer();
    postgresExecute(server, "CREATE DATABASE " + name_);
    url_ = withDatabase(server, name_);
    return;
  }
  std::string pattern =
      (std::filesystem::temp_directory_path() / "reachgraph-store-XXXXXX").string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (!mkdtemp(name.data())) throw std::runtime_error("cannot make a directory like " + pattern);
  directory_ = name.data();
  url_ = directory_ + "/jobs.db";
}

TestDatabase::~TestDatabase() {
  if (!name_.empty()) {
    PGconn* connection = PQconnectdb(testPostgresServer().c_str());
    PQclear(PQexec(connection, ("DROP DATABASE IF EXISTS " + name_ + " WITH (FORCE)").c_str()));
    PQfinish(connection);
  }
  if (!directory_.empty()) {
    std::error_code ignored;
    std::filesystem::remove_all(directory_, ignored);
  }
}

void TestDatabase::execute(const std::string& sql) const {
  if (kPostgresSuite) return postgresExecute(url_, sql);
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(url_.c_str(), &db) == SQLITE_OK);
  char* message = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message);
  INFO(sql << ": " << (message ? message : ""));
  sqlite3_free(message);
  sqlite3_close(db);
  REQUIRE(rc == SQLITE_OK);
}

std::string TestDatabase::setSchemaVersion(int version) {
  return kPostgresSuite ? "UPDATE reachgraph_schema SET version = " + std::to_string(version)
                        : "PRAGMA user_version = " + std::to_string(version);
}

}  // namespace reachgraph::server
