#include "planning/stage_times.h"

#include <chrono>
#include <string>

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

// Spins until the steady clock has moved on: each scope below lasts a
// measurable time without a sleep.
void spinAWhile() {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::microseconds(200)) {
  }
}

TEST_CASE(
    "stage scopes count their time exclusive of the scopes inside them, only while recorded") {
  {
    const StageScope unrecorded(Stage::kCheck);  // no recording: nothing to count into
    spinAWhile();
  }
  StageTimes times;
  const auto started = std::chrono::steady_clock::now();
  {
    const StageRecording recording(&times);
    const StageScope outer(Stage::kTaskGraph);
    spinAWhile();
    {
      const StageScope inner(Stage::kLabelSweep);
      spinAWhile();
      {
        const StageScope deeper(Stage::kLabelSearch);
        spinAWhile();
      }
      spinAWhile();
    }
    spinAWhile();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  CHECK(times[Stage::kTaskGraph] >= 400e-6);   // two spins of its own
  CHECK(times[Stage::kLabelSweep] >= 400e-6);  // two of its own, not the deeper one's
  CHECK(times[Stage::kLabelSearch] >= 200e-6);
  double sum = 0.0;
  for (double seconds : times.seconds) sum += seconds;
  CHECK(sum <= wall);
  CHECK(times[Stage::kCheck] == 0.0);
  // The recording has ended: a scope now counts nowhere.
  const StageTimes before = times;
  {
    const StageScope after(Stage::kCheck);
    spinAWhile();
  }
  CHECK(times.seconds == before.seconds);
  CHECK(std::string(stageName(Stage::kLabelSweep)) == "label sweeps");
}

}  // namespace
}  // namespace reachgraph
