#include "planning/plan_solver.h"

#include <chrono>
#include <stdexcept>

#include "planning/collision/collision_world.h"
#include "planning/motion/motion_planner.h"
#include "planning/scene/grasps.h"

namespace reachgraph {

PlanResult solvePlan(const PlanRequest& request, const Termination& termination) {
  const auto started = std::chrono::steady_clock::now();
  if (!request.cell) throw std::invalid_argument("plan request without a cell");
  const Cell& cell = *request.cell;
  // Each arm plans around the other standing at home, where it waits.
  CollisionWorldOptions world_options;
  world_options.park_other_robots = true;
  const CollisionWorld world(cell, request.objects, world_options);
  auto planner = makeMotionPlanner(request.options.planner, cell, world);

  TaskQuery query;
  for (const RobotModel& robot : cell.robots) query.starts.push_back(robot.home);
  AutoGraspOptions grasp_options;
  grasp_options.count = request.options.grasps_per_object;
  for (const SceneObject& object : request.objects) query.grasps.push_back(graspsOf(object, grasp_options));
  for (const Target& target : request.targets) {
    const int object = request.objectIndex(target.object);
    if (object < 0) throw std::invalid_argument("target names unknown object " + target.object);
    query.target_objects.push_back(object);
    query.target_robots.push_back(target.robot ? cell.robotIndex(*target.robot) : -1);
  }
  query.seed = request.options.seed;
  query.alternatives = request.options.alternatives;

  PlanResult result;
  result.planner = planner->name();
  const int robots = static_cast<int>(cell.robots.size());
  result.tasks = planTasks(query, *planner, robots, termination);
  for (const TargetOutcome& target : result.tasks.targets)
    if (!target.solved && target.reason == "time_limit") result.timed_out = true;
  if (result.tasks.solved()) {
    DistributionOptions as_scheduled;
    as_scheduled.compact = false;
    TaskSequence plain = distributeTasks(result.tasks, robots, as_scheduled);
    result.sequence = compactSequence(result.tasks, plain);
    if (result.sequence.complete) {
      result.execution = buildExecutablePlan(request, world, result.tasks, result.sequence, termination);
      auto same = [](const TaskSequence& a, const TaskSequence& b) {
        if (a.steps.size() != b.steps.size()) return false;
        for (std::size_t s = 0; s < a.steps.size(); ++s)
          if (a.steps[s].action != b.steps[s].action) return false;
        return true;
      };
      if (!result.execution.executable && result.execution.reason != "time_limit" && !same(plain, result.sequence)) {
        // Compacting moved an action beside the other arm's: with objects
        // still on the table that the schedule had removed first, or a
        // target held in the way. Try the schedule as the scheduler made it.
        ExecutionOutcome second = buildExecutablePlan(request, world, result.tasks, plain, termination);
        if (second.executable) {
          result.sequence = std::move(plain);
          result.execution = std::move(second);
        }
      }
    } else {
      result.execution.reason = "no_free_arm";
      std::vector<char> scheduled(result.tasks.actions.size(), 0);
      for (const TaskStep& step : result.sequence.steps)
        for (int a : step.action)
          if (a >= 0) scheduled[a] = 1;
      for (std::size_t a = 0; a < scheduled.size(); ++a) {
        if (scheduled[a] || !result.tasks.actions[a].grasp_target) continue;
        result.execution.failed_object = result.tasks.actions[a].object;
        result.execution.detail = "each arm holds one target, and the arm that can reach " +
                                  request.objects[result.tasks.actions[a].object].id + " holds another";
        break;
      }
    }
    if (result.execution.reason == "time_limit") result.timed_out = true;
  }
  result.total_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace reachgraph
