#pragma once

#include <string>
#include <vector>

#include "planning/execution/executable_plan_builder.h"
#include "planning/motion/termination.h"
#include "planning/plan_request.h"
#include "planning/task/task_distribution.h"
#include "planning/task/task_planner.h"

namespace reachgraph {

/// A plan request answered: the task graph, the action set and its
/// schedule, and what it cost.
struct PlanResult {
  TaskPlan tasks;
  TaskSequence sequence;    ///< the schedule of actions
  ExecutionOutcome execution;  ///< the same made executable: timed segments, arms coordinated
  std::string planner;     ///< "min_removal" or "rrt_connect"
  double total_time_s = 0.0;
  bool timed_out = false;  ///< the time limit stopped it before every target was decided

  /// Every target reached, and a plan the cell can run.
  bool solved() const { return tasks.solved() && execution.executable; }
  /// The time the cell takes to run the plan.
  double sequenceDuration() const { return execution.plan.duration(); }
};

/// Plans a request end to end on its cell: the collision world, the motion
/// planner the options name, Algorithm 1, then the exact scheduler where the
/// instance allows it, else the paper's greedy distribution; then the
/// executable plan: segments, timing, coordination.
PlanResult solvePlan(const PlanRequest& request, const Termination& termination);

}  // namespace reachgraph
