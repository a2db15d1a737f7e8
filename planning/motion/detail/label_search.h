#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "planning/geometry/object_set.h"
#include "planning/motion/termination.h"

namespace reachgraph::detail {

enum class SearchOutcome { kFound, kExhausted, kStopped, kOverBudget };

struct SearchResult {
  SearchOutcome outcome = SearchOutcome::kExhausted;
  std::vector<int> vertices;  // start ... terminal
  std::vector<int> edges;     // the edge into each vertex after the start
  ObjectSet obstacles;
};

// A search label: one way to reach `vertex`, carrying the obstacles on it.
struct SearchLabel {
  int vertex = 0;
  int parent = -1;
  int via_edge = -1;  // the edge from the parent
  double length = 0.0;
  ObjectSet obstacles;
  int size = 0;
  bool dead = false;      // dominated, or removed
  bool removed = false;   // built on an edge whose label changed
  bool expanded = false;  // its edges relaxed
  int next_here = -1;     // the previous living label at the same vertex
  // What a repair follows from a changed edge: the labels made over the
  // same edge, and those made from this one.
  int next_on_edge = -1;
  int first_child = -1;
  int next_sibling = -1;
};

struct SearchQueueEntry {
  int removals;  // at least this many at any goal (the label's own, with a goal's bound)
  double f;      // length so far plus the distance to the nearest goal
  int label;
  int bounds;  // the goals' bounds `removals` was reckoned with
  bool operator>(const SearchQueueEntry& other) const {
    if (removals != other.removals) return removals > other.removals;
    if (f != other.f) return f > other.f;
    return label > other.label;  // deterministic among equals
  }
};

/// The memory a LabelSearch works in, kept by its owner from one search to
/// the next: a question in clutter makes some ten thousand labels, and
/// growing their vector anew each time (copying it, and the kernel's fresh
/// pages) cost a twentieth of the question. Used by one search at a time, on
/// any graph (a search begins by clearing it all). It keeps the capacity of
/// the largest search so far: up to the budget of labels, some tens of MB.
struct LabelStorage {
  std::vector<SearchLabel> labels;
  std::vector<int> at_vertex;          // newest living label at each vertex
  std::vector<SearchQueueEntry> open;  // a heap, least first
  std::vector<int> on_edge;            // by edge index: the newest label made over it
};

/// The label-setting search over obstacle sets of Hauser's minimum
/// constraint removal: from a start to the terminal reachable with the
/// fewest obstacles, shorter ways first among equally few. Exact, a label
/// is pruned only by one at the same vertex whose obstacles are a strict
/// subset, or the same set by a way no longer (so a shorter way with more
/// obstacles may go that would have ended with no more). Greedy, a vertex
/// keeps only its fewest.
///
/// Kept across the rounds of one query. A round ends at the cheapest
/// terminal as the edges' labels are known; learning more of them can only
/// grow a label or forbid its edge, and the next round repairs this one
/// rather than starting over: the labels that crossed a changed edge go,
/// with everything built on them, and only the vertices they held are
/// reached again. The rest of the search stands.
///
/// `Graph` provides
///   int vertexCount() const;  bool isTerminal(int v) const;
///   int edgeIndex(int id) const;  // a dense index from 0 of an edge id
///   void forEachEdge(int v, visit(int to, int id, double length)) const;
///   void forEachEdgeInto(int v, visit(int from, int id, double length)) const;
///   View edgeView(int id, int from, int to);  // .valid, .obstacles (nullptr: none)
///   std::vector<ObjectSet> terminalBounds();  // what the last edge into
///                                             // each terminal adds, at least
template <class Graph>
class LabelSearch {
 public:
  /// `heuristic(v)`: a consistent lower bound on the length from v to a terminal.
  /// `storage`: what it works in, whatever an earlier search, on this graph
  /// or another, left there.
  LabelSearch(Graph& graph, int start, const ObjectSet& start_obstacles,
              std::function<double(int)> heuristic, bool exact, std::size_t max_labels,
              LabelStorage& storage)
      : graph_(graph),
        heuristic_(std::move(heuristic)),
        exact_(exact),
        max_labels_(max_labels),
        labels_(storage.labels),
        at_vertex_(storage.at_vertex),
        open_(storage.open),
        on_edge_(storage.on_edge) {
    // Every head, not only the last search's: its graph may have numbered
    // its edges otherwise. A few thousand ints, as at_vertex_ below.
    std::fill(on_edge_.begin(), on_edge_.end(), -1);
    labels_.clear();
    open_.clear();
    at_vertex_.assign(graph.vertexCount(), -1);
    refreshBounds();
    Label first;
    first.vertex = start;
    first.obstacles = start_obstacles;
    first.size = start_obstacles.size();
    labels_.push_back(std::move(first));
    at_vertex_[start] = 0;
    push(0);
  }

  /// Whether a repair ran since the search began: its label count then
  /// includes labels dominated in earlier rounds, which a new search would
  /// not hold, so a budget overrun says less.
  bool repaired() const { return repaired_; }

  /// Runs on until the cheapest terminal is reached, the labels are
  /// exhausted, or the query is stopped.
  SearchResult run(const Termination& termination) {
    SearchResult result;
    long pops = 0;
    while (!open_.empty()) {
      if ((++pops & 63) == 0 && termination.shouldStop()) {
        result.outcome = SearchOutcome::kStopped;
        return result;
      }
      if (exact_ && labels_.size() - removed_ > max_labels_) {
        result.outcome = SearchOutcome::kOverBudget;
        return result;
      }
      std::pop_heap(open_.begin(), open_.end(), std::greater<QueueEntry>());
      const QueueEntry top = open_.back();
      open_.pop_back();
      if (labels_[top.label].dead) continue;
      // Keyed before the goals' bounds last grew: a lower bound still, but
      // expanded only once it is the least under the bounds as they are.
      if (top.bounds != bounds_epoch_) {
        const int now = removals(labels_[top.label].obstacles, labels_[top.label].size);
        if (now > top.removals) {
          pushEntry(QueueEntry{now, top.f, top.label, bounds_epoch_});
          continue;
        }
      }
      const int v = labels_[top.label].vertex;
      if (graph_.isTerminal(v)) {
        reached_ = top.label;
        result.outcome = SearchOutcome::kFound;
        result.obstacles = labels_[top.label].obstacles;
        for (int l = top.label; l >= 0; l = labels_[l].parent) {
          result.vertices.push_back(labels_[l].vertex);
          if (labels_[l].via_edge >= 0) result.edges.push_back(labels_[l].via_edge);
        }
        std::reverse(result.vertices.begin(), result.vertices.end());
        std::reverse(result.edges.begin(), result.edges.end());
        return result;
      }
      labels_[top.label].expanded = true;
      graph_.forEachEdge(v, [&](int w, int id, double length) { relax(top.label, w, id, length); });
    }
    return result;
  }

  /// Brings the search up to date with edges whose labels changed since the
  /// last round (grown or forbidden, never shrunk) and with the terminals'
  /// bounds as they are now. For exact searches: a greedy one, keeping one
  /// label per vertex, has dropped ways a repair would need.
  void repair(const std::vector<int>& changed) {
    repaired_ = true;
    refreshBounds();
    // Every label built on a changed edge, and every label built on one of
    // those, in the order they were made: parents before their children,
    // so that the vertices below are marked in the order a pass over all
    // labels would mark them. A vertex that held one living is reached
    // again below. A dead one was dominated by a label that died in turn
    // only to one dominating it too: the chain ends at a living label,
    // which stays, or goes and marks the vertex.
    std::vector<int> going;
    for (int id : changed) {
      const int index = graph_.edgeIndex(id);
      if (index < 0 || index >= static_cast<int>(on_edge_.size())) continue;
      for (int l = on_edge_[index]; l >= 0; l = labels_[l].next_on_edge) going.push_back(l);
    }
    // A label removed by an earlier repair has had everything built on it
    // removed with it (a removed label is dead: nothing is made from it).
    for (std::size_t i = 0; i < going.size(); ++i) {
      if (labels_[going[i]].removed) continue;
      for (int c = labels_[going[i]].first_child; c >= 0; c = labels_[c].next_sibling)
        going.push_back(c);
    }
    std::sort(going.begin(), going.end());
    going.erase(std::unique(going.begin(), going.end()), going.end());
    std::vector<int> vertices;
    std::vector<char> marked(at_vertex_.size(), 0);
    for (int l : going) {
      Label& label = labels_[l];
      if (label.removed) continue;
      label.removed = true;
      ++removed_;
      if (label.dead) continue;
      label.dead = true;
      if (!marked[label.vertex]) marked[label.vertex] = 1, vertices.push_back(label.vertex);
    }
    for (int v : vertices) {
      for (int* link = &at_vertex_[v]; *link >= 0;) {
        if (labels_[*link].dead)
          *link = labels_[*link].next_here;
        else
          link = &labels_[*link].next_here;
      }
    }
    // What the removed labels held or kept out: every expanded label next
    // to their vertices relaxes its edge there again.
    for (int w : vertices) {
      graph_.forEachEdgeInto(w, [&](int u, int id, double length) {
        for (int l = at_vertex_[u]; l >= 0; l = labels_[l].next_here)
          if (labels_[l].expanded) relax(l, w, id, length);
      });
    }
    // The goal the last round ended at, if the change left its way alone.
    if (reached_ >= 0 && !labels_[reached_].dead) push(reached_);
    reached_ = -1;
  }

 private:
  using Label = SearchLabel;
  using QueueEntry = SearchQueueEntry;

  // Removals first: the label's obstacles with the cheapest goal's bound.
  // Admissible, and exact at a terminal (its label already holds its bound).
  // Bounds smallest first: the union is at least as large as either part,
  // so the scan stops at a bound as large as the best union so far.
  void refreshBounds() {
    bounds_ = graph_.terminalBounds();
    std::sort(bounds_.begin(), bounds_.end(),
              [](const ObjectSet& a, const ObjectSet& b) { return a.size() < b.size(); });
    bound_sizes_.clear();
    for (const ObjectSet& bound : bounds_) bound_sizes_.push_back(bound.size());
    ++bounds_epoch_;
  }
  int removals(const ObjectSet& obstacles, int size) const {
    if (bounds_.empty()) return size;
    int fewest = std::numeric_limits<int>::max();
    for (std::size_t i = 0; i < bounds_.size() && bound_sizes_[i] < fewest && fewest > size; ++i)
      fewest = std::min(fewest, obstacles.unionSize(bounds_[i]));
    return fewest;
  }
  void push(int label) {
    const Label& l = labels_[label];
    pushEntry(QueueEntry{removals(l.obstacles, l.size), l.length + heuristic_(l.vertex), label,
                         bounds_epoch_});
  }
  void pushEntry(const QueueEntry& entry) {
    open_.push_back(entry);
    std::push_heap(open_.begin(), open_.end(), std::greater<QueueEntry>());
  }

  // The label `current` extended along the edge to `w`, kept unless a
  // living label there dominates it; those it dominates die.
  void relax(int current, int w, int id, double length) {
    const auto edge = graph_.edgeView(id, labels_[current].vertex, w);
    if (!edge.valid) return;
    const Label& from = labels_[current];
    const ObjectSet* reached = &from.obstacles;
    int size = from.size;
    if (edge.obstacles && !edge.obstacles->isSubsetOf(from.obstacles)) {
      scratch_ = from.obstacles;
      scratch_ |= *edge.obstacles;
      reached = &scratch_;
      size = scratch_.size();
    }
    const ObjectSet& obstacles = *reached;
    const double total = from.length + length;
    int& here = at_vertex_[w];
    // A subset of obstacles dominates whatever its length: every way on
    // from here costs it no more removals. Equal sets compare by length.
    auto dominates = [](const ObjectSet& a, double a_length, int a_size, const ObjectSet& b,
                        double b_length, int b_size) {
      if (a_size > b_size || (a_size == b_size && a_length > b_length))
        return false;  // cheap test first
      return a.isSubsetOf(b);
    };
    for (int other = here; other >= 0; other = labels_[other].next_here) {
      const Label& old = labels_[other];
      if (exact_ ? dominates(old.obstacles, old.length, old.size, obstacles, total, size)
                 : (old.size < size || (old.size == size && old.length <= total)))
        return;
    }
    // Labels the new one dominates die and leave the vertex's list, so
    // later arrivals compare against the living only.
    for (int* link = &here; *link >= 0;) {
      Label& old = labels_[*link];
      if (exact_ && !dominates(obstacles, total, size, old.obstacles, old.length, old.size)) {
        link = &old.next_here;
        continue;
      }
      old.dead = true;
      *link = old.next_here;
    }
    Label reaching;  // made before labels_ may move
    reaching.vertex = w;
    reaching.parent = current;
    reaching.via_edge = id;
    reaching.length = total;
    reaching.obstacles = obstacles;
    reaching.size = size;
    reaching.next_here = here;
    reaching.next_sibling = labels_[current].first_child;
    const int index = graph_.edgeIndex(id);
    if (index >= static_cast<int>(on_edge_.size())) on_edge_.resize(index + 1, -1);
    reaching.next_on_edge = on_edge_[index];
    labels_.push_back(std::move(reaching));
    here = static_cast<int>(labels_.size()) - 1;
    labels_[current].first_child = here;
    on_edge_[index] = here;
    push(here);
  }

  Graph& graph_;
  std::function<double(int)> heuristic_;
  bool exact_;
  std::size_t max_labels_;
  std::vector<Label>& labels_;
  std::vector<int>& at_vertex_;
  std::vector<QueueEntry>& open_;
  std::vector<int>& on_edge_;
  std::vector<ObjectSet> bounds_;
  std::vector<int> bound_sizes_;
  int bounds_epoch_ = 0;
  std::size_t removed_ = 0;
  int reached_ = -1;  // the terminal label the last round ended at
  bool repaired_ = false;
  ObjectSet scratch_;  // the union an edge makes, reused across relaxations
};

}  // namespace reachgraph::detail
