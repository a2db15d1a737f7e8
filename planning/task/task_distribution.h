#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planning/task/task_planner.h"

namespace reachgraph {

/// One step of the task sequence: per robot the index of the action it
/// takes (into TaskPlan::actions), or -1 when it waits.
struct TaskStep {
  std::vector<int> action;
};

struct TaskSequence {
  std::vector<TaskStep> steps;
  std::vector<int> robot_of_action;  ///< the arm each action went to
  std::string scheduler;             ///< "exact" or "greedy"
  bool optimal = false;              ///< fewest steps, proven
  /// Every action has a step. False when none can: each arm holds at most
  /// one target, and two targets only one arm can reach cannot both be held.
  bool complete = true;
};

struct DistributionOptions {
  int exact_max_actions = 16;      ///< larger instances go to the greedy
  long exact_max_states = 500000;  ///< budget of the exact search
  bool compact = true;             ///< compactSequence the result
};

/// The paper's taskDistribution: per step, each arm takes a ready removal,
/// the one that unlocks the most others first; a target's grasp is its
/// arm's last action. Stops when no arm can take what is left
/// (`complete` false).
TaskSequence greedyDistribution(const TaskPlan& plan, int robots);

/// Fewest steps, by breadth-first search over which actions are done; the
/// arm of each action is free among those capable of it. Returns nullopt
/// beyond the options' budget.
std::optional<TaskSequence> exactDistribution(const TaskPlan& plan, int robots,
                                              const DistributionOptions& options = {});

/// Moves each action to the earliest step from which its arm has nothing
/// else to do and everything its path needs gone is gone, keeping each
/// arm's own order (a grasp stays its arm's last action), and drops empty
/// steps: never more steps, and arms that waited work beside the other.
TaskSequence compactSequence(const TaskPlan& plan, TaskSequence sequence);

/// The exact schedule when the instance fits the budget, else the greedy;
/// compacted unless the options say not.
TaskSequence distributeTasks(const TaskPlan& plan, int robots,
                             const DistributionOptions& options = {});

}  // namespace reachgraph
