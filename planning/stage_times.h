#pragma once

#include <array>
#include <chrono>
#include <cstddef>

namespace reachgraph {

/// The stages a plan's time is told in (README, `bench/stage_bench`).
enum class Stage : std::size_t {
  kSetup,          ///< the collision world, the planner, grasps of each object
  kGraspGoals,     ///< grasp goals: IK of each grasp and its checks
  kLabelSweep,     ///< labelling roadmap edges and vertices: which objects each touches
  kLabelSearch,    ///< the fewest-removal label search over the graph
  kGrowAndBridge,  ///< growing the roadmap near goals, RRT-Connect bridges
  kDenseRecheck,   ///< the found path again at the dense resolution, its shortcut, the clearance
                   ///< proof
  kApproachLift,   ///< straight approach and lift lines: made and checked
  kTaskGraph,      ///< Algorithm 1 itself, outside the motion queries
  /// A min_removal motion question outside the stages above: its search
  /// graph built (start and goals linked to the roadmap), labels derived
  /// from the memo; on an arm's first question, its roadmap taken from the
  /// cache, loaded or built, and its memo made.
  kQuestionOther,
  kSchedule,      ///< the task distribution
  kSegments,      ///< transports and retreats of the executable plan
  kTiming,        ///< time parameterization
  kCoordination,  ///< the two arms' timed motions against each other
  kCheck,         ///< the independent plan checker
  /// Waiting for the second arm's motion questions, asked on a thread of
  /// their own beside the first arm's (whose time goes to their stages).
  kSecondArm,
  /// Work for questions still to come (MotionPlanner::prepare), done while
  /// the other arm's answer is awaited, in time that would be a wait.
  kWorkAhead,
  kCount
};

/// Name of a stage as printed.
const char* stageName(Stage stage);

/// Seconds spent in each stage, exclusive of the stages inside it: the
/// wall time of the thread that plans, in parts. Work a helper thread does
/// beside it is not counted; the wait for it is (kSecondArm).
struct StageTimes {
  std::array<double, static_cast<std::size_t>(Stage::kCount)> seconds{};
  double& operator[](Stage stage) { return seconds[static_cast<std::size_t>(stage)]; }
  double operator[](Stage stage) const { return seconds[static_cast<std::size_t>(stage)]; }
  StageTimes& operator+=(const StageTimes& other) {
    for (std::size_t i = 0; i < seconds.size(); ++i) seconds[i] += other.seconds[i];
    return *this;
  }
};

/// Records this thread's stages into `times` while it lives (solvePlan
/// holds one); without one, StageScope costs a branch.
class StageRecording {
 public:
  explicit StageRecording(StageTimes* times);
  ~StageRecording();
  StageRecording(const StageRecording&) = delete;
  StageRecording& operator=(const StageRecording&) = delete;

 private:
  StageTimes* saved_times_;
  int saved_stage_;
  std::chrono::steady_clock::time_point saved_since_;
};

/// Time from here to the end of the scope goes to `stage` (and is paused
/// while an inner scope runs). Scopes nest; they cost two clock reads.
class StageScope {
 public:
  explicit StageScope(Stage stage);
  ~StageScope();
  StageScope(const StageScope&) = delete;
  StageScope& operator=(const StageScope&) = delete;

 private:
  int outer_ = -1;
  bool active_ = false;
};

}  // namespace reachgraph
