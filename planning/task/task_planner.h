#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "planning/motion/motion_planner.h"
#include "planning/task/task_graph.h"

#include <Eigen/Core>

namespace reachgraph {

/// One action of the set SA: `robot` removes `object`, or grasps it when it
/// is a target (and then holds it to the end), or delivers a target to its
/// place (a removal whose destination is the place: the hand is free after).
struct TaskAction {
  int object = -1;
  int robot = 0;
  bool grasp_target = false;  ///< a target that ends held (never one with a place)
  std::optional<Pose> place;  ///< a target delivered: the object's pose there
  std::vector<int> capable;   ///< robots that could take it (the scheduler may move it)
  /// Per robot: the objects that must be gone before that robot's path is
  /// free (its SO); meaningful for the capable robots.
  std::vector<std::vector<int>> after;
  /// Per robot: which of its ways at the object's node it takes (an index
  /// into TaskNode::ways), -1 for a robot not capable of it.
  std::vector<int> way;
};

/// Why a target was not reached.
enum class TargetFailure {
  kNone,
  kUnreachable,           ///< no arm has a grasp clear of fixed geometry
  kBlockedByFixed,        ///< grasps, but fixed geometry walls them off
  kBlockedByUnremovable,  ///< every way runs through objects no arm could take away
  kLoop,                  ///< the paper's mode (no alternatives): a loop, as it says
  kNoTransport,           ///< an arm could reach it, but the cell could not carry out its action
  kNoFreeArm,             ///< (solvePlan) only an arm that holds another target could take it
  kNoFreePlace,           ///< (solvePlan) every place it may go is taken or in fixed geometry
  kTimeLimit,
};

struct TargetOutcome {
  int object = -1;
  bool solved = false;
  TargetFailure reason = TargetFailure::kNone;  ///< when unsolved
  std::vector<int> blocking;                    ///< scene indices, with blocked_by_unremovable
};

/// What Algorithm 1 asks the motion planner with.
struct TaskQuery {
  std::vector<Eigen::VectorXd> starts;     ///< per robot
  std::vector<std::vector<Grasp>> grasps;  ///< per scene object
  std::vector<int> target_objects;         ///< scene indices, in request order
  std::vector<int> target_robots;          ///< per target: a robot index, or -1 for either
  /// Targets delivered (scene index -> the object's pose at its place): each
  /// is taken to its place like a removal, and no hand holds it at the end.
  std::map<int, Pose> places;
  std::uint64_t seed = 0;
  /// Ask an arm again, with the dead ends forbidden, when its way to a node
  /// runs through an object that can be in no solution (the node or one
  /// above it, a target, an object no arm can take away). false: the
  /// paper's Algorithm 1, one way per arm and node, a loop ends it.
  bool alternatives = true;
  /// Per (object, robot): objects the plan checker saw that arm's action on
  /// that object touch although its motion did not say so. Added to the
  /// motion planner's SO, so that the plan removes them first.
  std::map<std::pair<int, int>, ObjectSet> known_contacts;
  /// (object, robot) pairs the executable-plan stage could not realise:
  /// that arm is Null at that object's node, without asking.
  std::set<std::pair<int, int>> not_executable;
  /// Per (object, robot): grasps (indices into `grasps`, sorted) from which
  /// the executable-plan stage or the checker found that arm's action could
  /// not be carried out; its questions for that object avoid them.
  std::map<std::pair<int, int>, std::vector<int>> excluded_grasps;
  /// Per (delivered target, robot): grasps (sorted) from which that arm
  /// cannot hold the object at its place (no IK solution clear of the fixed
  /// geometry there); its questions for that target avoid them too.
  std::map<std::pair<int, int>, std::vector<int>> unplaceable_grasps;
  /// Ask the two arms' questions of a node at once, one on a thread of its
  /// own, where the planner allows it. The answers and the graph are the
  /// same either way, but where the time limit or a cancel cuts a question
  /// short (asked one after another, the second arm would be cut at once).
  bool concurrent_arms = true;
};

struct TaskPlan {
  TaskGraph graph{2};
  std::vector<TaskAction> actions;  ///< SA, targets last
  std::vector<TargetOutcome> targets;
  std::vector<int> paths;               ///< per robot: motion plans computed (Table I)
  std::vector<double> planning_time_s;  ///< per robot
  /// Each motion question the planner answered (not its memory), in order:
  /// its time, for the distribution of a query's cost inside a plan.
  std::vector<double> query_time_s;
  long collision_checks = 0;
  /// Of those, the checks made ahead for questions still to come
  /// (MotionPlanner::prepare) while an arm's answer was awaited; some of
  /// those questions never come.
  long collision_checks_ahead = 0;
  int alternative_queries = 0;  ///< motion questions asked again around a dead end
  /// The path `robot` takes for `action`: its way at the action's node.
  /// Throws std::logic_error for a robot not capable of it.
  const MotionResult& motion(const TaskAction& action, int robot) const;
  bool solved() const {
    for (const auto& target : targets)
      if (!target.solved) return false;
    return !targets.empty();
  }
};

/// Algorithm 1 of the paper: grows the manipulation task graph from the
/// targets, exploring the unexplored node of least root cost, asking the
/// planner for each arm, until a backtracking search finds every obstacle
/// of a target removable; then the next target. Talks to the motion
/// planner only through MotionPlanner, so tests can script it.
TaskPlan planTasks(const TaskQuery& query, MotionPlanner& planner, int robots,
                   const Termination& termination);

}  // namespace reachgraph
