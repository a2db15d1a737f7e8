#include "planning/task/task_distribution.h"
#include "planning/task/task_planner.h"
#include "tests/planning/scripted_planner.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

using testing::assignment;
using testing::checkSequenceConsistent;
using testing::names;
using testing::node;
using testing::query;
using testing::ScriptedPlanner;

TEST_CASE("scripted cases: AND arcs, loops, unreachable and pinned targets", "[task]") {
  SECTION("an AND arc: both obstacles must go") {
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2, 3});
    planner.free(0, 2);
    planner.free(0, 3);
    const TaskPlan plan = planTasks(query({1}), planner, 2, Termination());
    REQUIRE(plan.solved());
    CHECK(plan.actions.size() == 3);
    CHECK(plan.graph.arcs().size() == 2);
    for (const TaskArc& arc : plan.graph.arcs()) CHECK(arc.is_and);
  }
  SECTION("a loop makes the branch unreachable and the target unsolved") {
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2});
    planner.blocked(0, 2, {1});
    const TaskPlan plan = planTasks(query({1}), planner, 2, Termination());
    CHECK_FALSE(plan.solved());
    REQUIRE(plan.targets.size() == 1);
    // No way avoids O2, and O2 needs O1 gone first: O2 can never be taken.
    CHECK(plan.targets[0].reason == TargetFailure::kBlockedByUnremovable);
    CHECK(names(plan.targets[0].blocking) == std::vector<int>{2});
    CHECK(node(plan, 2).reason[0] == UnreachableReason::kLoop);
  }
  SECTION("a target no arm can reach: unsolved with a reason, the other solved") {
    ScriptedPlanner planner;
    planner.free(1, 2);
    const TaskPlan plan = planTasks(query({1, 2}), planner, 2, Termination());
    CHECK_FALSE(plan.solved());
    CHECK_FALSE(plan.targets[0].solved);
    CHECK(plan.targets[0].reason == TargetFailure::kUnreachable);
    CHECK(plan.targets[1].solved);
    CHECK(node(plan, 1).state ==
          std::vector<ArmState>{ArmState::kUnreachable, ArmState::kUnreachable});
  }
  SECTION("a target fixed to an arm stays with it") {
    ScriptedPlanner planner;
    planner.free(0, 1);
    planner.blocked(1, 1, {3});
    planner.free(1, 3);
    planner.free(0, 3);
    const TaskPlan plan = planTasks(query({1}, {1}), planner, 2, Termination());
    REQUIRE(plan.solved());
    CHECK(node(plan, 1).state[0] == ArmState::kUnreachable);  // R1 not asked: the target is R2's
    const TaskSequence sequence = distributeTasks(plan, 2);
    checkSequenceConsistent(plan, sequence);
    CHECK(assignment(plan, sequence).at(1) == 1);
  }
  SECTION("a loop is resolved by asking the arm again with the loop forbidden") {
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2});
    planner.blocked(0, 2, {1});    // R1 to O2 through O1: the loop
    planner.otherwise(0, 2, {3});  // ... or around O1, through O3
    planner.free(0, 3);
    const TaskPlan plan = planTasks(query({1}), planner, 2, Termination());
    REQUIRE(plan.solved());
    CHECK(names(node(plan, 2).obstacles(0)) == std::vector<int>{3});
    CHECK(plan.actions.size() == 3);
    // Around the loop, and then R1 to O1 around O2, which needs O3 first,
    // for a way of fewer actions (there is none).
    CHECK(plan.alternative_queries == 2);
    CHECK(planner.forbidden_calls == 2);
  }
  SECTION("the paper's mode keeps the loop") {
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2});
    planner.blocked(0, 2, {1});
    planner.otherwise(0, 2, {3});
    planner.free(0, 3);
    TaskQuery paper = query({1});
    paper.alternatives = false;
    const TaskPlan plan = planTasks(paper, planner, 2, Termination());
    CHECK_FALSE(plan.solved());
    CHECK(plan.targets[0].reason == TargetFailure::kLoop);
    CHECK(planner.forbidden_calls == 0);
  }
  SECTION("a target in the way is never thrown out: taken first, or gone around") {
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2});    // R1 to target O1 through target O2
    planner.otherwise(0, 1, {3});  // ... or through O3
    planner.free(0, 3);
    planner.free(1, 2);
    const TaskPlan plan = planTasks(query({1, 2}), planner, 2, Termination());
    REQUIRE(plan.solved());
    // Both ways are OR branches; R2 taking O2 first needs no removal.
    REQUIRE(node(plan, 1).ways[0].size() == 2);
    CHECK(names(node(plan, 1).obstacles(0)) == std::vector<int>{2});
    for (const TaskAction& action : plan.actions) CHECK(action.grasp_target);
  }
  SECTION("a target that is the only way in is taken first, by the other arm") {
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2, 3});  // R1 to target O1 only through target O2 and O3
    planner.free(0, 3);
    planner.free(1, 2);  // R2 takes O2; R2 cannot reach O1, R1 not O2
    const TaskPlan plan = planTasks(query({1, 2}), planner, 2, Termination());
    REQUIRE(plan.solved());
    CHECK(plan.actions.size() == 3);
    for (const bool exact : {true, false}) {
      DistributionOptions options;
      options.exact_max_actions = exact ? 16 : 0;
      const TaskSequence sequence = distributeTasks(plan, 2, options);
      INFO((exact ? "exact" : "greedy"));
      REQUIRE(sequence.complete);
      checkSequenceConsistent(plan, sequence);
      const std::map<int, int> arm = assignment(plan, sequence);
      CHECK(arm.at(1) == 0);
      CHECK(arm.at(2) == 1);
      CHECK(sequence.steps.size() == 2);  // O3 beside O2's grasp, then O1
    }
  }
  SECTION("an action the cell could not carry out moves to the other arm") {
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2});  // R1 to target O1 through O2
    planner.free(0, 2);          // O2: free for both arms ...
    planner.free(1, 2);
    TaskQuery q = query({1});
    q.not_executable.insert({1, 0});  // ... but R1 found no transport for it
    const TaskPlan plan = planTasks(q, planner, 2, Termination());
    REQUIRE(plan.solved());
    CHECK(node(plan, 2).state[0] == ArmState::kUnreachable);
    CHECK(node(plan, 2).reason[0] == UnreachableReason::kNotExecutable);
    for (const TaskAction& action : plan.actions)
      if (action.object == 1) CHECK(action.capable == std::vector<int>{1});
  }
  SECTION("the arm chosen for a target in the way is the winning branch's, never a busy arm") {
    // R1's way to O1 needs target O2 and O4 gone; R2's needs O3, whose own
    // way needs O2 and O5 (which no arm reaches). R1 wins: O2 must go to
    // R2, whatever the losing R2 branch tried for it.
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2, 4});
    planner.blocked(1, 1, {3});
    planner.blocked(1, 3, {2, 5});
    planner.free(0, 2);
    planner.free(1, 2);
    planner.free(0, 4);
    const TaskPlan plan = planTasks(query({1, 2}), planner, 2, Termination());
    REQUIRE(plan.solved());
    for (const TaskAction& action : plan.actions) {
      if (action.object == 0) CHECK(action.robot == 0);
      if (action.object == 1) CHECK(action.robot == 1);
    }
    const TaskSequence sequence = distributeTasks(plan, 2);
    REQUIRE(sequence.complete);
    checkSequenceConsistent(plan, sequence);
  }
  SECTION("two targets each only through the other: no order works") {
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2});
    planner.blocked(1, 2, {1});
    const TaskPlan plan = planTasks(query({1, 2}), planner, 2, Termination());
    CHECK_FALSE(plan.targets[0].solved);
    CHECK_FALSE(plan.targets[1].solved);
  }
  SECTION("an unremovable neighbour is avoided: the parent asks again around it") {
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2});    // O2: no arm can take it
    planner.otherwise(0, 1, {3});  // around it, through O3
    planner.free(0, 3);
    const TaskPlan plan = planTasks(query({1}), planner, 2, Termination());
    REQUIRE(plan.solved());
    CHECK(node(plan, 1).state[0] == ArmState::kBlocked);
    CHECK(names(node(plan, 1).obstacles(0)) == std::vector<int>{3});
    for (const TaskArc& arc : plan.graph.arcs())
      CHECK(plan.graph.nodes()[arc.child].object != 1);  // O2's arc dropped
  }
  SECTION(
      "a way through a target and the way around it are OR branches: the search takes the "
      "cheaper") {
    // R1 reaches target O1 through target O2, or around it through O3 and
    // O4. R2 takes O2 free: taking O2 first costs 2 actions, going around 4.
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2});
    planner.otherwise(0, 1, {3, 4});
    planner.free(1, 2);
    planner.free(0, 3);
    planner.free(0, 4);
    const TaskPlan plan = planTasks(query({1, 2}), planner, 2, Termination());
    REQUIRE(plan.solved());
    const TaskNode& target = node(plan, 1);
    REQUIRE(target.ways[0].size() == 2);
    CHECK(names(target.ways[0][0].obstacles) == std::vector<int>{2});
    CHECK(names(target.ways[0][1].obstacles) == std::vector<int>{3, 4});
    CHECK(target.chosen_way[0] == 0);
    int arcs_of_second_way = 0;
    for (const TaskArc& arc : plan.graph.arcs())
      if (arc.parent == plan.graph.nodeOf(0) && arc.way == 1) ++arcs_of_second_way;
    CHECK(arcs_of_second_way == 2);
    REQUIRE(plan.actions.size() == 2);
    CHECK(plan.actions[0].object == 1);
    CHECK(plan.actions[0].robot == 1);
    CHECK(plan.actions[1].object == 0);
    CHECK(plan.actions[1].robot == 0);
    CHECK(plan.actions[1].way[0] == 0);

    SECTION("and with the way around the cheaper, the search takes that one") {
      ScriptedPlanner around;
      around.blocked(0, 1, {2});
      around.otherwise(0, 1, {3});
      around.blocked(1, 2, {4, 5});  // target O2 itself costs three actions
      around.free(0, 3);
      around.free(0, 4);
      around.free(0, 5);
      const TaskPlan second = planTasks(query({1, 2}), around, 2, Termination());
      REQUIRE(second.solved());
      REQUIRE(node(second, 1).ways[0].size() == 2);
      CHECK(node(second, 1).chosen_way[0] == 1);
      REQUIRE(second.actions.size() == 5);
      CHECK(second.actions[0].object == 2);
      for (const TaskAction& action : second.actions)
        if (action.object == 0) CHECK(action.after[0] == std::vector<int>{2});
    }
    SECTION("the paper's mode keeps one way per arm") {
      TaskQuery paper = query({1, 2});
      paper.alternatives = false;
      const TaskPlan one = planTasks(paper, planner, 2, Termination());
      CHECK(node(one, 1).ways[0].size() == 1);
    }
  }
  SECTION(
      "an object two obstacles share counts once: the fewest actions, not the fewest paths in the "
      "tree") {
    // R1: O2 and O3, which both need O4, which needs O5: 5 actions (a tree
    // count says 7). R2: five free obstacles, 6 actions.
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2, 3});
    planner.blocked(1, 1, {6, 7, 8, 9, 10});
    planner.blocked(0, 2, {4});
    planner.blocked(0, 3, {4});
    planner.blocked(0, 4, {5});
    for (int o : {5, 6, 7, 8, 9, 10}) planner.free(0, o);
    const TaskPlan plan = planTasks(query({1}), planner, 2, Termination());
    REQUIRE(plan.solved());
    REQUIRE(plan.actions.size() == 5);
    CHECK(plan.actions.back().robot == 0);
  }
  SECTION("after a first solution, a cheaper one the bound still allows is explored for") {
    // Explored by root cost, R1's way (three free obstacles: 4 actions) is
    // solved before O5, below R2's way, is asked about; O5 is free, and R2's
    // way costs 3.
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2, 3, 6});
    planner.blocked(1, 1, {4});
    planner.blocked(0, 4, {5});
    planner.blocked(1, 4, {5});
    for (int o : {2, 3, 6, 5}) planner.free(0, o);
    const TaskPlan plan = planTasks(query({1}), planner, 2, Termination());
    REQUIRE(plan.solved());
    REQUIRE(plan.actions.size() == 3);
    CHECK(plan.actions.back().robot == 1);
    CHECK(node(plan, 5).state[0] == ArmState::kFree);

    SECTION("the paper's mode takes the first solution") {
      TaskQuery paper = query({1});
      paper.alternatives = false;
      const TaskPlan first = planTasks(paper, planner, 2, Termination());
      REQUIRE(first.solved());
      CHECK(first.actions.size() == 4);
    }
  }
  SECTION(
      "a child that needs a chain of its own is asked around: a way through what the solution "
      "takes anyway wins") {
    // R1 reaches target O1 through O2 and O3. O3's fewest obstacles are O4,
    // which needs O5, which needs O6: six actions. Around O4, O3 has a way
    // as short through O2, which O1 needs anyway: three.
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2, 3});
    planner.free(0, 2);
    planner.blocked(0, 3, {4});
    planner.otherwise(0, 3, {2});
    planner.blocked(0, 4, {5});
    planner.blocked(0, 5, {6});
    planner.free(0, 6);
    const TaskPlan plan = planTasks(query({1}), planner, 2, Termination());
    REQUIRE(plan.solved());
    CHECK(plan.actions.size() == 3);
    // O1 around O3 (no way), then O3 around O4.
    CHECK(planner.forbidden_calls == 2);
    const TaskNode& o3 = node(plan, 3);
    REQUIRE(o3.ways[0].size() == 2);
    CHECK(names(o3.ways[0][1].obstacles) == std::vector<int>{2});
    CHECK(o3.chosen_way[0] == 1);
    checkSequenceConsistent(plan, distributeTasks(plan, 2));

    SECTION("the paper's mode keeps the chain") {
      TaskQuery paper = query({1});
      paper.alternatives = false;
      const TaskPlan chained = planTasks(paper, planner, 2, Termination());
      REQUIRE(chained.solved());
      CHECK(chained.actions.size() == 6);
    }
  }
  SECTION("grasps the cell could not use are excluded from that arm's questions") {
    ScriptedPlanner planner;
    planner.free(0, 1);
    TaskQuery q = query({1});
    q.excluded_grasps[{0, 0}] = {1, 3};
    const TaskPlan plan = planTasks(q, planner, 2, Termination());
    REQUIRE(plan.solved());
    bool asked_r1 = false;
    for (const MotionRequest& request : planner.asked) {
      if (request.robot != 0) {
        CHECK(request.excluded_grasps.empty());
        continue;
      }
      asked_r1 = true;
      CHECK(request.excluded_grasps == std::vector<int>{1, 3});
      CHECK(request.graspExcluded(3));
      CHECK_FALSE(request.graspExcluded(2));
    }
    CHECK(asked_r1);
  }
  SECTION("a touch the checker saw counts as an obstacle, even where a question forbids it") {
    // R1's way to O1 through O3 touched O2 as well: O2 must go first. The
    // planner's own checks never saw the touch, so a question with O2
    // forbidden would claim a way around it on the same path: none is taken.
    ScriptedPlanner planner;
    planner.blocked(0, 1, {3});
    TaskQuery q = query({1});
    q.known_contacts[{0, 0}] = ObjectSet(16);
    q.known_contacts[{0, 0}].insert(1);
    for (int o : {2, 3}) planner.free(0, o);
    const TaskPlan plan = planTasks(q, planner, 2, Termination());
    REQUIRE(plan.solved());
    REQUIRE(node(plan, 1).ways[0].size() == 1);
    CHECK(names(node(plan, 1).ways[0][0].obstacles) == std::vector<int>{2, 3});
    CHECK(plan.actions.size() == 3);
  }
  SECTION("an object met again below an arm that holds a target by then is not free") {
    // R2 reaches target O1 through O3 and O4. O3 needs target O2 taken
    // first, which only R1 can take; O4 only R1 can remove, and only after
    // O3. Counting O3 free the second time would have R1 remove O4 while
    // it holds O2.
    ScriptedPlanner planner;
    planner.blocked(1, 1, {3, 4});
    planner.blocked(1, 3, {2});
    planner.blocked(0, 4, {3});
    planner.free(0, 2);
    const TaskPlan plan = planTasks(query({1, 2}), planner, 2, Termination());
    CHECK_FALSE(plan.targets[0].solved);
    CHECK(plan.targets[1].solved);
  }
  SECTION("a target behind an object no arm can take: blocked_by_unremovable, naming it") {
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2, 3});  // R1 to O1 through O2 and O3; R2 reaches neither O1 nor O2
    planner.free(0, 3);
    const TaskPlan plan = planTasks(query({1}), planner, 2, Termination());
    CHECK_FALSE(plan.solved());
    CHECK(plan.targets[0].reason == TargetFailure::kBlockedByUnremovable);
    CHECK(names(plan.targets[0].blocking) == std::vector<int>{2});
  }
  SECTION("an unreachable obstacle takes its parent's branch with it") {
    ScriptedPlanner planner;
    planner.blocked(0, 1, {2});
    planner.blocked(1, 1, {3});
    planner.free(1, 3);
    const TaskPlan plan = planTasks(query({1}), planner, 2, Termination());
    REQUIRE(plan.solved());
    CHECK(node(plan, 1).state[0] == ArmState::kUnreachable);
    CHECK(node(plan, 1).reason[0] == UnreachableReason::kChildUnreachable);
  }
}

}  // namespace
}  // namespace reachgraph
