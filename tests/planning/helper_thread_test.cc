#include "planning/detail/helper_thread.h"

#include <atomic>
#include <stdexcept>
#include <thread>

#include "planning/stage_times.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

using detail::HelperThread;

TEST_CASE("a helper thread runs its task beside the caller's, on one thread of its own",
          "[helper]") {
  HelperThread helper;
  std::thread::id first_helper_id;
  for (int round = 0; round < 50; ++round) {
    std::thread::id helper_id, here_id;
    int task_runs = 0, here_runs = 0;
    helper.runBeside([&] { helper_id = std::this_thread::get_id(), ++task_runs; },
                     [&] { here_id = std::this_thread::get_id(), ++here_runs; }, Stage::kSecondArm);
    CHECK(task_runs == 1);  // both done by the time it returns
    CHECK(here_runs == 1);
    CHECK(here_id == std::this_thread::get_id());
    CHECK(helper_id != here_id);
    if (round == 0) first_helper_id = helper_id;
    CHECK(helper_id == first_helper_id);  // the same thread kept, not one per task
  }
}

TEST_CASE("a helper thread's task and the caller's run at the same time", "[helper]") {
  HelperThread helper;
  // Each side waits for the other to have started: one after the other, it would never end.
  std::atomic<bool> task_started{false}, here_started{false};
  helper.runBeside(
      [&] {
        task_started = true;
        while (!here_started) std::this_thread::yield();
      },
      [&] {
        here_started = true;
        while (!task_started) std::this_thread::yield();
      },
      Stage::kSecondArm);
  CHECK(task_started);
  CHECK(here_started);
}

TEST_CASE("what either side throws comes out of runBeside once both are done", "[helper]") {
  HelperThread helper;
  std::atomic<bool> other_done{false};
  CHECK_THROWS_AS(helper.runBeside([] { throw std::runtime_error("task"); },
                                   [&] { other_done = true; }, Stage::kSecondArm),
                  std::runtime_error);
  CHECK(other_done);
  other_done = false;
  CHECK_THROWS_WITH(
      helper.runBeside([&] { other_done = true; }, [] { throw std::invalid_argument("here"); },
                       Stage::kSecondArm),
      "here");
  CHECK(other_done);  // the task was waited for before the throw left
  // Both throw: the caller's own comes out.
  CHECK_THROWS_WITH(helper.runBeside([] { throw std::runtime_error("task"); },
                                     [] { throw std::runtime_error("here"); }, Stage::kSecondArm),
                    "here");
  // And the helper still works.
  int runs = 0;
  helper.runBeside([&] { ++runs; }, [] {}, Stage::kSecondArm);
  CHECK(runs == 1);
}

TEST_CASE("the caller's wait for the helper goes to the stage it names", "[helper]") {
  HelperThread helper;
  StageTimes times;
  {
    const StageRecording recording(&times);
    const StageScope graph(Stage::kTaskGraph);
    helper.runBeside([] { std::this_thread::sleep_for(std::chrono::milliseconds(30)); }, [] {},
                     Stage::kSecondArm);
  }
  CHECK(times[Stage::kSecondArm] >= 0.025);
  CHECK(times[Stage::kTaskGraph] < times[Stage::kSecondArm]);
}

}  // namespace
}  // namespace reachgraph
