#pragma once

#include <string>
#include <vector>

#include "planning/motion/termination.h"
#include "planning/plan_request.h"
#include "planning/task/task_distribution.h"
#include "planning/task/task_planner.h"

namespace reachgraph {

/// A plan request answered: the task graph, the action set and its
/// schedule, and what it cost.
struct PlanResult {
  TaskPlan tasks;
  TaskSequence sequence;
  std::string planner;     ///< "min_removal" or "rrt_connect"
  double total_time_s = 0.0;
  bool timed_out = false;  ///< the time limit stopped it before every target was decided

  bool solved() const { return tasks.solved(); }
};

/// Plans a request end to end on its cell: the collision world, the motion
/// planner the options name, Algorithm 1, then the exact scheduler where the
/// instance allows it, else the paper's greedy distribution.
PlanResult solvePlan(const PlanRequest& request, const Termination& termination);

}  // namespace reachgraph
