#include "planning/task/task_distribution.h"

#include <cstdio>
#include <functional>
#include <random>
#include <set>

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

// A random consistent instance: removals whose per-arm prerequisites are
// earlier removals, each capable for one or both arms, then one or two
// target grasps needing some removals.
TaskPlan randomPlan(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> count(2, 7), coin(0, 1), three(0, 2);
  TaskPlan plan;
  const int removals = count(rng);
  const int targets = 1 + coin(rng);
  for (int i = 0; i < removals + targets; ++i) {
    TaskAction action;
    action.object = i;
    action.grasp_target = i >= removals;
    action.after.assign(2, {});
    const int which = three(rng);  // 0: R1, 1: R2, 2: both
    for (int r = 0; r < 2; ++r) {
      if (which != 2 && which != r) continue;
      action.capable.push_back(r);
      for (int j = 0; j < std::min(i, removals); ++j)
        if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) action.after[r].push_back(j);
    }
    action.robot = action.capable.front();
    plan.actions.push_back(action);
  }
  // Two targets for one arm cannot both end in its hand.
  if (targets == 2) {
    plan.actions[removals].capable = {0};
    plan.actions[removals + 1].capable = {1};
    plan.actions[removals].robot = 0;
    plan.actions[removals + 1].robot = 1;
  }
  return plan;
}

// Brute force, written apart from the scheduler: depth-first over steps with
// an increasing step limit; a step gives each arm any ready action or none.
int bruteForceSteps(const TaskPlan& plan) {
  const int n = static_cast<int>(plan.actions.size());
  std::function<bool(std::vector<char>&, std::vector<char>&, int)> solve =
      [&](std::vector<char>& done, std::vector<char>& holding, int left) {
        if (std::all_of(done.begin(), done.end(), [](char d) { return d != 0; })) return true;
        if (left == 0) return false;
        auto ready = [&](int a, int r) {
          const TaskAction& action = plan.actions[a];
          if (done[a] || holding[r]) return false;
          if (std::find(action.capable.begin(), action.capable.end(), r) == action.capable.end())
            return false;
          for (int o : action.after[r])
            if (!done[o]) return false;
          return true;
        };
        for (int a0 = -1; a0 < n; ++a0) {
          if (a0 >= 0 && !ready(a0, 0)) continue;
          for (int a1 = -1; a1 < n; ++a1) {
            if ((a1 >= 0 && !ready(a1, 1)) || (a0 < 0 && a1 < 0) || (a0 >= 0 && a0 == a1)) continue;
            std::vector<char> next_done = done, next_holding = holding;
            if (a0 >= 0) next_done[a0] = 1, next_holding[0] = plan.actions[a0].grasp_target ? 1 : 0;
            if (a1 >= 0) next_done[a1] = 1, next_holding[1] = plan.actions[a1].grasp_target ? 1 : 0;
            next_holding[0] = next_holding[0] || holding[0];
            next_holding[1] = next_holding[1] || holding[1];
            if (solve(next_done, next_holding, left - 1)) return true;
          }
        }
        return false;
      };
  for (int limit = 1; limit <= n; ++limit) {
    std::vector<char> done(n, 0), holding(2, 0);
    if (solve(done, holding, limit)) return limit;
  }
  return -1;
}

TEST_CASE("the exact scheduler against brute force and the paper's greedy", "[task]") {
  std::mt19937_64 rng(2024);
  int instances = 0, solvable = 0, strictly_better = 0;
  for (int i = 0; i < 300; ++i) {
    const TaskPlan plan = randomPlan(rng);
    ++instances;
    const int brute = bruteForceSteps(plan);
    const auto exact = exactDistribution(plan, 2);
    if (brute < 0) {
      CHECK_FALSE(exact.has_value());
      continue;
    }
    ++solvable;
    REQUIRE(exact.has_value());
    CHECK(static_cast<int>(exact->steps.size()) == brute);
    const TaskSequence greedy = greedyDistribution(plan, 2);
    std::size_t greedy_taken = 0;
    for (const TaskStep& step : greedy.steps)
      for (int a : step.action) greedy_taken += a >= 0 ? 1 : 0;
    // A greedy that gets stuck took fewer actions: count it as worse.
    const bool greedy_complete = greedy_taken == plan.actions.size();
    CHECK((!greedy_complete || exact->steps.size() <= greedy.steps.size()));
    if (!greedy_complete || exact->steps.size() < greedy.steps.size()) ++strictly_better;
  }
  std::printf(
      "exact scheduler: %d of %d solvable random instances strictly fewer steps than the greedy\n",
      strictly_better, solvable);
  CHECK(solvable > 100);
  (void)instances;
}

TEST_CASE("over the exact budget the greedy runs and says so", "[task]") {
  TaskPlan plan;
  for (int i = 0; i < 20; ++i) {
    TaskAction action;
    action.object = i;
    action.capable = {0, 1};
    action.after.assign(2, {});
    plan.actions.push_back(action);
  }
  const TaskSequence sequence = distributeTasks(plan, 2);
  CHECK(sequence.scheduler == "greedy");
  CHECK_FALSE(sequence.optimal);
  CHECK(sequence.steps.size() == 10);
  CHECK(sequence.complete);
}

TEST_CASE("compacting: an arm that waited takes its grasp beside the other arm's removal",
          "[task]") {
  // R2 must remove X before grasping G2; R1's grasp of G1 needs nothing.
  TaskPlan plan;
  auto action = [&](int object, bool grasp, int robot, std::vector<int> after) {
    TaskAction a;
    a.object = object;
    a.grasp_target = grasp;
    a.robot = robot;
    a.capable.push_back(robot);
    a.after.assign(2, {});
    a.after[robot] = std::move(after);
    plan.actions.push_back(a);
  };
  action(0, false, 1, {});  // X
  action(1, true, 0, {});   // G1
  action(2, true, 1, {0});  // G2 after X
  auto step = [](int r1, int r2) {
    TaskStep out;
    out.action.push_back(r1);
    out.action.push_back(r2);
    return out;
  };
  TaskSequence late;
  late.steps.push_back(step(-1, 0));
  late.steps.push_back(step(1, 2));
  const TaskSequence compact = compactSequence(plan, late);
  REQUIRE(compact.steps.size() == 2);
  CHECK(compact.steps[0].action == std::vector<int>{1, 0});
  CHECK(compact.steps[1].action == std::vector<int>{-1, 2});
  // A removal whose way is not clear yet stays where it is, and so does
  // everything after it on its arm; an emptied step goes.
  TaskSequence spread;
  for (const TaskStep& s : {step(-1, 0), step(-1, -1), step(-1, 2)}) spread.steps.push_back(s);
  const TaskSequence tight = compactSequence(plan, spread);
  REQUIRE(tight.steps.size() == 2);
  CHECK(tight.steps[1].action == std::vector<int>{-1, 2});
  DistributionOptions plain;
  plain.compact = false;
  CHECK(distributeTasks(plan, 2, plain).steps.size() == 2);
  CHECK(distributeTasks(plan, 2).steps[0].action[0] == 1);
}

TEST_CASE("two targets only one arm can reach: no schedule holds both, and the sequence says so",
          "[task]") {
  TaskPlan plan;
  for (int i = 0; i < 2; ++i) {
    TaskAction action;
    action.object = i;
    action.grasp_target = true;
    action.robot = 1;
    action.capable = {1};
    action.after.assign(2, {});
    plan.actions.push_back(action);
  }
  CHECK_FALSE(exactDistribution(plan, 2));
  const TaskSequence sequence = distributeTasks(plan, 2);
  CHECK_FALSE(sequence.complete);
  CHECK(sequence.steps.size() == 1);
}

}  // namespace
}  // namespace reachgraph
