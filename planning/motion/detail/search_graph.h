#pragma once

#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/geometry/object_set.h"
#include "planning/motion/detail/contact_memo.h"
#include "planning/motion/detail/roadmap_edge_labels.h"
#include "planning/motion/path_checks.h"
#include "planning/motion/roadmap.h"

#include <Eigen/Core>

namespace reachgraph::detail {

/// A memoised contact as one query sees it: only objects still present, the
/// target never an obstacle, a forbidden object a wall, touching the target (with the arm, or with
/// the hand where the hand may not touch it) disqualifies.
inline std::optional<ObjectSet> labelFor(const Contact& contact, const RobotCheckOptions& query,
                                         bool hand_may_touch) {
  const int target = query.grasp_object;
  if (!contact.valid || contact.by_arm.contains(target) ||
      (!hand_may_touch && contact.by_hand.contains(target)))
    return std::nullopt;
  ObjectSet label = contact.by_arm;
  label |= contact.by_hand;
  if (query.present) label &= *query.present;
  label.erase(target);
  // An object the question may not pass through walls the way like fixed
  // geometry: the memo's contact is shared with questions that may.
  if (query.forbidden && label.intersects(*query.forbidden)) return std::nullopt;
  return label;
}

struct LocalEdge {
  int to = 0;
  int id = 0;
  double length = 0.0;
};

/// min_removal's graph for one query: the roadmap plus the query's own
/// vertices (start, goals, grown samples), with the edge labels the query
/// derived from the memo so far. It is the graph LabelSearch reads, and
/// records which labels changed for the search's repair.
class SearchGraph {
 public:
  // `edges`: the roadmap's edge labels, kept by the planner for its next
  // query; begun anew here.
  SearchGraph(const Roadmap& roadmap, ContactMemo* memo, RoadmapEdgeLabels* edges,
              const RobotCheckOptions& query)
      : roadmap_(roadmap),
        memo_(memo),
        edges_(*edges),
        query_(query),
        link_slot_(static_cast<std::size_t>(roadmap.vertexCount()), -1) {
    edges_.begin(roadmap_.edgeCount());
  }

  // `proven_valid`: the configuration is known clear of fixed geometry and
  // of the arm itself (a goal's), so its label asks only removable objects.
  int addVertex(const Eigen::VectorXd& q, bool proven_valid = false) {
    local_vertices_.push_back(q);
    local_adjacency_.emplace_back();
    proven_valid_.push_back(proven_valid ? 1 : 0);
    return roadmap_.vertexCount() + static_cast<int>(local_vertices_.size()) - 1;
  }
  // What the lift after a grasp touches (nullopt: it cannot be lifted), all
  // objects present: whether it was checked already, and the check, made
  // when the search first needs the goal's label whole.
  struct LiftLabel {
    std::function<bool()> known;
    std::function<std::optional<ObjectSet>()> label;
  };
  // A goal's last edge: the approach, a fixed waypoint path from the
  // pre-grasp to the grasp, made when the edge is first swept (most goals
  // never are), and the lift after it, counted in the same label.
  struct Approach {
    const std::vector<Eigen::VectorXd>* way;  // empty until made
    std::function<bool()> make;               // fills *way; false when the line cannot be made
    LiftLabel lift;
  };
  // A terminal at `q_grasp`, reached from `from` (the pre-grasp) by
  // `approach`. The edge's length is the straight joint distance, which the
  // approach's waypoints barely exceed: the goal is ordered alike whether
  // its approach has been made or not.
  int addTerminal(int from, const Eigen::VectorXd& q_grasp, Approach approach);
  void link(int a, int b);
  // Kept with the roadmap: the start, which this links, is the same arm's
  // home in almost every question of a plan, and the scan over every
  // vertex was a few percent of one.
  void linkToRoadmap(int local, int count) {
    linkTo(local, roadmap_.keptNearest(vertex(local), count));
  }
  void linkTo(int local, const std::vector<int>& vertices);

  const Eigen::VectorXd& vertex(int v) const {
    return v < roadmap_.vertexCount() ? roadmap_.vertex(v)
                                      : local_vertices_[v - roadmap_.vertexCount()];
  }
  bool isTerminal(int v) const {
    const int local = v - roadmap_.vertexCount();
    return local >= 0 && local < static_cast<int>(terminal_edge_of_.size()) &&
           terminal_edge_of_[local].has_value();
  }
  int vertexCount() const {
    return roadmap_.vertexCount() + static_cast<int>(local_vertices_.size());
  }
  // Edge ids as dense indices from 0, the query's own after the roadmap's.
  int edgeIndex(int id) const {
    return id < kFirstLocalEdge ? id : roadmap_.edgeCount() + (id - kFirstLocalEdge);
  }

  template <class Visit>
  void forEachEdge(int v, Visit&& visit) const {
    if (v < roadmap_.vertexCount()) {
      for (const RoadmapEdge& e : roadmap_.edges(v)) visit(e.to, e.id, e.length);
      if (const int slot = link_slot_[v]; slot >= 0)
        for (const LocalEdge& e : roadmap_links_[slot]) visit(e.to, e.id, e.length);
    } else {
      for (const LocalEdge& e : local_adjacency_[v - roadmap_.vertexCount()])
        visit(e.to, e.id, e.length);
    }
  }
  // The edges into `v`: its own but a goal's last (one way, out of the
  // pre-grasp), and a terminal's from its pre-grasp.
  template <class Visit>
  void forEachEdgeInto(int v, Visit&& visit) const {
    forEachEdge(v, [&](int from, int id, double length) {
      if (id < roadmap_.edgeCount() || !isApproach(id)) visit(from, id, length);
    });
    if (!isTerminal(v)) return;
    const TerminalEdge& edge = terminal_edges_[*terminal_edge_of_[v - roadmap_.vertexCount()]];
    visit(edge.from, edge.id, (vertex(edge.from) - vertex(v)).norm());
  }

  // What the arm touches at a vertex for this query; nullopt where it may
  // not be. A terminal's hand holds the target.
  const std::optional<ObjectSet>& vertexLabel(int v);

  // What the arm touches at a vertex, every object present and no target.
  const Contact& vertexContact(int v) {
    if (v < roadmap_.vertexCount()) return memo_->roadmapVertex(v);
    return memo_->configuration(vertex(v), proven_valid_[v - roadmap_.vertexCount()] != 0);
  }

  // The edge's label as far as it is known: swept once refined (or swept
  // for an earlier query), else the union of its ends' labels, which can
  // only grow when swept. A search on these is a lower bound; a path whose
  // edges are all swept is exact.
  const EdgeLabel& edgeLabel(int id, int from, int to);

  // Whether the straight segment between two vertices is clear of fixed
  // geometry and touches nothing outside `allowed`, at the search's
  // resolution. The sweep, from `b` back, stops at the first sample that
  // says no: a shortcut through clutter is refused within a few checks.
  bool segmentWithin(int a, int b, const ObjectSet& allowed);
  // Whether the edge, as far as its label is known, may not be crossed or
  // adds an object outside `allowed`.
  bool grows(int id, int from, int to, const ObjectSet& allowed);

  // Sweeps a local edge from its end nearer the goal (`to`) and stops at the
  // first sample that adds to `allowed` (the path's obstacles as the search
  // found them) or forbids the edge. In clutter that sample is a few steps
  // from the goal's end, and the search, sent another way, seldom comes back
  // for the rest; what was swept keeps the edge's bound tighter meanwhile.
  // True when the path's obstacles grow.
  bool refineWithin(int id, int from, int to, const ObjectSet& allowed);

  // An edge's label as the search's inner loop reads it: whether it may be
  // crossed, and what it adds (nullptr: nothing). Roadmap edges answer from
  // a byte each once known, so a search round over the whole roadmap
  // touches the full labels only where they hold objects.
  struct EdgeView {
    bool valid = false;
    const ObjectSet* obstacles = nullptr;
  };
  EdgeView edgeView(int id, int from, int to) {
    const bool on_roadmap = id < roadmap_.edgeCount();
    if (on_roadmap && edges_.state(id) != LabelState::kUnknown) {
      switch (edges_.shape(id)) {
        case EdgeShape::kNoObjects:
          return {true, nullptr};
        case EdgeShape::kSomeObjects:
          return {true, &edges_.label(id).obstacles};
        case EdgeShape::kCrossingForbidden:
          return {false, nullptr};
        default:
          break;
      }
    }
    const EdgeLabel& label = edgeLabel(id, from, to);
    const bool touches = label.valid && !label.obstacles.empty();
    if (on_roadmap)
      edges_.setShape(id, !label.valid ? EdgeShape::kCrossingForbidden
                          : touches    ? EdgeShape::kSomeObjects
                                       : EdgeShape::kNoObjects);
    return {label.valid, touches ? &label.obstacles : nullptr};
  }

  // Lower bounds on what the last edge into each goal adds, as far as the
  // labels are known now, without the supersets: whatever the way to a
  // goal, its obstacles include one of these. They make the search's
  // heuristic on the number of removals.
  std::vector<ObjectSet> terminalBounds();

  // Sweeps the last edge into the goal whose bound is the smallest, until
  // that smallest is exact: a goal then never looks cheaper to the search
  // than its approach and lift make it. Each sweep is one the search would
  // otherwise have made a round at a time, one goal per round.
  void refineCheapestTerminals();

  // Whether the last edge into some goal may be crossed, each swept whole
  // (approach and lift) until one may. Growth and bridges only add ways to
  // the pre-grasps: where no goal's last edge may be crossed (forbidden
  // objects or fixed geometry at every approach or lift), no way in helps.
  bool anyTerminalCrossable();

  // Whether every sweep the local edge's label needs is in the memo.
  bool knownLocally(int id, int from, int to) const;
  // Whether a goal's approach is swept (its lift may not be).
  bool approachKnown(int id) const;

  bool refined(int id) const {
    if (id < roadmap_.edgeCount())
      return edges_.state(id) == LabelState::kFine || memo_->knownRoadmapEdge(id) != nullptr;
    const LocalLabel* found = local_labels_.find(id);
    return found && found->state == LabelState::kFine;
  }

  // Makes the edge's label more exact by a step. A goal's last edge takes
  // two: its approach, then its lift, the costlier (the object in the
  // hand), which a goal whose approach already makes it dearer than another
  // goal's bound is never asked.
  void refineStep(int id, int from, int to);

  // Sweeps the edge, and notes it changed when its label did.
  void refine(int id, int from, int to);

  // The edge's label from its sweeps (made now if the memo lacks them),
  // with what a final check found sweeping it more finely, once it has.
  EdgeLabel exactLabel(int id, int from, int to);

  // A goal's last edge without its lift: the approach's sweeps (made now if
  // the memo lacks them), a lower bound on the whole.
  EdgeLabel approachLabel(int id, int from, int to);

  // Forgets an edge's label: what it is made of changed (a lift checked
  // again, a denser sweep in the memo). The next use derives it anew.
  void relabel(int id);

  // Strikes an edge out for this query: it failed the dense check.
  void forbid(int id);

  // The edges whose labels changed since the last call: what a search kept
  // from an earlier round must not trust.
  std::vector<int> takeChangedEdges() { return std::exchange(changed_, {}); }

  // The A* heuristic: joint-space distance to the nearest goal, kept across
  // the searches of one query (the goals do not change).
  double distanceToGoals(int v, const std::vector<Eigen::VectorXd>& goals) {
    if (static_cast<int>(heuristic_.size()) < vertexCount()) heuristic_.resize(vertexCount(), -1.0);
    double& h = heuristic_[v];
    if (h < 0.0) {
      h = std::numeric_limits<double>::infinity();
      for (const auto& g : goals) h = std::min(h, (vertex(v) - g).norm());
    }
    return h;
  }

 private:
  // A sweep at the final check's resolution sees what the search's may
  // step over: it can only add to a label, or take its validity away.
  void addDense(EdgeLabel* label, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                bool hand_may_touch) const;
  // Whether a sample away from the goal's hand (the target untouchable)
  // may not be crossed or touches an object outside `allowed`.
  bool leaves(const Contact& sample, const ObjectSet& allowed) const;
  // A local edge swept in part: its bound holds what was swept, and is
  // exact when that already forbids the edge for this query.
  void addPartial(int id, int from, int to);
  static EdgeLabel fromContact(std::optional<ObjectSet> derived);
  // Local edge ids count up from kFirstLocalEdge, so their labels and flags
  // live in arrays by id: the search reads them for every local edge it
  // relaxes, and a hash map's lookups were a fifth of a clutter plan.
  static constexpr int kFirstLocalEdge =
      std::numeric_limits<int>::max() / 2;  // above every roadmap edge id
  int newLocalEdgeId() {
    const int id = next_edge_id_++;
    local_labels_.grow();
    local_is_approach_.push_back(0);
    return id;
  }
  bool isApproach(int id) const {
    return id >= kFirstLocalEdge && local_is_approach_[id - kFirstLocalEdge];
  }

  struct LocalLabel {
    LabelState state = LabelState::kUnknown;
    EdgeLabel label;
  };
  // A goal's last edge as far as its approach's sweeps tell: kApproachOnly,
  // or kFine when the approach itself may not be crossed.
  LocalLabel approachOnly(int id, int from, int to);
  // The labels of local edges by id, those derived so far: the interface of
  // the map it replaces, references stable (a deque grown only as ids are made).
  class LocalLabels {
   public:
    void grow() {
      labels_.emplace_back();
      known_.push_back(0);
    }
    LocalLabel* find(int id) {
      return known_[id - kFirstLocalEdge] ? &labels_[id - kFirstLocalEdge] : nullptr;
    }
    const LocalLabel* find(int id) const {
      return known_[id - kFirstLocalEdge] ? &labels_[id - kFirstLocalEdge] : nullptr;
    }
    LocalLabel& operator[](int id) {
      if (!known_[id - kFirstLocalEdge]) {
        known_[id - kFirstLocalEdge] = 1;
        labels_[id - kFirstLocalEdge] = LocalLabel{};
      }
      return labels_[id - kFirstLocalEdge];
    }
    void erase(int id) { known_[id - kFirstLocalEdge] = 0; }

   private:
    std::deque<LocalLabel> labels_;
    std::vector<char> known_;
  };

  void addLocalEdge(int a, int b, int id, double length, bool both_ways);

  const Roadmap& roadmap_;
  ContactMemo* memo_;
  RoadmapEdgeLabels& edges_;
  RobotCheckOptions query_;
  std::vector<Eigen::VectorXd> local_vertices_;
  std::vector<std::vector<LocalEdge>> local_adjacency_;
  std::vector<char> proven_valid_;  // per local vertex
  // The query's edges out of roadmap vertices: a slot per roadmap vertex
  // (-1: none), read at every roadmap vertex the search expands.
  std::vector<int> link_slot_;
  std::vector<std::vector<LocalEdge>> roadmap_links_;
  std::unordered_map<int, Approach> approaches_;
  // Per local vertex: for a goal's terminal, the place of its edge in terminal_edges_.
  std::vector<std::optional<std::size_t>> terminal_edge_of_;
  struct TerminalEdge {
    int from, terminal, id;
  };
  std::vector<TerminalEdge> terminal_edges_;
  LocalLabels local_labels_;
  std::vector<char> local_is_approach_;  // per local edge
  std::vector<std::optional<ObjectSet>> vertex_labels_;
  std::vector<char> vertex_known_;
  std::vector<double> heuristic_;
  std::vector<int> changed_;
  int next_edge_id_ = kFirstLocalEdge;
};

}  // namespace reachgraph::detail
