#include "planning/task/task_planner.h"

#include <stdexcept>
#include <string>

#include "planning/task/detail/graph_expansion.h"

namespace reachgraph {

const MotionResult& TaskPlan::motion(const TaskAction& action, int robot) const {
  const int way =
      robot >= 0 && robot < static_cast<int>(action.way.size()) ? action.way[robot] : -1;
  if (way < 0)
    throw std::logic_error("a robot not capable of the action on object " +
                           std::to_string(action.object));
  return graph.nodes()[graph.nodeOf(action.object)].ways[robot][way].motion;
}

TaskPlan planTasks(const TaskQuery& query, MotionPlanner& planner, int robots,
                   const Termination& termination) {
  return detail::GraphExpansion(query, planner, robots, termination).run();
}

}  // namespace reachgraph
