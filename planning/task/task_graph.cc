#include "planning/task/task_graph.h"

namespace reachgraph {

const char* armStateName(ArmState state) {
  switch (state) {
    case ArmState::kUnexplored: return "unexplored";
    case ArmState::kUnreachable: return "unreachable";
    case ArmState::kFree: return "free";
    case ArmState::kBlocked: return "blocked";
  }
  return "unexplored";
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
  node.obstacles.assign(robots_, {});
  node.motion.assign(robots_, MotionResult{});
  nodes_.push_back(std::move(node));
  return static_cast<int>(nodes_.size()) - 1;
}

int TaskGraph::nodeOf(int object) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].object == object) return static_cast<int>(i);
  return -1;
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
