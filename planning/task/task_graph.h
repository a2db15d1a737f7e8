#pragma once

#include <string>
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

/// One object of the manipulation task graph.
struct TaskNode {
  int object = -1;      ///< scene index
  bool target = false;  ///< a root
  int root = -1;        ///< the target (scene index) it was first reached from
  int root_cost = 0;    ///< nodes to remove between it and its root
  std::vector<int> parents;                  ///< node indices
  std::vector<ArmState> state;               ///< per robot
  std::vector<UnreachableReason> reason;     ///< per robot, when unreachable
  std::vector<std::vector<int>> obstacles;   ///< per robot: SO as scene indices
  std::vector<MotionResult> motion;          ///< per robot: the path found
};

/// One arc: `child` blocks `robot`'s path to `parent`; AND when that path
/// has more obstacles than one, OR when it has exactly one.
struct TaskArc {
  int parent = -1;  ///< node index
  int child = -1;   ///< node index
  int robot = 0;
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
  int nodeOf(int object) const;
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
};

}  // namespace reachgraph
