#include "planning/task/task_graph.h"

namespace reachgraph {

const char* armStateName(ArmState state) {
  switch (state) {
    case ArmState::kUnexplored:
      return "unexplored";
    case ArmState::kUnreachable:
      return "unreachable";
    case ArmState::kFree:
      return "free";
    case ArmState::kBlocked:
      return "blocked";
  }
  return "unexplored";
}

const std::vector<int>& TaskNode::obstacles(int robot) const {
  static const std::vector<int> kNone;
  const std::vector<TaskWay>& arm = ways[robot];
  if (arm.empty()) return kNone;
  const int way = chosen_way[robot];
  return arm[way >= 0 ? way : 0].obstacles;
}

int TaskGraph::addNode(int object, bool target, int root, int root_cost) {
  const int existing = nodeOf(object);
  if (existing >= 0) return existing;
  TaskNode node;
  node.object = object;
  node.target = target;
  node.root = root;
  node.root_cost = root_cost;
  node.state.assign(robots_, ArmState::kUnexplored);
  node.reason.assign(robots_, UnreachableReason::kNone);
  node.ways.assign(robots_, {});
  node.chosen_way.assign(robots_, -1);
  nodes_.push_back(std::move(node));
  const int index = static_cast<int>(nodes_.size()) - 1;
  node_of_[object] = index;
  return index;
}

bool TaskGraph::isAncestor(int ancestor, int node) const {
  std::vector<int> pending = {node};
  std::vector<char> seen(nodes_.size(), 0);
  while (!pending.empty()) {
    const int current = pending.back();
    pending.pop_back();
    if (current == ancestor) return true;
    if (seen[current]) continue;
    seen[current] = 1;
    for (int parent : nodes_[current].parents) pending.push_back(parent);
  }
  return false;
}

}  // namespace reachgraph
