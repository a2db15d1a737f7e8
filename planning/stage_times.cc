#include "planning/stage_times.h"

namespace reachgraph {

namespace {

using Clock = std::chrono::steady_clock;

// This thread's recording: where the time goes, the stage it goes to now
// (-1: none yet), and since when.
struct Recording {
  StageTimes* times = nullptr;
  int stage = -1;
  Clock::time_point since;
};
thread_local Recording current;

// Ends the running stage's interval now and starts the next one's.
void switchTo(int stage) {
  const Clock::time_point now = Clock::now();
  if (current.stage >= 0) {
    current.times->seconds[static_cast<std::size_t>(current.stage)] +=
        std::chrono::duration<double>(now - current.since).count();
  }
  current.stage = stage;
  current.since = now;
}

}  // namespace

const char* stageName(Stage stage) {
  switch (stage) {
    case Stage::kSetup:
      return "setup";
    case Stage::kGraspGoals:
      return "grasp goals";
    case Stage::kLabelSweep:
      return "label sweeps";
    case Stage::kLabelSearch:
      return "label search";
    case Stage::kGrowAndBridge:
      return "grow, bridge";
    case Stage::kDenseRecheck:
      return "dense recheck";
    case Stage::kApproachLift:
      return "approach, lift";
    case Stage::kTaskGraph:
      return "task graph";
    case Stage::kQuestionOther:
      return "question, other";
    case Stage::kSchedule:
      return "schedule";
    case Stage::kSegments:
      return "segments";
    case Stage::kTiming:
      return "timing";
    case Stage::kCoordination:
      return "coordination";
    case Stage::kCheck:
      return "checker";
    case Stage::kSecondArm:
      return "second arm";
    case Stage::kWorkAhead:
      return "work ahead";
    case Stage::kCount:
      break;
  }
  return "?";
}

StageRecording::StageRecording(StageTimes* times)
    : saved_times_(current.times), saved_stage_(current.stage), saved_since_(current.since) {
  if (current.times) switchTo(-1);  // an outer recording's stage stops here
  current.times = times;
  current.stage = -1;
}

StageRecording::~StageRecording() {
  if (current.times) switchTo(-1);
  current.times = saved_times_;
  current.stage = saved_stage_;
  current.since = Clock::now();
}

StageScope::StageScope(Stage stage) {
  if (!current.times) return;
  active_ = true;
  outer_ = current.stage;
  switchTo(static_cast<int>(stage));
}

StageScope::~StageScope() {
  if (active_ && current.times) switchTo(outer_);
}

}  // namespace reachgraph
