#pragma once

#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "planning/task/task_graph.h"

namespace reachgraph::detail {

/// A cost no solution reaches: the node cannot be had.
constexpr int kUnsolvable = std::numeric_limits<int>::max() / 4;

/// Whether no arm can reach the node by any way.
bool nullForEveryArm(const TaskNode& node);
/// Whether no arm has been asked about the node yet.
bool isUnexplored(const TaskNode& node);

// A choice at a node: the arm that acts there and which of its ways it takes.
struct WayChoice {
  static constexpr int kNone = -1;        // not in the solution
  static constexpr int kUnexplored = -2;  // counted as one free action, arm unknown
  int robot = kNone;
  int way = -1;
  /// The arms that take a target at this node or below it, by the choices
  /// made there: each holds its target from then on.
  unsigned holders = 0;
};

struct BacktrackingOptions {
  /// Count a node no arm has been asked about as one action that needs
  /// nothing first, which bounds what exploring could still give.
  bool unexplored_free = false;
  /// A node the solution already takes, met again below another of its
  /// nodes, costs nothing more: the cost is the number of actions, not of
  /// paths in the tree (the paper's search counts the tree).
  bool share_nodes = false;
};

// The backtracking search of Section IV.C: a node is solvable for an arm
// that reaches it free, or by a way whose obstacles are all solvable in
// turn (never through a node already on the branch). Every way of every arm
// is an OR branch; the one of fewest actions wins. Returns the number of
// actions, and the chosen arm and way per node.
class Backtracking {
 public:
  /// `done`: the nodes already in the solution of an earlier target, with
  /// their arms; they cost nothing more.
  Backtracking(const TaskGraph& graph, const std::vector<int>& allowed_robot,
               const std::map<int, int>& done, BacktrackingOptions options = {})
      : graph_(graph),
        allowed_robot_(allowed_robot),
        done_(done),
        options_(options),
        choice_(graph.nodes().size()) {}

  /// `busy`: the arms (a bit each) with work above `node` on this branch,
  /// which must wait for it to be gone. A target is held to the end by the
  /// arm that grasps it, so none of them may take a target in their way.
  /// `bound`: the caller needs fewer actions than this; an answer at or
  /// above it is not exact (branch and bound), kUnsolvable when none.
  int cost(int node, std::vector<char>* on_branch, unsigned busy = 0, int bound = kUnsolvable);

  /// The unexplored nodes the solution below `node` counted as free.
  std::vector<int> unexplored(int node);

  // The actions of the solution below `node`, children first, each with
  // its arm and way.
  void collect(int node, std::set<int>* seen, std::vector<std::pair<int, WayChoice>>* out);

 private:
  // The arms holding a target at `node` or below it as the search chose.
  unsigned holdersOf(int node) const;
  void choose(int node, WayChoice choice);
  void undo(std::size_t mark);

  const TaskGraph& graph_;
  const std::vector<int>& allowed_robot_;
  const std::map<int, int>& done_;
  const BacktrackingOptions options_;
  std::vector<WayChoice> choice_;                 // per node
  std::vector<std::pair<int, WayChoice>> trail_;  // (node, its choice before), to undo
};

}  // namespace reachgraph::detail
