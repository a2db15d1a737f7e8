#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "planning/motion/motion_planner.h"

namespace reachgraph {

/// A node's state for one arm, the paper's four (Section IV.A).
enum class ArmState {
  kUnexplored,   ///< Empty: no path computed yet
  kUnreachable,  ///< Null: the arm cannot grasp it (or only through a loop)
  kFree,         ///< Free: a path with no obstacles
  kBlocked,      ///< Blocked: a path whose obstacles SO must go first
};

/// "unexplored", "unreachable", "free", "blocked".
const char* armStateName(ArmState state);

/// Why an arm's state is unreachable.
/// kNotExecutable: the executable-plan stage could not realise that arm's
/// action on the object (no transport or retreat, the arms in conflict).
enum class UnreachableReason {
  kNone,
  kUnreachable,
  kBlockedByFixed,
  kLoop,
  kTimeLimit,
  kChildUnreachable,
  kNotExecutable
};

/// One way of an arm to a node: the path the motion planner found and the
/// removable objects it passes through (SO), which must go first.
struct TaskWay {
  std::vector<int> obstacles;  ///< SO as scene indices; empty: the way is free
  MotionResult motion;
};

/// One object of the manipulation task graph.
struct TaskNode {
  int object = -1;                        ///< scene index
  bool target = false;                    ///< a root
  int root = -1;                          ///< the target (scene index) it was first reached from
  int root_cost = 0;                      ///< nodes to remove between it and its root
  std::vector<int> parents;               ///< node indices
  std::vector<ArmState> state;            ///< per robot
  std::vector<UnreachableReason> reason;  ///< per robot, when unreachable
  /// Per robot: its ways in the order found, each an OR branch of its own:
  /// the planner's first, then those asked around dead ends. An arm that is
  /// Free has one empty way; one that is Null may keep ways found dead.
  std::vector<std::vector<TaskWay>> ways;
  /// Per robot: the way the solution takes when that arm acts here, else -1.
  std::vector<int> chosen_way;

  /// SO of `robot`'s way in the solution, else of its first way (empty
  /// when it has none).
  const std::vector<int>& obstacles(int robot) const;
};

/// One arc: `child` blocks way `way` of `robot` to `parent`; AND when that
/// way has more obstacles than one, OR when it has exactly one. The ways of
/// one arm, and the arms, are OR branches of each other.
struct TaskArc {
  int parent = -1;  ///< node index
  int child = -1;   ///< node index
  int robot = 0;
  int way = 0;  ///< index into the parent's ways[robot]
  bool is_and = false;
};

/// The AND/OR graph of Section IV: targets as roots, obstacles below.
class TaskGraph {
 public:
  explicit TaskGraph(int robots) : robots_(robots) {}

  int robotCount() const { return robots_; }
  /// Adds a node for `object` (or returns its node); roots are targets.
  int addNode(int object, bool target, int root, int root_cost);
  /// The node of a scene object, or -1.
  int nodeOf(int object) const {
    const auto found = node_of_.find(object);
    return found == node_of_.end() ? -1 : found->second;
  }
  /// True when `ancestor` is `node` or lies above it along parent links.
  bool isAncestor(int ancestor, int node) const;

  std::vector<TaskNode>& nodes() { return nodes_; }
  const std::vector<TaskNode>& nodes() const { return nodes_; }
  std::vector<TaskArc>& arcs() { return arcs_; }
  const std::vector<TaskArc>& arcs() const { return arcs_; }

 private:
  int robots_;
  std::vector<TaskNode> nodes_;
  std::vector<TaskArc> arcs_;
  std::unordered_map<int, int> node_of_;  // scene index -> node index
};

}  // namespace reachgraph
