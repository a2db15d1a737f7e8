#include "planning/task/task_distribution.h"

#include <algorithm>
#include <map>
#include <queue>
#include <unordered_map>

namespace reachgraph {

namespace {

// Which actions each action's removal makes possible, transitively: the
// paper prefers the removal that unlocks the most nodes.
std::vector<int> unlockCounts(const TaskPlan& plan) {
  const int n = static_cast<int>(plan.actions.size());
  std::map<int, int> action_of_object;
  for (int i = 0; i < n; ++i) action_of_object[plan.actions[i].object] = i;
  std::vector<std::vector<int>> unlocks(n);
  for (int j = 0; j < n; ++j) {
    for (int object : plan.actions[j].after[plan.actions[j].robot]) {
      auto found = action_of_object.find(object);
      if (found != action_of_object.end()) unlocks[found->second].push_back(j);
    }
  }
  std::vector<int> counts(n, 0);
  for (int i = 0; i < n; ++i) {
    std::vector<char> seen(n, 0);
    std::vector<int> pending = unlocks[i];
    while (!pending.empty()) {
      const int j = pending.back();
      pending.pop_back();
      if (seen[j]) continue;
      seen[j] = 1;
      ++counts[i];
      pending.insert(pending.end(), unlocks[j].begin(), unlocks[j].end());
    }
  }
  return counts;
}

bool capable(const TaskAction& action, int robot) {
  return std::find(action.capable.begin(), action.capable.end(), robot) != action.capable.end();
}

// Ready for `robot` when every object its path needs gone is gone.
bool ready(const TaskAction& action, int robot, const std::vector<char>& removed_object,
           const std::map<int, int>& action_of_object) {
  for (int object : action.after[robot]) {
    auto found = action_of_object.find(object);
    if (found == action_of_object.end() || !removed_object[found->second]) return false;
  }
  return true;
}

}  // namespace

TaskSequence greedyDistribution(const TaskPlan& plan, int robots) {
  const int n = static_cast<int>(plan.actions.size());
  std::map<int, int> action_of_object;
  for (int i = 0; i < n; ++i) action_of_object[plan.actions[i].object] = i;
  const std::vector<int> unlocks = unlockCounts(plan);
  TaskSequence sequence;
  sequence.scheduler = "greedy";
  sequence.robot_of_action.assign(n, -1);
  std::vector<char> done(n, 0);
  std::vector<char> holding(robots, 0);
  int remaining = n;
  while (remaining > 0) {
    TaskStep step;
    step.action.assign(robots, -1);
    const std::vector<char> done_before = done;
    int removals_left = 0;
    for (int i = 0; i < n; ++i)
      removals_left += (!done[i] && !plan.actions[i].grasp_target) ? 1 : 0;
    // Targets that stand in the way of an action still to do, per arm whose
    // way they block: taken first, by another arm.
    std::vector<std::vector<char>> in_the_way(robots, std::vector<char>(n, 0));
    for (int j = 0; j < n; ++j) {
      if (done[j]) continue;
      for (int r = 0; r < robots; ++r)
        for (int object : plan.actions[j].after[r]) {
          const auto found = action_of_object.find(object);
          if (found != action_of_object.end() && plan.actions[found->second].grasp_target)
            in_the_way[r][found->second] = 1;
        }
    }
    auto inAnotherArmsWay = [&](int action, int robot) {
      for (int r = 0; r < robots; ++r)
        if (r != robot && in_the_way[r][action]) return true;
      return false;
    };
    for (int r = 0; r < robots; ++r) {
      if (holding[r]) continue;
      int best = -1;
      for (int i = 0; i < n; ++i) {
        const TaskAction& action = plan.actions[i];
        if (done[i] || !capable(action, r) || !ready(action, r, done_before, action_of_object))
          continue;
        // A grasp ends the arm's work: never of a target in this arm's own
        // way, and only once no removal is left to do unless the target is
        // in another arm's way.
        if (action.grasp_target && in_the_way[r][i]) continue;
        if (action.grasp_target && removals_left > 0 && !inAnotherArmsWay(i, r)) continue;
        auto better = [&](int a, int b) {
          const bool a_own = plan.actions[a].robot == r, b_own = plan.actions[b].robot == r;
          if (a_own != b_own) return a_own;
          if (unlocks[a] != unlocks[b]) return unlocks[a] > unlocks[b];
          return a < b;
        };
        if (best < 0 || better(i, best)) best = i;
      }
      if (best < 0) continue;
      step.action[r] = best;
      done[best] = 1;
      sequence.robot_of_action[best] = r;
      if (plan.actions[best].grasp_target)
        holding[r] = 1;
      else
        --removals_left;
      --remaining;
    }
    if (std::all_of(step.action.begin(), step.action.end(), [](int a) { return a < 0; }))
      break;  // stuck
    sequence.steps.push_back(step);
  }
  sequence.complete = remaining == 0;
  return sequence;
}

std::optional<TaskSequence> exactDistribution(const TaskPlan& plan, int robots,
                                              const DistributionOptions& options) {
  const int n = static_cast<int>(plan.actions.size());
  if (n > options.exact_max_actions || n > 30 || robots > 4) return std::nullopt;
  std::map<int, int> action_of_object;
  for (int i = 0; i < n; ++i) action_of_object[plan.actions[i].object] = i;
  // State: which actions are done and which arms hold their target.
  using State = std::uint64_t;
  auto key = [&](std::uint32_t done, std::uint32_t holding) {
    return (State(holding) << 32) | done;
  };
  struct Visit {
    State parent;
    std::vector<int> step;  // action per robot
  };
  std::unordered_map<State, Visit> visited;
  const State start = key(0, 0);
  const std::uint32_t all = n == 32 ? 0xffffffffu : ((1u << n) - 1u);
  visited[start] = Visit{start, {}};
  std::queue<State> frontier;
  frontier.push(start);
  State goal = start;
  bool found = n == 0;
  while (!frontier.empty() && !found) {
    const State current = frontier.front();
    frontier.pop();
    const std::uint32_t done = static_cast<std::uint32_t>(current);
    const std::uint32_t holding = static_cast<std::uint32_t>(current >> 32);
    std::vector<char> removed(n, 0);
    for (int i = 0; i < n; ++i) removed[i] = (done >> i) & 1u;
    // Every choice of one ready action (or none) per free arm.
    std::vector<std::vector<int>> options_per_robot(robots);
    for (int r = 0; r < robots; ++r) {
      options_per_robot[r].push_back(-1);
      if ((holding >> r) & 1u) continue;
      for (int i = 0; i < n; ++i) {
        if (removed[i] || !capable(plan.actions[i], r) ||
            !ready(plan.actions[i], r, removed, action_of_object))
          continue;
        options_per_robot[r].push_back(i);
      }
    }
    std::vector<int> pick(robots, 0);
    while (true) {
      std::vector<int> step(robots);
      bool any = false, clash = false;
      std::uint32_t next_done = done, next_holding = holding;
      for (int r = 0; r < robots && !clash; ++r) {
        step[r] = options_per_robot[r][pick[r]];
        if (step[r] < 0) continue;
        if ((next_done >> step[r]) & 1u) clash = true;  // two arms, one action
        any = true;
        next_done |= 1u << step[r];
        if (plan.actions[step[r]].grasp_target) next_holding |= 1u << r;
      }
      if (any && !clash) {
        const State next = key(next_done, next_holding);
        if (!visited.count(next)) {
          visited[next] = Visit{current, step};
          if (static_cast<long>(visited.size()) > options.exact_max_states) return std::nullopt;
          if (next_done == all) {
            goal = next;
            found = true;
            break;
          }
          frontier.push(next);
        }
      }
      int r = robots - 1;
      while (r >= 0 && ++pick[r] == static_cast<int>(options_per_robot[r].size())) pick[r--] = 0;
      if (r < 0) break;
    }
  }
  if (!found) return std::nullopt;
  TaskSequence sequence;
  sequence.scheduler = "exact";
  sequence.optimal = true;
  sequence.robot_of_action.assign(n, -1);
  for (State s = goal; s != start; s = visited.at(s).parent) {
    TaskStep step;
    step.action = visited.at(s).step;
    sequence.steps.push_back(step);
  }
  std::reverse(sequence.steps.begin(), sequence.steps.end());
  for (const TaskStep& step : sequence.steps)
    for (int r = 0; r < robots; ++r)
      if (step.action[r] >= 0) sequence.robot_of_action[step.action[r]] = r;
  return sequence;
}

TaskSequence compactSequence(const TaskPlan& plan, TaskSequence sequence) {
  const int n = static_cast<int>(plan.actions.size());
  std::map<int, int> action_of_object;
  for (int i = 0; i < n; ++i) action_of_object[plan.actions[i].object] = i;
  std::vector<TaskStep>& steps = sequence.steps;
  const int robots = steps.empty() ? 0 : static_cast<int>(steps.front().action.size());
  for (std::size_t s = 1; s < steps.size(); ++s) {
    for (int r = 0; r < robots; ++r) {
      const int a = steps[s].action[r];
      if (a < 0) continue;
      // The earliest step from which the arm is idle until now, and by
      // which everything the action needs gone is gone.
      std::size_t target = s;
      while (target > 0 && steps[target - 1].action[r] < 0) {
        std::vector<char> done(n, 0);
        for (std::size_t k = 0; k + 1 < target; ++k)
          for (int b : steps[k].action)
            if (b >= 0) done[b] = 1;
        if (!ready(plan.actions[a], r, done, action_of_object)) break;
        --target;
      }
      if (target == s) continue;
      steps[target].action[r] = a;
      steps[s].action[r] = -1;
    }
  }
  steps.erase(std::remove_if(steps.begin(), steps.end(),
                             [](const TaskStep& step) {
                               return std::all_of(step.action.begin(), step.action.end(),
                                                  [](int a) { return a < 0; });
                             }),
              steps.end());
  return sequence;
}

TaskSequence distributeTasks(const TaskPlan& plan, int robots, const DistributionOptions& options) {
  auto exact = exactDistribution(plan, robots, options);
  TaskSequence sequence = exact ? std::move(*exact) : greedyDistribution(plan, robots);
  return options.compact ? compactSequence(plan, std::move(sequence)) : sequence;
}

}  // namespace reachgraph
