#include "planning/motion/detail/search_graph.h"

#include <limits>

namespace reachgraph::detail {

int SearchGraph::addTerminal(int from, const Eigen::VectorXd& q_grasp, Approach approach) {
  const int terminal = addVertex(q_grasp, /*proven_valid=*/true);
  const int id = newLocalEdgeId();
  approaches_[id] = std::move(approach);
  local_is_approach_[id - kFirstLocalEdge] = 1;
  terminal_edges_.push_back({from, terminal, id});
  const int local = terminal - roadmap_.vertexCount();
  if (static_cast<int>(terminal_edge_of_.size()) <= local) terminal_edge_of_.resize(local + 1);
  terminal_edge_of_[local] = terminal_edges_.size() - 1;
  addLocalEdge(from, terminal, id, (vertex(from) - q_grasp).norm(), /*both_ways=*/false);
  return terminal;
}

void SearchGraph::link(int a, int b) {
  addLocalEdge(a, b, newLocalEdgeId(), (vertex(a) - vertex(b)).norm(), true);
}

void SearchGraph::linkTo(int local, const std::vector<int>& vertices) {
  for (int v : vertices) link(local, v);
}

const std::optional<ObjectSet>& SearchGraph::vertexLabel(int v) {
  if (static_cast<int>(vertex_labels_.size()) < vertexCount()) {
    vertex_labels_.resize(vertexCount());
    vertex_known_.resize(vertexCount(), 0);
  }
  if (!vertex_known_[v]) {
    vertex_labels_[v] = labelFor(vertexContact(v), query_, isTerminal(v));
    vertex_known_[v] = 1;
  }
  return vertex_labels_[v];
}

const EdgeLabel& SearchGraph::edgeLabel(int id, int from, int to) {
  EdgeLabel* slot;
  if (id < roadmap_.edgeCount()) {
    slot = &edges_.label(id);
    if (edges_.state(id) != LabelState::kUnknown) return *slot;
    edges_.setState(id, LabelState::kCoarse);
    if (roadmap_.edgeState(id) == Roadmap::EdgeState::kBlocked) {
      *slot = EdgeLabel{};
      edges_.setState(id, LabelState::kFine);
      return *slot;
    }
    if (memo_->knownRoadmapEdge(id)) {
      *slot = exactLabel(id, from, to);
      edges_.setState(id, LabelState::kFine);
      return *slot;
    }
  } else {
    if (const LocalLabel* found = local_labels_.find(id)) return found->label;
    // Swept by an earlier question (Algorithm 1 asks again after each
    // removal): exact at once, no search round spent finding that out.
    if (knownLocally(id, from, to)) {
      auto& entry = local_labels_[id];
      entry = {LabelState::kFine, exactLabel(id, from, to)};
      return entry.label;
    }
    if (approachKnown(id)) {  // a goal asked before, its lift not yet
      auto& entry = local_labels_[id];
      entry = approachOnly(id, from, to);
      return entry.label;
    }
    slot = &local_labels_[id].label;
    local_labels_[id].state = LabelState::kCoarse;
  }
  const auto& a = vertexLabel(from);
  const auto& b = vertexLabel(to);
  *slot = EdgeLabel{};
  if (a && b) {
    slot->valid = true;
    slot->obstacles = *a;
    slot->obstacles |= *b;
  }
  if (id >= roadmap_.edgeCount() && slot->valid && !isApproach(id)) addPartial(id, from, to);
  return *slot;
}

bool SearchGraph::segmentWithin(int a, int b, const ObjectSet& allowed) {
  auto outside = [&](const Contact& sample) { return leaves(sample, allowed); };
  const Contact& at_a = vertexContact(a);
  const Contact& at_b = vertexContact(b);
  if (!memo_->sweepFromEnd(vertex(a), vertex(b), &at_a, &at_b, outside)) return false;
  return !outside(*memo_->knownSegment(vertex(a), vertex(b), kMotionResolution));
}

bool SearchGraph::grows(int id, int from, int to, const ObjectSet& allowed) {
  const EdgeLabel& label = edgeLabel(id, from, to);
  return !label.valid || !label.obstacles.isSubsetOf(allowed);
}

bool SearchGraph::refineWithin(int id, int from, int to, const ObjectSet& allowed) {
  if (id >= roadmap_.edgeCount() && !isApproach(id)) {
    const Contact& at_from = vertexContact(from);
    const Contact& at_to = vertexContact(to);
    auto outside = [&](const Contact& sample) { return leaves(sample, allowed); };
    if (!memo_->sweepFromEnd(vertex(from), vertex(to), &at_from, &at_to, outside)) {
      local_labels_.erase(id);  // derived anew: the ends with what the sweep saw
      changed_.push_back(id);
      return grows(id, from, to, allowed);
    }
  }
  refine(id, from, to);
  return grows(id, from, to, allowed);
}

std::vector<ObjectSet> SearchGraph::terminalBounds() {
  std::vector<ObjectSet> bounds;
  for (const TerminalEdge& edge : terminal_edges_) {
    const EdgeLabel& label = edgeLabel(edge.id, edge.from, edge.terminal);
    if (!label.valid) continue;
    bool covered = false;
    for (auto kept = bounds.begin(); kept != bounds.end() && !covered;) {
      if (kept->isSubsetOf(label.obstacles))
        covered = true;
      else if (label.obstacles.isSubsetOf(*kept))
        kept = bounds.erase(kept);
      else
        ++kept;
    }
    if (!covered) bounds.push_back(label.obstacles);
  }
  return bounds;
}

void SearchGraph::refineCheapestTerminals() {
  for (;;) {
    const TerminalEdge* cheapest = nullptr;
    int fewest = std::numeric_limits<int>::max();
    for (const TerminalEdge& edge : terminal_edges_) {
      const EdgeLabel& label = edgeLabel(edge.id, edge.from, edge.terminal);
      if (!label.valid) continue;
      const int size = label.obstacles.size();
      if (size < fewest || (size == fewest && !refined(edge.id))) fewest = size, cheapest = &edge;
    }
    if (!cheapest || refined(cheapest->id)) return;
    refineStep(cheapest->id, cheapest->from, cheapest->terminal);
  }
}

bool SearchGraph::anyTerminalCrossable() {
  for (const TerminalEdge& edge : terminal_edges_) {
    if (!edgeLabel(edge.id, edge.from, edge.terminal).valid) continue;
    while (!refined(edge.id)) refineStep(edge.id, edge.from, edge.terminal);
    if (edgeLabel(edge.id, edge.from, edge.terminal).valid) return true;
  }
  return false;
}

bool SearchGraph::knownLocally(int id, int from, int to) const {
  if (isApproach(id)) return approachKnown(id) && approaches_.at(id).lift.known();
  return memo_->knownSegment(vertex(from), vertex(to), kMotionResolution) != nullptr;
}

bool SearchGraph::approachKnown(int id) const {
  if (!isApproach(id)) return false;
  const std::vector<Eigen::VectorXd>& way = *approaches_.at(id).way;
  if (way.empty()) return false;
  for (std::size_t i = 0; i + 1 < way.size(); ++i)
    if (!memo_->knownSegment(way[i], way[i + 1], kMotionResolution)) return false;
  return true;
}

void SearchGraph::refineStep(int id, int from, int to) {
  if (!isApproach(id)) {
    refine(id, from, to);
    return;
  }
  edgeLabel(id, from, to);  // the entry exists
  changed_.push_back(id);
  auto& entry = local_labels_[id];
  if (entry.state == LabelState::kCoarse)
    entry = approachOnly(id, from, to);
  else
    entry = {LabelState::kFine, exactLabel(id, from, to)};
}

void SearchGraph::refine(int id, int from, int to) {
  const EdgeLabel before = edgeLabel(id, from, to);  // a copy: the slot is overwritten below
  EdgeLabel label = exactLabel(id, from, to);
  const bool changed =
      label.valid != before.valid || (label.valid && label.obstacles != before.obstacles);
  if (changed) changed_.push_back(id);
  if (id < roadmap_.edgeCount()) {
    edges_.label(id) = std::move(label);
    edges_.setState(id, LabelState::kFine);
    edges_.setShape(id, EdgeShape::kUnknown);
  } else {
    local_labels_[id] = {LabelState::kFine, std::move(label)};
  }
}

EdgeLabel SearchGraph::exactLabel(int id, int from, int to) {
  EdgeLabel label;
  if (id < roadmap_.edgeCount()) {
    label = fromContact(labelFor(memo_->roadmapEdge(id, from, to), query_, false));
    addDense(&label, vertex(from), vertex(to), false);
  } else if (isApproach(id)) {
    label = approachLabel(id, from, to);
    if (label.valid) {
      auto lifted = approaches_.at(id).lift.label();
      if (lifted && query_.present) *lifted &= *query_.present;
      if (lifted && !(query_.forbidden && lifted->intersects(*query_.forbidden))) {
        label.obstacles |= *lifted;
      } else {
        label.valid = false;
      }
    }
  } else {
    const Contact* known = memo_->knownSegment(vertex(from), vertex(to), kMotionResolution);
    const Contact& swept = known ? *known
                                 : memo_->segment(vertex(from), vertex(to), kMotionResolution,
                                                  &vertexContact(from), &vertexContact(to));
    label = fromContact(labelFor(swept, query_, false));
    addDense(&label, vertex(from), vertex(to), false);
  }
  return label;
}

EdgeLabel SearchGraph::approachLabel(int id, int from, int to) {
  const Approach& approach = approaches_.at(id);
  if (approach.way->empty() && !approach.make()) return EdgeLabel{};  // no straight line in
  EdgeLabel label;
  label.valid = true;
  const std::vector<Eigen::VectorXd>& way = *approach.way;
  // The waypoints once each: every one but the ends begins one segment
  // and ends another.
  auto at = [&](std::size_t i) -> const Contact& {
    return i == 0                ? vertexContact(from)
           : i + 1 == way.size() ? vertexContact(to)
                                 : memo_->configuration(way[i]);
  };
  for (std::size_t i = 0; i + 1 < way.size() && label.valid; ++i) {
    // A segment in the memo needs no contact at its waypoints (asking
    // for one would check it).
    const Contact* known = memo_->knownSegment(way[i], way[i + 1], kMotionResolution);
    const Contact& swept =
        known ? *known : memo_->segment(way[i], way[i + 1], kMotionResolution, &at(i), &at(i + 1));
    const auto part = labelFor(swept, query_, true);
    if (part)
      label.obstacles |= *part;
    else
      label.valid = false;
    addDense(&label, way[i], way[i + 1], true);
  }
  return label;
}

SearchGraph::LocalLabel SearchGraph::approachOnly(int id, int from, int to) {
  EdgeLabel label = approachLabel(id, from, to);
  // An approach that may not be crossed is exact already: no lift opens it.
  const LabelState state = label.valid ? LabelState::kApproachOnly : LabelState::kFine;
  return {state, std::move(label)};
}

void SearchGraph::relabel(int id) {
  changed_.push_back(id);
  if (id < roadmap_.edgeCount()) {
    if (edges_.state(id) != LabelState::kUnknown) {
      edges_.setState(id, LabelState::kUnknown);
      edges_.setShape(id, EdgeShape::kUnknown);
    }
  } else {
    local_labels_.erase(id);
  }
}

void SearchGraph::forbid(int id) {
  changed_.push_back(id);
  if (id < roadmap_.edgeCount()) {
    edges_.label(id) = EdgeLabel{};
    edges_.setState(id, LabelState::kFine);
    edges_.setShape(id, EdgeShape::kUnknown);
  } else {
    local_labels_[id] = {LabelState::kFine, EdgeLabel{}};
  }
}

void SearchGraph::addDense(EdgeLabel* label, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                           bool hand_may_touch) const {
  if (!label->valid) return;
  const Contact* dense = memo_->knownSegment(a, b, kDenseResolution);
  if (!dense) return;
  const auto part = labelFor(*dense, query_, hand_may_touch);
  if (part)
    label->obstacles |= *part;
  else
    *label = EdgeLabel{};
}

bool SearchGraph::leaves(const Contact& sample, const ObjectSet& allowed) const {
  const auto label = labelFor(sample, query_, false);
  return !label || !label->isSubsetOf(allowed);
}

void SearchGraph::addPartial(int id, int from, int to) {
  const Contact* partial = memo_->partialSegment(vertex(from), vertex(to));
  if (!partial) return;
  auto& entry = local_labels_[id];
  const auto seen = labelFor(*partial, query_, false);
  if (!seen)
    entry = {LabelState::kFine, EdgeLabel{}};
  else
    entry.label.obstacles |= *seen;
}

EdgeLabel SearchGraph::fromContact(std::optional<ObjectSet> derived) {
  EdgeLabel label;
  label.valid = derived.has_value();
  if (derived) label.obstacles = std::move(*derived);
  return label;
}

void SearchGraph::addLocalEdge(int a, int b, int id, double length, bool both_ways) {
  auto attach = [&](int from, int to) {
    if (from >= roadmap_.vertexCount()) {
      local_adjacency_[from - roadmap_.vertexCount()].push_back(LocalEdge{to, id, length});
      return;
    }
    int& slot = link_slot_[static_cast<std::size_t>(from)];
    if (slot < 0) {
      slot = static_cast<int>(roadmap_links_.size());
      roadmap_links_.emplace_back();
    }
    roadmap_links_[static_cast<std::size_t>(slot)].push_back(LocalEdge{to, id, length});
  };
  attach(a, b);
  if (both_ways) attach(b, a);
}

}  // namespace reachgraph::detail
