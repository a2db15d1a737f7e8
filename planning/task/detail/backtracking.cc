#include "planning/task/detail/backtracking.h"

#include <algorithm>

namespace reachgraph::detail {

bool nullForEveryArm(const TaskNode& node) {
  return std::all_of(node.state.begin(), node.state.end(),
                     [](ArmState s) { return s == ArmState::kUnreachable; });
}

bool isUnexplored(const TaskNode& node) {
  return std::all_of(node.state.begin(), node.state.end(),
                     [](ArmState s) { return s == ArmState::kUnexplored; });
}

int Backtracking::cost(int node, std::vector<char>* on_branch, unsigned busy, int bound) {
  if ((*on_branch)[node]) return kUnsolvable;
  const TaskNode& n = graph_.nodes()[node];
  if (const auto done = done_.find(node); done != done_.end())
    return n.target && ((busy >> done->second) & 1u) ? kUnsolvable : 0;
  // A target is held by the arm that takes it: one with no work above.
  const unsigned arms = (1u << graph_.robotCount()) - 1u;
  const unsigned allowed = allowed_robot_[node] >= 0 ? 1u << allowed_robot_[node] : arms;
  if (options_.share_nodes && choice_[node].robot != WayChoice::kNone) {
    // Met again: free, unless an arm with work above it here holds a
    // target by then (the node's own, or one taken first below it).
    if (choice_[node].robot == WayChoice::kUnexplored)
      return n.target && (allowed & ~busy) == 0 ? kUnsolvable : 0;
    return (choice_[node].holders & busy) != 0 ? kUnsolvable : 0;
  }
  if (bound <= 1) return kUnsolvable;  // every node costs an action
  if (options_.unexplored_free && isUnexplored(n)) {
    if (n.target && (allowed & ~busy) == 0) return kUnsolvable;
    choose(node, WayChoice{WayChoice::kUnexplored, -1});
    return 1;
  }
  (*on_branch)[node] = 1;
  int best = bound;
  // The choices below belong to the way that wins here: each way's
  // evaluation starts from the same choices, the winner's are kept.
  const std::size_t mark = trail_.size();
  std::vector<std::pair<int, WayChoice>> best_choices;
  bool found = false;
  for (int r = 0; r < graph_.robotCount() && best > 1; ++r) {
    if (allowed_robot_[node] >= 0 && allowed_robot_[node] != r) continue;
    if (n.target && ((busy >> r) & 1u)) continue;
    if (n.state[r] != ArmState::kFree && n.state[r] != ArmState::kBlocked) continue;
    const std::vector<TaskWay>& ways = n.ways[r];
    for (std::size_t w = 0; w < ways.size() && best > 1; ++w) {
      if (n.state[r] == ArmState::kFree && !ways[w].obstacles.empty()) continue;
      int total = 1;
      unsigned holders = n.target ? 1u << r : 0u;
      for (int object : ways[w].obstacles) {
        const int child = graph_.nodeOf(object);
        // A target in the way cannot be thrown out, but taken first by an
        // arm with no work above it: its own grasp clears the way.
        const int child_cost =
            child < 0 ? kUnsolvable : cost(child, on_branch, busy | (1u << r), best - total);
        if (child_cost >= best - total) {
          total = kUnsolvable;
          break;
        }
        total += child_cost;
        holders |= holdersOf(child);
      }
      if (total < best) {
        best = total;
        found = true;
        choose(node, WayChoice{r, static_cast<int>(w), holders});
        best_choices.clear();
        for (std::size_t i = mark; i < trail_.size(); ++i)
          best_choices.emplace_back(trail_[i].first, choice_[trail_[i].first]);
      }
      undo(mark);
    }
  }
  for (const auto& [chosen, choice] : best_choices) choose(chosen, choice);
  (*on_branch)[node] = 0;
  return found ? best : kUnsolvable;
}

std::vector<int> Backtracking::unexplored(int node) {
  std::vector<int> out;
  std::set<int> seen;
  std::vector<int> pending = {node};
  while (!pending.empty()) {
    const int current = pending.back();
    pending.pop_back();
    if (!seen.insert(current).second || done_.count(current)) continue;
    const WayChoice choice = choice_.at(current);
    if (choice.robot == WayChoice::kUnexplored) {
      out.push_back(current);
      continue;
    }
    for (int object : graph_.nodes()[current].ways[choice.robot][choice.way].obstacles)
      pending.push_back(graph_.nodeOf(object));
  }
  return out;
}

void Backtracking::collect(int node, std::set<int>* seen,
                           std::vector<std::pair<int, WayChoice>>* out) {
  if (seen->count(node) || done_.count(node)) return;
  seen->insert(node);
  const WayChoice choice = choice_.at(node);
  const TaskNode& n = graph_.nodes()[node];
  for (int object : n.ways[choice.robot][choice.way].obstacles)
    collect(graph_.nodeOf(object), seen, out);
  out->emplace_back(node, choice);
}

unsigned Backtracking::holdersOf(int node) const {
  if (const auto done = done_.find(node); done != done_.end())
    return graph_.nodes()[node].target ? 1u << done->second : 0u;
  return choice_[node].robot >= 0 ? choice_[node].holders : 0u;
}

void Backtracking::choose(int node, WayChoice choice) {
  trail_.emplace_back(node, choice_[node]);
  choice_[node] = choice;
}

void Backtracking::undo(std::size_t mark) {
  for (; trail_.size() > mark; trail_.pop_back())
    choice_[trail_.back().first] = trail_.back().second;
}

}  // namespace reachgraph::detail
