// The worker pool over either backend: this file builds into the SQLite
// suite and the PostgreSQL one (tests/server/test_database.h).
#include "server/worker_pool.h"

#include <atomic>
#include <chrono>
#include <thread>

#include "tests/server/test_database.h"

#include <catch2/catch.hpp>

namespace reachgraph::server {
namespace {

using std::chrono::milliseconds;

// Polls `condition` until it holds or 30 s pass: a test that waits is
// bounded, and says what it waited for instead of hanging.
template <class Condition>
bool eventually(Condition&& condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

// A runner that succeeds at once unless the request says "block", in which
// case it waits (like a long plan) until cancelled.
JobOutcome fakeRun(const JobRecord& job, const std::atomic<bool>* cancel) {
  if (job.request_json == "block") {
    while (!cancel->load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return {JobStatus::kFailed, "", R"({"title":"cancelled"})"};
  }
  if (job.request_json == "throw") throw std::runtime_error("secret internal detail");
  return {JobStatus::kSucceeded, "{\"echo\":" + std::to_string(job.seed) + "}", ""};
}

TEST_CASE("workers run stored jobs to a final state", "[server]") {
  TestDatabase database;
  const auto store = database.open();
  WorkerPool dut(*store, fakeRun, 2, 16);
  std::vector<std::string> ids;
  for (int i = 0; i < 10; ++i)
    ids.push_back(store->insert("{}", "d", static_cast<std::uint64_t>(i), ""));
  for (std::size_t i = 0; i < ids.size(); ++i) {
    REQUIRE(dut.waitFor(ids[i], 10.0));
    const auto job = store->get(ids[i]);
    CHECK(job->status == JobStatus::kSucceeded);
    CHECK(job->result_json == "{\"echo\":" + std::to_string(i) + "}");
    CHECK(job->lease_owner.empty());
  }
}

TEST_CASE("a wait for a job that finishes at once never sleeps to its deadline", "[server]") {
  // A job done between the waiter's read of the store and its wait once
  // went unseen: the waiter slept its whole ?wait= (60 s in the service).
  TestDatabase database;
  const auto store = database.open();
  WorkerPool dut(*store, fakeRun, 2, 16);
  const int jobs = kPostgresSuite ? 100 : 300;
  std::atomic<int> waited{0};
  std::atomic<bool> all_final{true}, give_up{false};
  std::thread waiter([&] {
    for (int i = 0; i < jobs && !give_up; ++i) {
      const std::string id = store->insert("{}", "d", static_cast<std::uint64_t>(i), "");
      if (!dut.waitFor(id, 40.0)) all_final = false;
      ++waited;
    }
  });
  const bool finished =
      eventually([&] { return waited == jobs; });  // 30 s for what takes milliseconds
  give_up = true;                                  // an asleep waiter wakes at its 40 s and stops
  waiter.join();
  CHECK(finished);
  CHECK(all_final);
}

TEST_CASE("the queue is bounded", "[server]") {
  TestDatabase database;
  const auto store = database.open();
  WorkerPool dut(*store, fakeRun, 1, 2);
  const std::string blocker = store->insert("block", "d", 0, "");
  REQUIRE(eventually([&] { return dut.running() != 0; }));
  CHECK(store->submit(NewJob{"{}", "d", 0, ""}, dut.capacity()).outcome == SubmitOutcome::kCreated);
  CHECK(store->submit(NewJob{"{}", "d", 0, ""}, dut.capacity()).outcome == SubmitOutcome::kCreated);
  // Full: the server answers 429.
  CHECK(store->submit(NewJob{"{}", "d", 0, ""}, dut.capacity()).outcome ==
        SubmitOutcome::kQueueFull);
  CHECK(dut.depth() == 2);
  CHECK(dut.cancel(blocker));
}

TEST_CASE("cancelling a running job stops it promptly", "[server]") {
  TestDatabase database;
  const auto store = database.open();
  WorkerPool dut(*store, fakeRun, 1, 4);
  const std::string id = store->insert("block", "d", 0, "");
  REQUIRE(eventually([&] { return dut.running() != 0; }));
  CHECK(dut.cancel(id));
  REQUIRE(dut.waitFor(id, 5.0));
  REQUIRE(eventually([&] { return dut.running() == 0; }));  // cancelled, not run to its end
  CHECK(store->get(id)->status == JobStatus::kCancelled);
}

TEST_CASE("a runner that throws fails its job without leaking the text", "[server]") {
  TestDatabase database;
  const auto store = database.open();
  WorkerPool dut(*store, fakeRun, 1, 4);
  const std::string id = store->insert("throw", "d", 0, "");
  REQUIRE(dut.waitFor(id, 5.0));
  const auto job = store->get(id);
  CHECK(job->status == JobStatus::kFailed);
  CHECK_THAT(job->error_json, !Catch::Contains("secret"));
}

TEST_CASE("shutdown leaves running and queued jobs queued for the next start", "[server]") {
  TestDatabase database;
  const auto store = database.open();
  std::string running, waiting;
  {
    WorkerPool dut(*store, fakeRun, 1, 4);
    running = store->insert("block", "d", 0, "");
    REQUIRE(eventually([&] { return dut.running() != 0; }));
    waiting = store->insert("{}", "d", 0, "");
    // The single worker is busy: the second job waits in the queue.
    dut.shutdown(0.05);
    CHECK(dut.stopping());
    store->insert("{}", "d", 0, "");  // stopping: nobody takes it
  }
  CHECK(store->get(running)->status == JobStatus::kQueued);
  CHECK(store->get(waiting)->status == JobStatus::kQueued);
  const auto queued = store->recover(3);
  CHECK(queued.size() == 3);
}

TEST_CASE("a job whose replica died runs again once its lease lapses", "[server]") {
  TestDatabase database;
  const auto store = database.open();
  const std::string id = store->insert("{}", "d", 5, "");
  // A replica claims it and is never heard of again.
  const auto orphan = store->claim("dead-replica", milliseconds(200));
  REQUIRE(orphan);
  WorkerOptions options;
  options.lease = milliseconds(300);
  std::atomic<int> stored{0};
  options.on_result = [&](const JobRecord&, JobStatus, bool written) { stored += written; };
  WorkerPool dut(*store, fakeRun, 1, 4, options);
  REQUIRE(dut.waitFor(id, 10.0));
  const auto job = store->get(id);
  CHECK(job->status == JobStatus::kSucceeded);
  CHECK(job->attempts == 2);
  CHECK(eventually([&] { return stored == 1; }));  // told just after the write
  // The dead replica comes back to life: its late result is refused.
  CHECK_FALSE(store->finish(id, orphan->lease_token, JobStatus::kFailed, "", "{}"));
}

TEST_CASE("a worker keeps renewing its lease while it plans", "[server]") {
  TestDatabase database;
  const auto store = database.open();
  WorkerOptions options;
  options.lease = milliseconds(150);
  WorkerPool dut(*store, fakeRun, 1, 4, options);
  const std::string id = store->insert("block", "d", 0, "");
  REQUIRE(eventually([&] { return dut.running() != 0; }));
  std::this_thread::sleep_for(milliseconds(600));  // four leases long
  store->requeueExpired(3);
  const auto job = store->get(id);
  CHECK(job->status == JobStatus::kRunning);
  CHECK(job->attempts == 1);
  CHECK(dut.cancel(id));
}

}  // namespace
}  // namespace reachgraph::server
