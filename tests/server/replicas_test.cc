// Replicas of one PostgreSQL database in one process: each has its own
// store (its connections, its LISTEN) and its own workers, as separate
// reachgraph-server processes would. tests/replicas/ runs real processes.
#include <atomic>
#include <chrono>
#include <set>
#include <thread>

#include "server/job_store.h"
#include "server/worker_pool.h"
#include "tests/server/test_database.h"

#include <catch2/catch.hpp>

namespace reachgraph::server {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

template <class Condition>
bool eventually(Condition&& condition) {
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (!condition()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(milliseconds(1));
  }
  return true;
}

// Blocks while `hold` is set, until cancelled; succeeds when let go.
struct HeldRunner {
  std::atomic<bool> hold{true};
  JobRunner runner() {
    return [this](const JobRecord&, const std::atomic<bool>* cancel) {
      while (hold && !cancel->load()) std::this_thread::sleep_for(milliseconds(1));
      if (cancel->load()) return JobOutcome{JobStatus::kFailed, "", R"({"title":"cancelled"})"};
      return JobOutcome{JobStatus::kSucceeded, R"({"done":true})", ""};
    };
  }
};

TEST_CASE("replicas claiming at once never take one job twice", "[server][replicas]") {
  TestDatabase database;
  const auto a = database.open();
  const auto b = database.open();
  for (int i = 0; i < 120; ++i) a->insert("{}", "d", static_cast<std::uint64_t>(i), "");
  std::mutex mutex;
  std::multiset<std::string> claimed;
  std::vector<std::thread> workers;
  for (JobStore* store : {a.get(), b.get(), a.get(), b.get()}) {
    workers.emplace_back([&, store] {
      while (const auto job = store->claim("replica", std::chrono::seconds(60))) {
        std::lock_guard<std::mutex> lock(mutex);
        claimed.insert(job->id);
      }
    });
  }
  for (std::thread& worker : workers) worker.join();
  CHECK(claimed.size() == 120);
  CHECK(std::set<std::string>(claimed.begin(), claimed.end()).size() == 120);
  CHECK(b->queuedCount() == 0);
}

TEST_CASE("a cancel sent to one replica stops the job another replica runs", "[server][replicas]") {
  TestDatabase database;
  const auto a = database.open();
  const auto b = database.open();
  HeldRunner held;
  WorkerPool runs_it(*a, held.runner(), 1, 8);
  const std::string id = a->insert("{}", "d", 0, "");
  REQUIRE(eventually([&] { return runs_it.running() == 1; }));
  WorkerPool other(*b, held.runner(), 1, 8);
  const auto sent = Clock::now();
  CHECK(other.cancel(id));
  // Heard through LISTEN/NOTIFY, long before the 15 s lease's renewal.
  REQUIRE(eventually([&] { return runs_it.running() == 0; }));
  CHECK(Clock::now() - sent < std::chrono::seconds(3));
  CHECK(b->get(id)->status == JobStatus::kCancelled);
}

TEST_CASE("a wait on one replica wakes when another finishes the job", "[server][replicas]") {
  TestDatabase database;
  const auto a = database.open();
  const auto b = database.open();
  HeldRunner held;
  WorkerPool runs_it(*a, held.runner(), 1, 8);
  const std::string id = a->insert("{}", "d", 0, "");
  REQUIRE(eventually([&] { return runs_it.running() == 1; }));
  WorkerOptions slow_poll;
  slow_poll.idle_poll = std::chrono::seconds(30);
  WorkerPool waits(*b, held.runner(), 1, 8, slow_poll);
  std::atomic<bool> done{false};
  Clock::time_point woke;
  std::thread waiter([&] {
    done = waits.waitFor(id, 20.0);
    woke = Clock::now();
  });
  std::this_thread::sleep_for(milliseconds(200));
  const auto let_go = Clock::now();
  held.hold = false;
  waiter.join();
  CHECK(done);
  CHECK(woke - let_go < std::chrono::seconds(2));
  CHECK(b->get(id)->result_json == R"({"done":true})");
}

TEST_CASE("a job queued on one replica wakes an idle worker of another", "[server][replicas]") {
  TestDatabase database;
  const auto a = database.open();
  const auto b = database.open();
  HeldRunner held;
  held.hold = false;
  WorkerOptions slow_poll;
  slow_poll.idle_poll = std::chrono::seconds(30);  // only a notification can wake it in time
  WorkerPool works(*b, held.runner(), 1, 8, slow_poll);
  std::this_thread::sleep_for(milliseconds(100));  // idle, waiting
  const std::string id = a->insert("{}", "d", 0, "");
  WorkerPool waits(*a, held.runner(), 1, 8, slow_poll);
  REQUIRE(waits.waitFor(id, 5.0));
  CHECK(a->get(id)->status == JobStatus::kSucceeded);
}

TEST_CASE("the queue bound counts the jobs every replica queued", "[server][replicas]") {
  TestDatabase database;
  const auto a = database.open();
  const auto b = database.open();
  CHECK(a->submit(NewJob{"{}", "d", 0, ""}, 2).outcome == SubmitOutcome::kCreated);
  CHECK(b->submit(NewJob{"{}", "d", 0, ""}, 2).outcome == SubmitOutcome::kCreated);
  CHECK(a->submit(NewJob{"{}", "d", 0, ""}, 2).outcome == SubmitOutcome::kQueueFull);
  CHECK(b->submit(NewJob{"{}", "d", 0, ""}, 2).outcome == SubmitOutcome::kQueueFull);
  CHECK(b->queuedCount() == 2);
}

TEST_CASE("one idempotency key submitted to two replicas at once is one job",
          "[server][replicas]") {
  TestDatabase database;
  const auto a = database.open();
  const auto b = database.open();
  for (int round = 0; round < 20; ++round) {
    const std::string key = "key-" + std::to_string(round);
    std::string from_a, from_b;
    std::thread first([&] { from_a = a->insert("{}", "d", 0, key); });
    std::thread second([&] { from_b = b->insert("{}", "d", 0, key); });
    first.join();
    second.join();
    CHECK(from_a == from_b);
  }
  CHECK(a->queuedCount() == 20);
}

}  // namespace
}  // namespace reachgraph::server
