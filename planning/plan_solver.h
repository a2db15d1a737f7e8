#pragma once

#include <string>
#include <vector>

#include "planning/execution/executable_plan_builder.h"
#include "planning/motion/termination.h"
#include "planning/plan_request.h"
#include "planning/planning_caches.h"
#include "planning/stage_times.h"
#include "planning/task/task_distribution.h"
#include "planning/task/task_planner.h"
#include "planning/verify/plan_checker.h"

namespace reachgraph {

/// A plan request answered: the task graph, the action set and its
/// schedule, and what it cost.
struct PlanResult {
  TaskPlan tasks;
  TaskSequence sequence;  ///< the schedule of actions (of the targets reached, when not all are)
  ExecutionOutcome execution;  ///< the same made executable: timed segments, arms coordinated
  std::string planner;         ///< "min_removal" or "rrt_connect"
  double total_time_s = 0.0;
  bool timed_out = false;  ///< the time limit stopped it before every target was decided
  /// The plan checker's report on `execution.plan`, when it was built.
  bool checked = false;
  PlanCheckReport check;
  double check_time_s = 0.0;  ///< all rounds
  /// Task graphs solved: one, and one more for each round of what the
  /// checker found fed back.
  int rounds = 0;
  int memo_hits = 0;  ///< motion questions answered from an earlier round
  /// Where total_time_s went, stage by stage (time outside every stage
  /// is in none: the rest of solvePlan's own work).
  StageTimes stages;

  /// A plan the cell can run that the checker passed: for the reached
  /// targets (`partial` when some are not).
  bool executable() const {
    return execution.executable && checked && check.ok() && !execution.plan.steps.empty();
  }
  bool partial() const { return executable() && !tasks.solved(); }
  /// Every target reached, and a plan the cell can run.
  bool solved() const { return tasks.solved() && executable(); }
  /// The time the cell takes to run the plan.
  double sequenceDuration() const { return execution.plan.duration(); }
};

/// Plans a request end to end on its cell: the collision world, the motion
/// planner the options name, Algorithm 1, then the exact scheduler where the
/// instance allows it, else the paper's greedy distribution; then the
/// executable plan: segments, timing, coordination; then the plan checker.
/// What the checker finds an action touch is fed back to the task graph as
/// an obstacle of that action, and the graph solved again (a few rounds);
/// a plan the checker rejects is never solved. When some targets cannot be
/// had, the plan for the others is still made.
/// What it learns that holds beyond this request (roadmaps, kinematics
/// answers) goes to `caches`, and comes from there next time.
PlanResult solvePlan(const PlanRequest& request, const Termination& termination,
                     PlanningCaches& caches = PlanningCaches::process());

}  // namespace reachgraph
