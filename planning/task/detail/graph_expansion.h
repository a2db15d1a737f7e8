#pragma once

#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "planning/detail/helper_thread.h"
#include "planning/motion/motion_planner.h"
#include "planning/task/detail/backtracking.h"
#include "planning/task/task_planner.h"

namespace reachgraph::detail {

/// Algorithm 1 for one query: the task graph grown from its targets by
/// motion questions, the cheapest unexplored leaf first, each target's
/// solution found by the backtracking search, and the action set (SA) that
/// planTasks returns. One object per call of planTasks.
class GraphExpansion {
 public:
  GraphExpansion(const TaskQuery& query, MotionPlanner& planner, int robots,
                 const Termination& termination);

  /// Each target in request order, then the actions: the whole plan.
  TaskPlan run();

 private:
  // One target's search: lines 3-23 of Algorithm 1, and beyond the paper
  // the search for a solution of fewer actions and the ways around dead
  // ends. Adds what it solves to the solution.
  TargetOutcome planTarget(int target_object);
  // Why a target has no solution, from what the arms' first answers said
  // (with alternatives) or the node's states and reasons (without);
  // `loop_seen`: a question of its search ended Null through a loop.
  void explainFailure(int target_node, bool loop_seen, TargetOutcome* outcome) const;

  // Objects that can be in no solution of `node`: every node above it (a
  // loop) and every object that no arm can take away; with `with_targets`,
  // also every other target (each is a node), which cannot be thrown out
  // (only taken first, which costs the order of the targets and an arm).
  // The node's own object is never among them: it is the one grasped, which
  // a planner must not count as a wall.
  ObjectSet deadEnds(int node, bool with_targets) const;
  // A loop: an obstacle that is this node or above it on the branch.
  bool loopsBack(const ObjectSet& obstacles, int node) const;
  // What the questions cost, told to plan_ in the order they would have
  // been asked one after another (two arms' questions may run at once).
  struct AskLog {
    struct Entry {
      int robot;
      MotionStats stats;
      bool around;  // asked with objects forbidden
    };
    std::vector<Entry> entries;
  };
  void tell(const AskLog& log);
  // Arm r's question about `object`, nothing forbidden yet: its start,
  // grasps, the grasps ruled out for it, the seed.
  MotionRequest questionOf(int object, int r) const;
  // Asks the planner; changes nothing here but `log`.
  MotionResult ask(int node, int r, const ObjectSet* forbidden, AskLog* log) const;
  // Asks arm r around the dead ends of `node`, then around the hard ones
  // alone (a way through another target can still be had by taking that
  // target first). Returns the answer and what it was asked to avoid.
  // `first`: the arm's way asked without constraints, which serves as the
  // second answer when it avoids the hard dead ends.
  std::pair<MotionResult, ObjectSet> askAround(int node, int r, const MotionResult* first,
                                               AskLog* log) const;
  // The child of the solution below `target_node` (as `search` chose it)
  // that alone needs the most actions, two at least, asked around by the
  // arm whose way runs through it: a way found is added beside. False when
  // no such child is left unasked.
  bool askAroundCostliestChild(int target_node, Backtracking& search);
  // A way through an object no arm can take away (Null for every arm).
  bool throughNull(const ObjectSet& obstacles) const;
  // Adds `result` as another way (an OR branch) of arm r to `node` and
  // grows the graph by its obstacles; a way it has already is not repeated.
  void addWay(int node, int r, const MotionResult& result);
  // Records arm r's answer for `node`: a way, or why there is none.
  // `dead_end`: the answer to a question around dead ends (`forbidden`),
  // whose failure is told as `dead_end_reason`. Returns true when the arm
  // ended Null through a loop or a dead end.
  bool adoptWay(int node, int r, const MotionResult& result, bool dead_end,
                const ObjectSet& forbidden, UnreachableReason dead_end_reason);
  // Arm r's questions for its way to `node`: unconstrained first; a way
  // through a dead end is asked again with the dead ends forbidden (the
  // paper stops at it).
  struct Exploration {
    MotionResult first;
    bool asked_around = false;
    MotionResult around;  // that answer, and what it was asked to avoid
    ObjectSet forbidden;
    AskLog log;
  };
  // Asks without changing the graph. What it reads (the dead ends of
  // `node`, which nodes are above it) no other arm's exploration of the
  // same node changes, so the arms' questions may be asked at once.
  Exploration askExplore(int node, int r) const;
  // Each arm of `arms` explored at `node` (at once where the planner can),
  // the answers adopted in arm order. Returns true when an arm ended Null
  // through a loop or a dead end. `target_node`: the target whose search
  // this is, whose nodes are likely asked next.
  bool exploreArms(int target_node, int node, const std::vector<int>& arms);
  // The first questions likely asked after those of `node`, for the arm
  // answered first to prepare while the other is still asked: each arm's
  // of the unexplored nodes below `target_node` (least root cost first, as
  // line 5 takes them), then of the other unexplored nodes; none asked or
  // prepared before.
  std::vector<MotionRequest> questionsAhead(int target_node, int node) const;
  // Adopts arm r's answers: the arm is Null only when no way avoids the
  // dead ends. A first way through another target stays beside the way
  // around it, an OR branch of its own: taking that target first may cost
  // fewer actions. Returns true when the arm ended Null through a loop or a
  // dead end.
  bool adoptExploration(int node, int r, const Exploration& exploration);
  // Forgets arm r's ways to `node` that pass through `object`: their arcs,
  // and the node as a parent of children no other arc of it reaches. The
  // ways left are numbered again in order.
  void dropWaysThrough(int node, int r, int object);
  // `dead` is Null for every arm: each way through it is dropped, an arm
  // left with no way is asked again around it, and a parent left Null for
  // every arm passes the question up.
  bool reaskAround(int dead);
  // Whether reaskAround, at `object` gone dead, will ask arm r of `node`
  // again: it is Blocked, each of its ways runs through `object`, and it
  // has questions left.
  bool askedAgain(int node, int r, int object) const;
  // reaskAround for one parent's arm: its ways through `object` dropped; if
  // none is left, asked again around the dead ends (or `asked`, its answer
  // asked beforehand) or, out of questions, Null; a parent left Null for
  // every arm goes to `pending`. True when it ended Null by a dead end.
  bool reaskArm(int parent, int r, int object, const Exploration* asked, std::vector<int>* pending);
  // Arm r of `parent` asked again around its dead ends (`around`,
  // `forbidden`, `log`); changes nothing here.
  Exploration askAgain(int parent, int r) const;
  TaskAction makeAction(int node, WayChoice choice, const std::vector<char>& is_target,
                        const std::set<int>& removed) const;
  // Null for every arm: the arcs into it cannot be satisfied, so each parent
  // loses that arm's branch (and passes it on when it has no arm left).
  void propagateUnreachable(int node);

  const TaskQuery& query_;
  MotionPlanner& planner_;
  const int robots_;
  const Termination& termination_;
  TaskPlan plan_;
  TaskGraph& graph_;
  std::vector<int> allowed_robot_;  // per node: the only arm a pinned target allows, else -1
  // Per (node, robot): the unconstrained answer's status and SO, from which
  // an unsolved target's reason is told.
  std::map<std::pair<int, int>, std::pair<MotionStatus, ObjectSet>> first_answers_;
  std::vector<std::pair<int, WayChoice>> solution_;  // SA in removal order: node, arm, way
  std::map<int, int> in_solution_;                   // node -> robot, the same
  std::map<std::pair<int, int>, int> reasked_;       // (node, robot) -> questions around dead ends
  std::set<std::tuple<int, int, int>> asked_around_child_;  // (node, robot, object) asked around
  std::set<std::pair<int, int>> prepared_;  // (object, robot): its first question prepared
  bool stopped_ = false;
  // Whether two arms' questions are to be asked at once: the query and the
  // planner allow it, and the helper thread is there (made on first use).
  bool askAtOnce();
  std::unique_ptr<HelperThread> helper_;
  bool no_helper_ = false;  // the system had no thread for it
};

}  // namespace reachgraph::detail
