// The job store's behaviour, the same on both backends: this file builds
// into the SQLite suite and the PostgreSQL one (tests/server/test_database.h).
#include "server/job_store.h"

#include <chrono>
#include <string>
#include <thread>

#include "tests/server/test_database.h"

#include <catch2/catch.hpp>

namespace reachgraph::server {
namespace {

using std::chrono::milliseconds;

constexpr milliseconds kLongLease{60000};

// Waits, bounded, until the store's change feed is past `seen`.
bool changedSince(JobStore& store, std::uint64_t seen) {
  return store.changes().waitPast(seen, std::chrono::steady_clock::now() + std::chrono::seconds(5));
}

TEST_CASE("an accepted job is on disk: it survives closing the store", "[server][store]") {
  TestDatabase database;
  std::string id;
  {
    const auto dut = database.open();
    id = dut->insert(R"({"cell":"dual_ur5"})", "digest-1", 7, "key-1");
    CHECK(id.size() == 32);
  }
  const auto reopened = database.open();
  const auto job = reopened->get(id);
  REQUIRE(job);
  CHECK(job->status == JobStatus::kQueued);
  CHECK(job->request_json == R"({"cell":"dual_ur5"})");
  CHECK(job->seed == 7);
  CHECK(job->request_digest == "digest-1");
  CHECK_FALSE(job->submitted_at.empty());
  CHECK(reopened->findByIdempotencyKey("key-1")->id == id);
  CHECK_FALSE(reopened->findByIdempotencyKey("key-2"));
  CHECK_FALSE(reopened->get("no-such-job"));
}

TEST_CASE("job states move only forwards", "[server][store]") {
  TestDatabase database;
  const auto dut = database.open();
  const std::string id = dut->insert("{}", "d", 0, "");
  const auto claimed = dut->claim("replica-a", kLongLease);
  REQUIRE(claimed);
  CHECK(claimed->id == id);
  CHECK(claimed->status == JobStatus::kRunning);
  CHECK(claimed->lease_owner == "replica-a");
  CHECK_FALSE(dut->claim("replica-a", kLongLease));  // nothing else queued
  CHECK(dut->finish(id, claimed->lease_token, JobStatus::kSucceeded, R"({"solved":true})", ""));
  CHECK_FALSE(dut->cancel(id));  // finished jobs stay as they are
  const auto job = dut->get(id);
  CHECK(job->status == JobStatus::kSucceeded);
  CHECK(job->attempts == 1);
  CHECK(job->result_json == R"({"solved":true})");
  CHECK_FALSE(job->finished_at.empty());
  CHECK_FALSE(dut->finish(id, claimed->lease_token, JobStatus::kFailed, "", "{}"));  // once
  CHECK_THROWS_AS(dut->finish(id, claimed->lease_token, JobStatus::kQueued, "", ""),
                  std::invalid_argument);

  const std::string other = dut->insert("{}", "d", 0, "");
  CHECK(dut->cancel(other));
  CHECK(dut->get(other)->status == JobStatus::kCancelled);
  CHECK_FALSE(dut->claim("replica-a", kLongLease));  // a cancelled job never starts
}

TEST_CASE("a claim takes the oldest queued job and counts the attempt", "[server][store]") {
  TestDatabase database;
  const auto dut = database.open();
  const std::string first = dut->insert("{}", "d", 0, "");
  const std::string second = dut->insert("{}", "d", 0, "");
  CHECK(dut->queuedCount() == 2);
  const auto a = dut->claim("replica-a", kLongLease);
  const auto b = dut->claim("replica-b", kLongLease);
  REQUIRE(a);
  REQUIRE(b);
  CHECK(a->id == first);
  CHECK(b->id == second);
  CHECK(dut->queuedCount() == 0);
  CHECK(dut->get(second)->lease_owner == "replica-b");
  // Given back at a shutdown: queued again, and the next claim has a new token.
  CHECK(dut->release(first, a->lease_token));
  CHECK_FALSE(dut->release(first, a->lease_token));
  const auto again = dut->claim("replica-b", kLongLease);
  REQUIRE(again);
  CHECK(again->id == first);
  CHECK(again->attempts == 2);
  CHECK(again->lease_token > a->lease_token);
}

TEST_CASE("a worker whose lease lapsed cannot overwrite the result of the one that took over",
          "[server][store]") {
  TestDatabase database;
  const auto dut = database.open();
  const std::string id = dut->insert("{}", "d", 0, "");
  const auto stale = dut->claim("replica-a", milliseconds(1));
  REQUIRE(stale);
  std::this_thread::sleep_for(milliseconds(20));
  CHECK(dut->requeueExpired(3) == 1);
  CHECK(dut->get(id)->status == JobStatus::kQueued);
  const auto fresh = dut->claim("replica-b", kLongLease);
  REQUIRE(fresh);
  CHECK(fresh->id == id);
  CHECK(fresh->attempts == 2);
  // replica-a wakes up from its pause: its lease is gone, its writes are fenced off.
  CHECK_FALSE(dut->renew(id, stale->lease_token, kLongLease));
  CHECK_FALSE(dut->finish(id, stale->lease_token, JobStatus::kSucceeded, R"({"by":"a"})", ""));
  CHECK_FALSE(dut->release(id, stale->lease_token));
  CHECK(dut->get(id)->status == JobStatus::kRunning);
  CHECK(dut->renew(id, fresh->lease_token, kLongLease));
  CHECK(dut->finish(id, fresh->lease_token, JobStatus::kSucceeded, R"({"by":"b"})", ""));
  CHECK_FALSE(dut->finish(id, stale->lease_token, JobStatus::kSucceeded, R"({"by":"a"})", ""));
  CHECK(dut->get(id)->result_json == R"({"by":"b"})");
}

TEST_CASE("a renewed lease holds and a lapsed one goes back to the queue", "[server][store]") {
  TestDatabase database;
  const auto dut = database.open();
  const std::string id = dut->insert("{}", "d", 0, "");
  const auto claimed = dut->claim("replica-a", milliseconds(400));
  REQUIRE(claimed);
  for (int i = 0; i < 4; ++i) {
    std::this_thread::sleep_for(milliseconds(150));
    CHECK(dut->renew(id, claimed->lease_token, milliseconds(400)));
    CHECK(dut->requeueExpired(3) == 0);
  }
  CHECK(dut->get(id)->status == JobStatus::kRunning);
  std::this_thread::sleep_for(milliseconds(500));
  CHECK(dut->requeueExpired(3) == 1);
  CHECK(dut->get(id)->status == JobStatus::kQueued);
  CHECK(dut->get(id)->lease_owner.empty());
}

TEST_CASE("lapsed leases count attempts and the third fails the job", "[server][store]") {
  TestDatabase database;
  const auto dut = database.open();
  const std::string id = dut->insert("{}", "d", 0, "");
  for (int attempt = 1; attempt <= 3; ++attempt) {
    const auto claimed = dut->claim("replica-a", milliseconds(1));
    REQUIRE(claimed);
    CHECK(claimed->attempts == attempt);
    std::this_thread::sleep_for(milliseconds(10));
    CHECK(dut->requeueExpired(3) == 1);
  }
  const auto failed = dut->get(id);
  CHECK(failed->status == JobStatus::kFailed);
  CHECK_THAT(failed->error_json, Catch::Contains("attempts-exhausted"));
  CHECK_FALSE(dut->claim("replica-a", kLongLease));
}

TEST_CASE("a cancel ends the lease: the worker's renewal and its result are refused",
          "[server][store]") {
  TestDatabase database;
  const auto dut = database.open();
  const std::string id = dut->insert("{}", "d", 0, "");
  const auto claimed = dut->claim("replica-a", kLongLease);
  REQUIRE(claimed);
  CHECK(dut->cancel(id));
  CHECK_FALSE(dut->renew(id, claimed->lease_token, kLongLease));
  CHECK_FALSE(dut->finish(id, claimed->lease_token, JobStatus::kSucceeded, "{}", ""));
  CHECK(dut->get(id)->status == JobStatus::kCancelled);
}

TEST_CASE("after a crash running jobs run again up to three attempts", "[server][store]") {
  TestDatabase database;
  std::string fresh, interrupted, hopeless;
  {
    const auto dut = database.open();
    hopeless = dut->insert("{}", "d", 0, "");
    for (int attempt = 0; attempt < 3; ++attempt) {
      // Leases that lapse at once: a crashed replica's, for either backend.
      const auto claimed = dut->claim("replica-a", milliseconds(0));
      REQUIRE(claimed);
      if (attempt < 2) dut->release(hopeless, claimed->lease_token);
    }
    interrupted = dut->insert("{}", "d", 0, "");
    REQUIRE(dut->claim("replica-a", milliseconds(0)));
    fresh = dut->insert("{}", "d", 0, "");
    // The process dies here with two jobs running.
  }
  std::this_thread::sleep_for(milliseconds(10));
  const auto dut = database.open();
  const std::vector<std::string> queued = dut->recover(3);
  CHECK(queued == std::vector<std::string>{interrupted, fresh});
  CHECK(dut->get(interrupted)->status == JobStatus::kQueued);
  CHECK(dut->get(interrupted)->attempts == 1);
  const auto failed = dut->get(hopeless);
  CHECK(failed->status == JobStatus::kFailed);
  CHECK_THAT(failed->error_json, Catch::Contains("attempts-exhausted"));
}

TEST_CASE("an idempotency key maps to one job and the queue is bounded", "[server][store]") {
  TestDatabase database;
  const auto dut = database.open();
  const Submitted first = dut->submit(NewJob{"{}", "d", 1, "key-1"}, 2);
  REQUIRE(first.outcome == SubmitOutcome::kCreated);
  const Submitted again = dut->submit(NewJob{"{}", "d", 1, "key-1"}, 2);
  CHECK(again.outcome == SubmitOutcome::kExisting);
  CHECK(again.job->id == first.job->id);
  CHECK(dut->submit(NewJob{"{}", "d", 2, ""}, 2).outcome == SubmitOutcome::kCreated);
  const Submitted refused = dut->submit(NewJob{"{}", "d", 3, "key-3"}, 2);
  CHECK(refused.outcome == SubmitOutcome::kQueueFull);
  CHECK_FALSE(refused.job);
  CHECK_FALSE(dut->findByIdempotencyKey("key-3"));
  // A retry of an accepted job is answered even while the queue is full.
  CHECK(dut->submit(NewJob{"{}", "d", 1, "key-1"}, 2).outcome == SubmitOutcome::kExisting);
  REQUIRE(dut->claim("replica-a", kLongLease));
  CHECK(dut->submit(NewJob{"{}", "d", 3, "key-3"}, 2).outcome == SubmitOutcome::kCreated);
}

TEST_CASE("the change feed hears each change of a job's status", "[server][store]") {
  TestDatabase database;
  const auto dut = database.open();
  std::uint64_t seen = dut->changes().count();
  const std::string id = dut->insert("{}", "d", 0, "");
  CHECK(changedSince(*dut, seen));
  seen = dut->changes().count();
  const auto claimed = dut->claim("replica-a", kLongLease);
  CHECK(changedSince(*dut, seen));
  seen = dut->changes().count();
  REQUIRE(dut->finish(id, claimed->lease_token, JobStatus::kSucceeded, "{}", ""));
  CHECK(changedSince(*dut, seen));
}

TEST_CASE("listing newest first with a cursor and counts and retention", "[server][store]") {
  TestDatabase database;
  const auto dut = database.open();
  std::vector<std::string> ids;
  for (int i = 0; i < 5; ++i) ids.push_back(dut->insert("{}", "d", 0, ""));
  dut->cancel(ids[0]);
  dut->cancel(ids[1]);
  const auto page = dut->list(std::nullopt, 2, 0);
  REQUIRE(page.size() == 2);
  CHECK(page[0].id == ids[4]);
  CHECK(page[1].id == ids[3]);
  const auto next = dut->list(std::nullopt, 2, page[1].sequence);
  CHECK(next[0].id == ids[2]);
  CHECK(dut->list(JobStatus::kCancelled, 10, 0).size() == 2);
  const auto counts = dut->countByStatus();
  CHECK(counts == std::vector<std::pair<JobStatus, long>>{{JobStatus::kCancelled, 2},
                                                          {JobStatus::kQueued, 3}});
  CHECK(dut->purgeFinished(1) == 1);
  CHECK_FALSE(dut->get(ids[0]));
  CHECK(dut->get(ids[1]));
}

TEST_CASE("a job status is the same word in the store and the API and no other word is one",
          "[server][store]") {
  for (JobStatus status : {JobStatus::kQueued, JobStatus::kRunning, JobStatus::kSucceeded,
                           JobStatus::kFailed, JobStatus::kCancelled})
    CHECK(jobStatusFromName(jobStatusName(status)) == status);
  CHECK_FALSE(jobStatusFromName(""));
  CHECK_FALSE(jobStatusFromName("Queued"));
  CHECK_FALSE(jobStatusFromName("done"));
  CHECK(isFinal(JobStatus::kCancelled));
  CHECK_FALSE(isFinal(JobStatus::kRunning));
}

TEST_CASE("a row whose status the store does not know is an error that names it not a guess",
          "[server][store]") {
  TestDatabase database;
  std::string id;
  {
    const auto dut = database.open();
    id = dut->insert("{}", "digest", 1, "");
  }
  database.execute(std::string("UPDATE ") + TestDatabase::jobsTable() + " SET status = 'done'");
  const auto dut = database.open();
  CHECK_THROWS_WITH(dut->get(id), Catch::Contains("'done'"));
  CHECK_THROWS_AS(dut->countByStatus(), StoreError);
}

TEST_CASE("a database that cannot be opened says which", "[server][store]") {
  CHECK_THROWS_WITH(openJobStore(TestDatabase::unopenable()),
                    Catch::Contains(TestDatabase::unopenableMessage()));
}

TEST_CASE("the schema carries a version and a newer one is refused not guessed at",
          "[server][store]") {
  TestDatabase database;
  database.open()->insert("{}", "d", 0, "");
  database.open();  // opening again migrates nothing
  database.execute(TestDatabase::setSchemaVersion(99));
  CHECK_THROWS_WITH(database.open(), Catch::Contains("schema version 99"));
}

TEST_CASE("the database setting picks the backend and its password stays out of the log",
          "[server][store]") {
  CHECK(isPostgresUrl("postgresql://reachgraph@db:5432/jobs"));
  CHECK(isPostgresUrl("postgres://reachgraph@db/jobs"));
  CHECK_FALSE(isPostgresUrl("reachgraph.db"));
  CHECK_FALSE(isPostgresUrl("/var/lib/postgresql://x"));
  CHECK(redactedDatabase("postgresql://reachgraph:s3cret@db:5432/jobs") ==
        "postgresql://reachgraph:***@db:5432/jobs");
  CHECK(redactedDatabase("postgresql://reachgraph@db:5432/jobs") ==
        "postgresql://reachgraph@db:5432/jobs");
  CHECK(redactedDatabase("jobs.db") == "jobs.db");
}

#ifndef REACHGRAPH_TEST_POSTGRES
TEST_CASE("a SQLite file of the first servers (no schema version) is migrated in place",
          "[server][store]") {
  TestDatabase database;
  database.execute(
      "CREATE TABLE jobs (sequence INTEGER PRIMARY KEY AUTOINCREMENT, id TEXT NOT NULL UNIQUE,"
      " status TEXT NOT NULL, request_json TEXT NOT NULL, request_digest TEXT NOT NULL,"
      " seed INTEGER NOT NULL, idempotency_key TEXT NOT NULL DEFAULT '',"
      " attempts INTEGER NOT NULL DEFAULT 0, result_json TEXT NOT NULL DEFAULT '',"
      " error_json TEXT NOT NULL DEFAULT '', submitted_at TEXT NOT NULL,"
      " started_at TEXT NOT NULL DEFAULT '', finished_at TEXT NOT NULL DEFAULT '');"
      "INSERT INTO jobs (id, status, request_json, request_digest, seed, submitted_at)"
      " VALUES ('0123456789abcdef0123456789abcdef', 'queued', '{}', 'd', 4, 'then');");
  const auto dut = database.open();
  const auto claimed = dut->claim("replica-a", kLongLease);
  REQUIRE(claimed);
  CHECK(claimed->id == "0123456789abcdef0123456789abcdef");
  CHECK(claimed->seed == 4);
  CHECK(claimed->lease_token == 1);
}
#endif

}  // namespace
}  // namespace reachgraph::server
