#include "server/worker_pool.h"

#include <atomic>
#include <chrono>
#include <thread>

#include <catch2/catch.hpp>

namespace reachgraph::server {
namespace {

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
  JobStore store(":memory:");
  WorkerPool dut(store, fakeRun, 2, 16);
  std::vector<std::string> ids;
  for (int i = 0; i < 10; ++i) {
    ids.push_back(store.insert("{}", "d", static_cast<std::uint64_t>(i), ""));
    REQUIRE(dut.enqueue(ids.back()));
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    REQUIRE(dut.waitFor(ids[i], 10.0));
    const auto job = store.get(ids[i]);
    CHECK(job->status == JobStatus::kSucceeded);
    CHECK(job->result_json == "{\"echo\":" + std::to_string(i) + "}");
  }
}

TEST_CASE("a wait for a job that finishes at once never sleeps to its deadline", "[server]") {
  // A job done between the waiter's read of the store and its wait once
  // went unseen: the waiter slept its whole ?wait= (60 s in the service).
  JobStore store(":memory:");
  WorkerPool dut(store, fakeRun, 2, 16);
  std::atomic<int> waited{0};
  std::atomic<bool> all_final{true}, give_up{false};
  std::thread waiter([&] {
    for (int i = 0; i < 300 && !give_up; ++i) {
      const std::string id = store.insert("{}", "d", static_cast<std::uint64_t>(i), "");
      dut.enqueue(id);
      if (!dut.waitFor(id, 40.0)) all_final = false;
      ++waited;
    }
  });
  const bool finished =
      eventually([&] { return waited == 300; });  // 30 s for what takes milliseconds
  give_up = true;                                 // an asleep waiter wakes at its 40 s and stops
  waiter.join();
  CHECK(finished);
  CHECK(all_final);
}

TEST_CASE("the queue is bounded", "[server]") {
  JobStore store(":memory:");
  WorkerPool dut(store, fakeRun, 1, 2);
  const std::string blocker = store.insert("block", "d", 0, "");
  REQUIRE(dut.enqueue(blocker));
  REQUIRE(eventually([&] { return dut.running() != 0; }));
  CHECK(dut.enqueue(store.insert("{}", "d", 0, "")));
  CHECK(dut.enqueue(store.insert("{}", "d", 0, "")));
  const std::string refused = store.insert("{}", "d", 0, "");
  CHECK_FALSE(dut.enqueue(refused));  // full: the server answers 429
  CHECK(dut.depth() == 2);
  CHECK(dut.cancel(blocker));
}

TEST_CASE("cancelling a running job stops it promptly", "[server]") {
  JobStore store(":memory:");
  WorkerPool dut(store, fakeRun, 1, 4);
  const std::string id = store.insert("block", "d", 0, "");
  REQUIRE(dut.enqueue(id));
  REQUIRE(eventually([&] { return dut.running() != 0; }));
  CHECK(dut.cancel(id));
  REQUIRE(dut.waitFor(id, 5.0));
  REQUIRE(eventually([&] { return dut.running() == 0; }));  // cancelled, not run to its end
  CHECK(store.get(id)->status == JobStatus::kCancelled);
}

TEST_CASE("a runner that throws fails its job without leaking the text", "[server]") {
  JobStore store(":memory:");
  WorkerPool dut(store, fakeRun, 1, 4);
  const std::string id = store.insert("throw", "d", 0, "");
  REQUIRE(dut.enqueue(id));
  REQUIRE(dut.waitFor(id, 5.0));
  const auto job = store.get(id);
  CHECK(job->status == JobStatus::kFailed);
  CHECK_THAT(job->error_json, !Catch::Contains("secret"));
}

TEST_CASE("shutdown leaves running and queued jobs queued for the next start", "[server]") {
  JobStore store(":memory:");
  std::string running, waiting;
  {
    WorkerPool dut(store, fakeRun, 1, 4);
    running = store.insert("block", "d", 0, "");
    waiting = store.insert("{}", "d", 0, "");
    REQUIRE(dut.enqueue(running));
    REQUIRE(eventually([&] { return dut.running() != 0; }));
    REQUIRE(dut.enqueue(waiting));
    dut.shutdown(0.05);
    CHECK_FALSE(dut.enqueue(store.insert("{}", "d", 0, "")));  // stopping: no new work
  }
  CHECK(store.get(running)->status == JobStatus::kQueued);
  CHECK(store.get(waiting)->status == JobStatus::kQueued);
  const auto queued = store.recover(3);
  CHECK(queued.size() == 3);
}

}  // namespace
}  // namespace reachgraph::server
