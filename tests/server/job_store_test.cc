#include "server/job_store.h"

#include <cstdio>
#include <string>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <sqlite3.h>

namespace reachgraph::server {
namespace {

// A database file of its own per test, removed afterwards.
struct TempDatabase {
  TempDatabase() {
    char name[] = "/tmp/reachgraph-store-XXXXXX";
    const int fd = mkstemp(name);
    REQUIRE(fd >= 0);
    close(fd);
    path = name;
  }
  ~TempDatabase() {
    std::remove(path.c_str());
    std::remove((path + "-wal").c_str());
    std::remove((path + "-shm").c_str());
  }
  std::string path;
};

TEST_CASE("an accepted job is on disk: it survives closing the store", "[server]") {
  TempDatabase file;
  std::string id;
  {
    JobStore dut(file.path);
    id = dut.insert(R"({"cell":"dual_ur5"})", "digest-1", 7, "key-1");
    CHECK(id.size() == 32);
  }
  JobStore reopened(file.path);
  const auto job = reopened.get(id);
  REQUIRE(job);
  CHECK(job->status == JobStatus::kQueued);
  CHECK(job->request_json == R"({"cell":"dual_ur5"})");
  CHECK(job->seed == 7);
  CHECK(job->request_digest == "digest-1");
  CHECK_FALSE(job->submitted_at.empty());
  CHECK(reopened.findByIdempotencyKey("key-1")->id == id);
  CHECK_FALSE(reopened.findByIdempotencyKey("key-2"));
  CHECK_FALSE(reopened.get("no-such-job"));
}

TEST_CASE("job states move only forwards", "[server]") {
  JobStore dut(":memory:");
  const std::string id = dut.insert("{}", "d", 0, "");
  CHECK(dut.markRunning(id));
  CHECK_FALSE(dut.markRunning(id));  // already running
  CHECK(dut.markFinished(id, JobStatus::kSucceeded, R"({"solved":true})", ""));
  CHECK_FALSE(dut.cancel(id));  // finished jobs stay as they are
  const auto job = dut.get(id);
  CHECK(job->status == JobStatus::kSucceeded);
  CHECK(job->attempts == 1);
  CHECK(job->result_json == R"({"solved":true})");
  CHECK_FALSE(job->finished_at.empty());
  CHECK_THROWS_AS(dut.markFinished(id, JobStatus::kQueued, "", ""), std::invalid_argument);

  const std::string other = dut.insert("{}", "d", 0, "");
  CHECK(dut.cancel(other));
  CHECK(dut.get(other)->status == JobStatus::kCancelled);
  CHECK_FALSE(dut.markRunning(other));  // a cancelled job never starts
}

TEST_CASE("after a crash, running jobs run again, up to three attempts", "[server]") {
  TempDatabase file;
  std::string fresh, interrupted, hopeless;
  {
    JobStore dut(file.path);
    fresh = dut.insert("{}", "d", 0, "");
    interrupted = dut.insert("{}", "d", 0, "");
    hopeless = dut.insert("{}", "d", 0, "");
    dut.markRunning(interrupted);
    for (int attempt = 0; attempt < 3; ++attempt) {
      dut.markRunning(hopeless);
      if (attempt < 2) dut.requeue(hopeless);
    }
    // The process dies here with two jobs running.
  }
  JobStore dut(file.path);
  const std::vector<std::string> queued = dut.recover(3);
  CHECK(queued == std::vector<std::string>{fresh, interrupted});
  CHECK(dut.get(interrupted)->status == JobStatus::kQueued);
  CHECK(dut.get(interrupted)->attempts == 1);
  const auto failed = dut.get(hopeless);
  CHECK(failed->status == JobStatus::kFailed);
  CHECK_THAT(failed->error_json, Catch::Contains("attempts-exhausted"));
}

TEST_CASE("listing newest first with a cursor, counts, and retention", "[server]") {
  JobStore dut(":memory:");
  std::vector<std::string> ids;
  for (int i = 0; i < 5; ++i) ids.push_back(dut.insert("{}", "d", 0, ""));
  dut.cancel(ids[0]);
  dut.cancel(ids[1]);
  const auto page = dut.list(std::nullopt, 2, 0);
  REQUIRE(page.size() == 2);
  CHECK(page[0].id == ids[4]);
  CHECK(page[1].id == ids[3]);
  const auto next = dut.list(std::nullopt, 2, page[1].sequence);
  CHECK(next[0].id == ids[2]);
  CHECK(dut.list(JobStatus::kCancelled, 10, 0).size() == 2);
  const auto counts = dut.countByStatus();
  CHECK(counts == std::vector<std::pair<JobStatus, long>>{{JobStatus::kCancelled, 2},
                                                          {JobStatus::kQueued, 3}});
  CHECK(dut.purgeFinished(1) == 1);
  CHECK_FALSE(dut.get(ids[0]));
  CHECK(dut.get(ids[1]));
}

TEST_CASE("a job status is the same word in the store and the API, and no other word is one",
          "[server]") {
  for (JobStatus status : {JobStatus::kQueued, JobStatus::kRunning, JobStatus::kSucceeded,
                           JobStatus::kFailed, JobStatus::kCancelled})
    CHECK(jobStatusFromName(jobStatusName(status)) == status);
  CHECK_FALSE(jobStatusFromName(""));
  CHECK_FALSE(jobStatusFromName("Queued"));
  CHECK_FALSE(jobStatusFromName("done"));
  CHECK(isFinal(JobStatus::kCancelled));
  CHECK_FALSE(isFinal(JobStatus::kRunning));
}

TEST_CASE("a row whose status the store does not know is an error that names it, not a guess",
          "[server]") {
  char path[] = "/tmp/reachgraph-store-test-XXXXXX";
  const int fd = mkstemp(path);
  REQUIRE(fd >= 0);
  close(fd);
  std::string id;
  {
    JobStore dut(path);
    id = dut.insert("{}", "digest", 1, "");
  }
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path, &db) == SQLITE_OK);
  REQUIRE(sqlite3_exec(db, "UPDATE jobs SET status = 'done';", nullptr, nullptr, nullptr) ==
          SQLITE_OK);
  sqlite3_close(db);
  {
    JobStore dut(path);
    CHECK_THROWS_WITH(dut.get(id), Catch::Contains("'done'"));
    CHECK_THROWS_AS(dut.countByStatus(), StoreError);
  }
  for (const char* suffix : {"", "-wal", "-shm"}) std::remove((std::string(path) + suffix).c_str());
}

TEST_CASE("a database that cannot be opened says which", "[server]") {
  CHECK_THROWS_WITH(JobStore("/nonexistent-directory/jobs.db"),
                    Catch::Contains("/nonexistent-directory/jobs.db"));
}

}  // namespace
}  // namespace reachgraph::server
