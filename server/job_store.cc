#include "server/job_store.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <sys/random.h>

#include "api/json_text.h"
#include "api/problem.h"
#include "server/postgres_job_store.h"
#include "server/sqlite_job_store.h"

namespace reachgraph::server {

bool isPostgresUrl(const std::string& db) {
  return db.rfind("postgresql://", 0) == 0 || db.rfind("postgres://", 0) == 0;
}

std::unique_ptr<JobStore> openJobStore(const std::string& db) {
  if (isPostgresUrl(db)) return std::make_unique<PostgresJobStore>(db);
  return std::make_unique<SqliteJobStore>(db);
}

std::string redactedDatabase(const std::string& db) {
  if (!isPostgresUrl(db)) return db;
  // postgresql://user:password@host/...: the password is between the
  // scheme's "//" and the "@", after the first ':'.
  const std::size_t from = db.find("//") + 2;
  const std::size_t at = db.find('@', from);
  if (at == std::string::npos) return db;
  const std::size_t colon = db.find(':', from);
  if (colon == std::string::npos || colon > at) return db;
  return db.substr(0, colon + 1) + "***" + db.substr(at);
}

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

std::string attemptsExhaustedProblem() {
  return api::jsonText(
      api::problemDocument("attempts-exhausted", "The job was interrupted too often", 500,
                           "the server stopped while running this job on each of its attempts"));
}

}  // namespace reachgraph::server
