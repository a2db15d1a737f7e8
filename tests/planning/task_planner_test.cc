#include "planning/task/task_planner.h"

#include "planning/task/task_distribution.h"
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

TEST_CASE("paper experiment 1: the graph of Fig. 2(b) and a sequence as Fig. 4(a)", "[task]") {
  ScriptedPlanner planner;
  planner.blocked(0, 1, {2, 6, 7});  // R1 to O1: O2, O6, O7
  planner.blocked(1, 1, {4, 5});     // R2 to O1: O4, O5
  planner.free(1, 4);                // O4, O5: free for R2, out of R1's reach
  planner.free(1, 5);
  planner.blocked(0, 2, {3, 7});  // R1 to O2: O3, O7
  planner.blocked(1, 2, {1});     // R2 to O2: O1 -- the O1-O2 loop
  planner.blocked(0, 3, {7});     // R1 to O3: O7
  planner.blocked(1, 3, {2});     // R2 to O3: a loop again (O2 is above O3)
  planner.free(1, 7);             // O7: free for R2 ...
  planner.free(0, 7);             // ... and, as Fig. 4(b) shows R1 taking it, for R1
  const TaskPlan plan = planTasks(query({1, 2}), planner, 2, Termination());
  REQUIRE(plan.solved());
  // Fig. 2(b): O1 blocked for both; O4, O5 free for R2 only; O2's R2 state
  // null through the loop; O3 blocked for R1 by O7, null for R2 (loop).
  CHECK(node(plan, 1).state == std::vector<ArmState>{ArmState::kBlocked, ArmState::kBlocked});
  CHECK(node(plan, 4).state == std::vector<ArmState>{ArmState::kUnreachable, ArmState::kFree});
  CHECK(node(plan, 5).state == std::vector<ArmState>{ArmState::kUnreachable, ArmState::kFree});
  CHECK(node(plan, 2).state[1] == ArmState::kUnreachable);
  CHECK(node(plan, 2).reason[1] == UnreachableReason::kLoop);
  CHECK(node(plan, 3).state == std::vector<ArmState>{ArmState::kBlocked, ArmState::kUnreachable});
  CHECK(node(plan, 3).reason[1] == UnreachableReason::kLoop);
  CHECK(names(node(plan, 1).obstacles(0)) == std::vector<int>{2, 6, 7});
  // O6 sits in R1's branch of O1, which was never needed: left unexplored.
  CHECK(node(plan, 6).state == std::vector<ArmState>{ArmState::kUnexplored, ArmState::kUnexplored});
  // AND arcs from O1 (three for R1, two for R2), O2's pair for R1 too.
  int and_arcs = 0;
  for (const TaskArc& arc : plan.graph.arcs()) and_arcs += arc.is_and ? 1 : 0;
  CHECK(and_arcs == 7);

  const TaskSequence sequence = distributeTasks(plan, 2);
  checkSequenceConsistent(plan, sequence);
  CHECK(sequence.scheduler == "exact");
  CHECK(sequence.optimal);
  // Fig. 4: R2 removes O4 and O5 and grasps O1; R1 takes O7 and O3 and grasps O2.
  const auto arms = assignment(plan, sequence);
  CHECK(arms.at(4) == 1);
  CHECK(arms.at(5) == 1);
  CHECK(arms.at(1) == 1);
  CHECK(arms.at(3) == 0);
  CHECK(arms.at(2) == 0);
  // Our reading of Fig. 4(a): step 1 <O7, O4>, step 2 <O3, O5>, then the
  // grasps; the caption has R2 "waiting to grasp O1" while R1 grasps O2, which
  // the exact scheduler does in the same third step.
  CHECK(sequence.steps.size() == 3);
  CHECK(plan.actions[sequence.steps[0].action[0]].object + 1 == 7);
  CHECK(plan.actions[sequence.steps[0].action[1]].object + 1 == 4);
}

TEST_CASE("paper experiment 2: the graph of Fig. 3(b) and a sequence as Fig. 5(a)", "[task]") {
  ScriptedPlanner planner;
  planner.blocked(0, 1, {2, 6});  // R1 to O1: O2, O6
  planner.blocked(1, 1, {4});     // R2 to O1: O4
  planner.free(1, 4);             // O4 free for R2
  planner.blocked(0, 2, {6});     // R1 to O2: O6
  planner.free(0, 6);             // O6 free for R1 ...
  planner.blocked(1, 6, {2});     // ... and for R2 blocked by O2: the O2-O6 loop
  const TaskPlan plan = planTasks(query({1, 2}), planner, 2, Termination());
  REQUIRE(plan.solved());
  CHECK(node(plan, 4).state[1] == ArmState::kFree);
  CHECK(node(plan, 6).state == std::vector<ArmState>{ArmState::kFree, ArmState::kUnreachable});
  CHECK(node(plan, 6).reason[1] == UnreachableReason::kLoop);
  const TaskSequence sequence = distributeTasks(plan, 2);
  checkSequenceConsistent(plan, sequence);
  const auto arms = assignment(plan, sequence);
  // Fig. 5: R1 removes O6 while R2 removes O4; R2 then takes O1, R1 O2.
  CHECK(arms.at(6) == 0);
  CHECK(arms.at(4) == 1);
  CHECK(arms.at(1) == 1);
  CHECK(arms.at(2) == 0);
  CHECK(plan.actions[sequence.steps[0].action[0]].object + 1 == 6);
  CHECK(plan.actions[sequence.steps[0].action[1]].object + 1 == 4);
  // The caption shows three steps (R1 waiting while R2 moves O1); both
  // grasps fit the second step, so the exact schedule has two.
  CHECK(sequence.steps.size() == 2);
}

TEST_CASE("Section IV.B's example (Fig. 1): O4 serves both targets, removed once", "[task]") {
  ScriptedPlanner planner;
  planner.blocked(0, 1, {4});     // R1 to O1: O4
  planner.blocked(1, 1, {5, 7});  // R2 to O1: O5, O7
  planner.free(0, 4);
  planner.free(1, 4);
  planner.blocked(0, 2, {6});  // R1 to O2: O6
  planner.blocked(1, 2, {4});  // R2 to O2: O4, already in G with a free path
  const TaskPlan plan = planTasks(query({1, 2}), planner, 2, Termination());
  REQUIRE(plan.solved());
  int removals_of_o4 = 0;
  for (const TaskAction& action : plan.actions) removals_of_o4 += action.object == 3 ? 1 : 0;
  CHECK(removals_of_o4 == 1);
  CHECK(node(plan, 4).parents.size() == 2);
  const TaskSequence sequence = distributeTasks(plan, 2);
  checkSequenceConsistent(plan, sequence);
  const auto arms = assignment(plan, sequence);
  CHECK(arms.at(1) == 0);  // Fig. 1(c): R1 grasps O1, R2 grasps O2, after O4 goes
  CHECK(arms.at(2) == 1);
  CHECK(sequence.steps.size() == 2);
}

}  // namespace
}  // namespace reachgraph
