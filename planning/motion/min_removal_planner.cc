#include "planning/motion/min_removal_planner.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <random>
#include <unordered_map>
#include <utility>

#include "planning/detail/fnv1a.h"
#include "planning/detail/seconds_since.h"
#include "planning/motion/detail/label_search.h"
#include "planning/motion/path_checks.h"
#include "planning/motion/path_shortcut.h"
#include "planning/motion/rrt_connect_bridge.h"

namespace reachgraph {

using Contact = MinRemovalPlanner::Contact;

// Sweeps memoised for one planner (one world) and one arm: roadmap vertices
// and edges by index, any other segment by its two ends and resolution. A
// sweep given its ends' contacts (a vertex the search already labelled)
// checks only the samples between them.
class MinRemovalPlanner::ContactMemo {
 public:
  ContactMemo(const CollisionWorld& world, int robot, const Roadmap& roadmap)
      : world_(world), robot_(robot), roadmap_(roadmap), vertex_known_(roadmap.vertexCount(), 0),
        vertices_(roadmap.vertexCount()) {}

  // A roadmap vertex was checked against fixed geometry and the arm itself
  // when sampled: only the removable objects are asked, a third of a check.
  const Contact& roadmapVertex(int v) {
    if (!vertex_known_[v]) {
      vertices_[v] = removableContact(roadmap_.vertex(v));
      vertex_known_[v] = 1;
    }
    return vertices_[v];
  }
  // Any other configuration. One proven clear of fixed geometry and of the
  // arm itself (a goal's pre-grasp and grasp) asks only the removable objects.
  const Contact& configuration(const Eigen::VectorXd& q, bool proven_valid = false) {
    if (const Contact* known = knownSegment(q, q, kMotionResolution)) return *known;
    if (!proven_valid) return segment(q, q, kMotionResolution);
    return store(q, q, kMotionResolution, removableContact(q));
  }
  // A configuration checked elsewhere against every object (`target` in
  // the grasp flags): kept as if checked here.
  void learnConfiguration(const Eigen::VectorXd& q, const RobotContacts& contacts, int target) {
    if (knownSegment(q, q, kMotionResolution)) return;
    Contact contact{contacts.valid(), contacts.removable_by_hand, contacts.removable_by_arm};
    if (contacts.grasp_object_by_hand) contact.by_hand.insert(target);
    if (contacts.grasp_object_by_arm) contact.by_arm.insert(target);
    store(q, q, kMotionResolution, std::move(contact));
  }
  const Contact* knownRoadmapEdge(int id) const {
    auto found = edges_.find(id);
    return found == edges_.end() ? nullptr : &found->second;
  }
  // The verdict against fixed geometry goes to the shared roadmap as well.
  const Contact& roadmapEdge(int id, int from, int to) {
    auto found = edges_.find(id);
    if (found != edges_.end()) return found->second;
    // Kept as a segment too, so a dense sweep of the edge adds only its
    // midpoints, and a sweep a shortcut began along it is finished, not redone.
    const Eigen::VectorXd& a = roadmap_.vertex(from);
    const Eigen::VectorXd& b = roadmap_.vertex(to);
    const Contact& contact = segment(a, b, kMotionResolution, &roadmapVertex(from), &roadmapVertex(to));
    roadmap_.setEdgeState(id, contact.valid ? Roadmap::EdgeState::kFree : Roadmap::EdgeState::kBlocked);
    return edges_.emplace(id, contact).first->second;
  }
  // A segment swept before (either way: the same configurations), or nullptr.
  const Contact* knownSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution) const {
    for (const auto& [from, to] : {std::pair<const Eigen::VectorXd*, const Eigen::VectorXd*>{&a, &b}, {&b, &a}}) {
      const auto bucket = segments_.find(hash(*from, *to, resolution));
      if (bucket == segments_.end()) continue;
      for (const Segment* entry : bucket->second)
        if (entry->resolution == resolution && entry->a == *from && entry->b == *to) return &entry->contact;
    }
    return nullptr;
  }
  // What the samples of a segment swept in part have touched (either way),
  // or nullptr: a lower bound on its whole sweep, whatever the query.
  const Contact* partialSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    const PartialSweep* partial = findPartial(a, b);
    return partial ? &partial->contact : nullptr;
  }
  // Sweeps a -> b at the search's resolution from b back toward a, a sample
  // at a time, until `settled(sample)` says the caller has learnt enough or
  // the segment ends; a later call resumes where this one stopped (the ends'
  // contacts, given or not, were counted when it began). True when the
  // whole segment is swept, and then memoised as a segment.
  template <class Settled>
  bool sweepFromEnd(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Contact* at_a, const Contact* at_b,
                    Settled&& settled) {
    if (knownSegment(a, b, kMotionResolution)) return true;
    PartialSweep* partial = findPartial(a, b);
    if (!partial) {
      std::vector<PartialSweep>& bucket = partials_[hash(a, b, kMotionResolution)];
      const int steps = segmentSteps(a, b, kMotionResolution);
      const Contact nothing{true, ObjectSet(world_.objectCount()), ObjectSet(world_.objectCount())};
      bucket.push_back(PartialSweep{a, b, steps, steps, at_a ? 1 : 0, nothing});
      partial = &bucket.back();
      for (const Contact* end : {at_a, at_b}) {
        if (end) partial->contact = merged(partial->contact, *end);
      }
      if (at_b) --partial->next;
      if (!partial->contact.valid) partial->next = partial->last - 1;
    }
    const RobotCheckOptions everything;  // every object present, no target
    while (partial->next >= partial->last) {
      const RobotContacts contacts =
          world_.checkRobot(robot_, segmentSample(partial->a, partial->b, partial->next, partial->steps), everything);
      ++checks_;
      --partial->next;
      if (!contacts.valid()) {
        partial->contact.valid = false;
        partial->next = partial->last - 1;
        break;
      }
      partial->contact.by_hand |= contacts.removable_by_hand;
      partial->contact.by_arm |= contacts.removable_by_arm;
      if (settled(Contact{true, contacts.removable_by_hand, contacts.removable_by_arm})) break;
    }
    if (partial->next >= partial->last) return false;
    store(partial->a, partial->b, kMotionResolution, std::move(partial->contact));
    const auto bucket = partials_.find(hash(partial->a, partial->b, kMotionResolution));
    bucket->second.erase(bucket->second.begin() + (partial - bucket->second.data()));
    if (bucket->second.empty()) partials_.erase(bucket);
    return true;
  }
  // A segment's sweep at `resolution`. A dense sweep is the search's sweep
  // (made now if new) and the samples halfway between its own: each
  // configuration is checked once. Ends not given are looked up among the
  // configurations checked before.
  const Contact& segment(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution,
                         const Contact* at_a = nullptr, const Contact* at_b = nullptr) {
    static_assert(kDenseResolution * 2 == kMotionResolution, "dense sweeps reuse the search's samples");
    if (const Contact* known = knownSegment(a, b, resolution)) return *known;
    if (!at_a) at_a = knownSegment(a, a, kMotionResolution);
    if (!at_b) at_b = knownSegment(b, b, kMotionResolution);
    if (resolution == kMotionResolution) {  // begun or not, swept to the end
      sweepFromEnd(a, b, at_a, at_b, [](const Contact&) { return false; });
      return *knownSegment(a, b, resolution);
    }
    Contact contact = segment(a, b, kMotionResolution, at_a, at_b);
    if (contact.valid) {
      const SegmentCheck between = checkSegmentMidpoints(world_, robot_, a, b, RobotCheckOptions{},
                                                         GraspObjectRule::kUntouchable, kMotionResolution);
      checks_ += between.checks;
      contact.valid = between.valid;
      contact.by_hand |= between.by_hand;
      contact.by_arm |= between.by_arm;
    }
    return store(a, b, resolution, std::move(contact));
  }
  long checks() const { return checks_; }

 private:
  struct Segment {
    Eigen::VectorXd a, b;
    double resolution;
    Contact contact;
  };
  struct PartialSweep {
    Eigen::VectorXd a, b;
    int steps;
    int next;         // the sample to check next, counting down from b's end
    int last;         // the last sample to check: 1 when a's contact was given, else 0
    Contact contact;  // what the samples after `next` (and the given ends) touch
  };

  const PartialSweep* findPartial(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    for (const auto& [from, to] : {std::pair<const Eigen::VectorXd*, const Eigen::VectorXd*>{&a, &b}, {&b, &a}}) {
      const auto bucket = partials_.find(hash(*from, *to, kMotionResolution));
      if (bucket == partials_.end()) continue;
      for (const PartialSweep& entry : bucket->second)
        if (entry.a == *from && entry.b == *to) return &entry;
    }
    return nullptr;
  }
  PartialSweep* findPartial(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return const_cast<PartialSweep*>(std::as_const(*this).findPartial(a, b));
  }

  // Kept where no later insertion moves it: callers hold a sweep's contact
  // while they ask for the next.
  const Contact& store(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution, Contact contact) {
    store_.push_back(Segment{a, b, resolution, std::move(contact)});
    segments_[hash(a, b, resolution)].push_back(&store_.back());
    return store_.back().contact;
  }
  static Contact merged(Contact into, const Contact& other) {
    if (!other.valid) return Contact{};
    into.by_hand |= other.by_hand;
    into.by_arm |= other.by_arm;
    return into;
  }
  Contact removableContact(const Eigen::VectorXd& q) {
    RobotCheckOptions removable_only;
    removable_only.check_fixed = false;
    removable_only.check_self = false;
    const RobotContacts contacts = world_.checkRobot(robot_, q, removable_only);
    ++checks_;
    return Contact{true, contacts.removable_by_hand, contacts.removable_by_arm};
  }
  static std::uint64_t hash(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution) {
    detail::Fnv1a h;
    h.add(a.data(), a.size() * sizeof(double));
    h.add(b.data(), b.size() * sizeof(double));
    h.add(&resolution, sizeof resolution);
    return h.value();
  }

  const CollisionWorld& world_;
  int robot_;
  const Roadmap& roadmap_;
  std::vector<char> vertex_known_;
  std::vector<Contact> vertices_;
  std::unordered_map<int, Contact> edges_;
  std::deque<Segment> store_;
  std::unordered_map<std::uint64_t, std::vector<const Segment*>> segments_;
  std::unordered_map<std::uint64_t, std::vector<PartialSweep>> partials_;
  long checks_ = 0;
};

namespace {

using detail::LabelSearch;
using detail::SearchOutcome;
using detail::SearchResult;
using detail::secondsSince;

// A memoised contact as one query sees it: only objects still present, the
// target never an obstacle, touching the target (with the arm, or with the
// hand where the hand may not touch it) disqualifies.
std::optional<ObjectSet> labelFor(const Contact& contact, const RobotCheckOptions& query, bool hand_may_touch) {
  const int target = query.grasp_object;
  if (!contact.valid || contact.by_arm.contains(target) || (!hand_may_touch && contact.by_hand.contains(target)))
    return std::nullopt;
  ObjectSet label = contact.by_arm;
  label |= contact.by_hand;
  if (query.present) label &= *query.present;
  label.erase(target);
  return label;
}

struct LocalEdge {
  int to = 0;
  int id = 0;
  double length = 0.0;
};

struct EdgeLabel {
  bool valid = false;
  ObjectSet obstacles;
};

// The roadmap plus this query's own vertices (start, goals, grown samples),
// with the labels this query derived from the memo.
class SearchGraph {
 public:
  SearchGraph(const Roadmap& roadmap, MinRemovalPlanner::ContactMemo* memo, const RobotCheckOptions& query)
      : roadmap_(roadmap), memo_(memo), query_(query) {}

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
  int addTerminal(int from, const Eigen::VectorXd& q_grasp, Approach approach) {
    const int terminal = addVertex(q_grasp, /*proven_valid=*/true);
    const int id = next_edge_id_++;
    approaches_[id] = std::move(approach);
    terminal_edges_.push_back({from, terminal, id});
    const int local = terminal - roadmap_.vertexCount();
    if (static_cast<int>(terminal_flags_.size()) <= local) terminal_flags_.resize(local + 1, 0);
    terminal_flags_[local] = static_cast<int>(terminal_edges_.size());  // its edge's place, plus one
    addLocalEdge(from, terminal, id, (vertex(from) - q_grasp).norm(), /*both_ways=*/false);
    return terminal;
  }
  void link(int a, int b) { addLocalEdge(a, b, next_edge_id_++, (vertex(a) - vertex(b)).norm(), true); }
  void linkToRoadmap(int local, int count) { linkTo(local, roadmap_.nearest(vertex(local), count)); }
  void linkTo(int local, const std::vector<int>& vertices) {
    for (int v : vertices) link(local, v);
  }

  const Eigen::VectorXd& vertex(int v) const {
    return v < roadmap_.vertexCount() ? roadmap_.vertex(v) : local_vertices_[v - roadmap_.vertexCount()];
  }
  bool isTerminal(int v) const {
    const int local = v - roadmap_.vertexCount();
    return local >= 0 && local < static_cast<int>(terminal_flags_.size()) && terminal_flags_[local];
  }
  int vertexCount() const { return roadmap_.vertexCount() + static_cast<int>(local_vertices_.size()); }

  template <class Visit>
  void forEachEdge(int v, Visit&& visit) const {
    if (v < roadmap_.vertexCount()) {
      for (const RoadmapEdge& e : roadmap_.edges(v)) visit(e.to, e.id, e.length);
      auto extra = roadmap_links_.find(v);
      if (extra != roadmap_links_.end())
        for (const LocalEdge& e : extra->second) visit(e.to, e.id, e.length);
    } else {
      for (const LocalEdge& e : local_adjacency_[v - roadmap_.vertexCount()]) visit(e.to, e.id, e.length);
    }
  }
  // The edges into `v`: its own but a goal's last (one way, out of the
  // pre-grasp), and a terminal's from its pre-grasp.
  template <class Visit>
  void forEachEdgeInto(int v, Visit&& visit) const {
    forEachEdge(v, [&](int from, int id, double length) {
      if (id < roadmap_.edgeCount() || !approaches_.count(id)) visit(from, id, length);
    });
    if (!isTerminal(v)) return;
    const TerminalEdge& edge = terminal_edges_[terminal_flags_[v - roadmap_.vertexCount()] - 1];
    visit(edge.from, edge.id, (vertex(edge.from) - vertex(v)).norm());
  }

  // What the arm touches at a vertex for this query; nullopt where it may
  // not be. A terminal's hand holds the target.
  const std::optional<ObjectSet>& vertexLabel(int v) {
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

  // What the arm touches at a vertex, every object present and no target.
  const Contact& vertexContact(int v) {
    if (v < roadmap_.vertexCount()) return memo_->roadmapVertex(v);
    return memo_->configuration(vertex(v), proven_valid_[v - roadmap_.vertexCount()] != 0);
  }

  // The edge's label as far as it is known: swept once refined (or swept
  // for an earlier query), else the union of its ends' labels, which can
  // only grow when swept. A search on these is a lower bound; a path whose
  // edges are all swept is exact.
  const EdgeLabel& edgeLabel(int id, int from, int to) {
    EdgeLabel* slot;
    if (id < roadmap_.edgeCount()) {
      if (roadmap_state_.empty()) {
        roadmap_state_.assign(roadmap_.edgeCount(), kUnknown);
        roadmap_shape_.assign(roadmap_.edgeCount(), kShapeUnknown);
        roadmap_labels_.resize(roadmap_.edgeCount());
      }
      slot = &roadmap_labels_[id];
      if (roadmap_state_[id] != kUnknown) return *slot;
      roadmap_state_[id] = kCoarse;
      if (roadmap_.edgeState(id) == Roadmap::EdgeState::kBlocked) {
        *slot = EdgeLabel{};
        roadmap_state_[id] = kFine;
        return *slot;
      }
      if (memo_->knownRoadmapEdge(id)) {
        *slot = exactLabel(id, from, to);
        roadmap_state_[id] = kFine;
        return *slot;
      }
    } else {
      auto found = local_labels_.find(id);
      if (found != local_labels_.end()) return found->second.second;
      // Swept by an earlier question (Algorithm 1 asks again after each
      // removal): exact at once, no search round spent finding that out.
      if (knownLocally(id, from, to)) {
        auto& entry = local_labels_[id];
        entry = {kFine, exactLabel(id, from, to)};
        return entry.second;
      }
      if (approachKnown(id)) {  // a goal asked before, its lift not yet
        auto& entry = local_labels_[id];
        entry = {kApproachOnly, approachLabel(id, from, to)};
        return entry.second;
      }
      slot = &local_labels_[id].second;
      local_labels_[id].first = kCoarse;
    }
    const auto& a = vertexLabel(from);
    const auto& b = vertexLabel(to);
    *slot = EdgeLabel{};
    if (a && b) {
      slot->valid = true;
      slot->obstacles = *a;
      slot->obstacles |= *b;
    }
    if (id >= roadmap_.edgeCount() && slot->valid && !approaches_.count(id)) addPartial(id, from, to);
    return *slot;
  }

  // Whether the straight segment between two vertices is clear of fixed
  // geometry and touches nothing outside `allowed`, at the search's
  // resolution. The sweep, from `b` back, stops at the first sample that
  // says no: a shortcut through clutter is refused within a few checks.
  bool segmentWithin(int a, int b, const ObjectSet& allowed) {
    auto outside = [&](const Contact& sample) { return leaves(sample, allowed); };
    const Contact& at_a = vertexContact(a);
    const Contact& at_b = vertexContact(b);
    if (!memo_->sweepFromEnd(vertex(a), vertex(b), &at_a, &at_b, outside)) return false;
    return !outside(*memo_->knownSegment(vertex(a), vertex(b), kMotionResolution));
  }
  // Whether the edge, as far as its label is known, may not be crossed or
  // adds an object outside `allowed`.
  bool grows(int id, int from, int to, const ObjectSet& allowed) {
    const EdgeLabel& label = edgeLabel(id, from, to);
    return !label.valid || !label.obstacles.isSubsetOf(allowed);
  }

  // Sweeps a local edge from its end nearer the goal (`to`) and stops at the
  // first sample that adds to `allowed` (the path's obstacles as the search
  // found them) or forbids the edge. In clutter that sample is a few steps
  // from the goal's end, and the search, sent another way, seldom comes back
  // for the rest; what was swept keeps the edge's bound tighter meanwhile.
  // True when the path's obstacles grow.
  bool refineWithin(int id, int from, int to, const ObjectSet& allowed) {
    if (id >= roadmap_.edgeCount() && !approaches_.count(id)) {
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
    if (on_roadmap && !roadmap_state_.empty() && roadmap_state_[id] != kUnknown) {
      switch (roadmap_shape_[id]) {
        case kNoObjects: return {true, nullptr};
        case kSomeObjects: return {true, &roadmap_labels_[id].obstacles};
        case kCrossingForbidden: return {false, nullptr};
        default: break;
      }
    }
    const EdgeLabel& label = edgeLabel(id, from, to);
    const bool touches = label.valid && !label.obstacles.empty();
    if (on_roadmap) roadmap_shape_[id] = !label.valid ? kCrossingForbidden : touches ? kSomeObjects : kNoObjects;
    return {label.valid, touches ? &label.obstacles : nullptr};
  }

  // Lower bounds on what the last edge into each goal adds, as far as the
  // labels are known now, without the supersets: whatever the way to a
  // goal, its obstacles include one of these. They make the search's
  // heuristic on the number of removals.
  std::vector<ObjectSet> terminalBounds() {
    std::vector<ObjectSet> bounds;
    for (const TerminalEdge& edge : terminal_edges_) {
      const EdgeLabel& label = edgeLabel(edge.id, edge.from, edge.terminal);
      if (!label.valid) continue;
      bool covered = false;
      for (auto kept = bounds.begin(); kept != bounds.end() && !covered;) {
        if (kept->isSubsetOf(label.obstacles)) covered = true;
        else if (label.obstacles.isSubsetOf(*kept)) kept = bounds.erase(kept);
        else ++kept;
      }
      if (!covered) bounds.push_back(label.obstacles);
    }
    return bounds;
  }

  // Sweeps the last edge into the goal whose bound is the smallest, until
  // that smallest is exact: a goal then never looks cheaper to the search
  // than its approach and lift make it. Each sweep is one the search would
  // otherwise have made a round at a time, one goal per round.
  void refineCheapestTerminals() {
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

  // Whether every sweep the local edge's label needs is in the memo.
  bool knownLocally(int id, int from, int to) const {
    if (auto approach = approaches_.find(id); approach != approaches_.end())
      return approachKnown(id) && approach->second.lift.known();
    return memo_->knownSegment(vertex(from), vertex(to), kMotionResolution) != nullptr;
  }
  // Whether a goal's approach is swept (its lift may not be).
  bool approachKnown(int id) const {
    auto approach = approaches_.find(id);
    if (approach == approaches_.end()) return false;
    const std::vector<Eigen::VectorXd>& way = *approach->second.way;
    if (way.empty()) return false;
    for (std::size_t i = 0; i + 1 < way.size(); ++i)
      if (!memo_->knownSegment(way[i], way[i + 1], kMotionResolution)) return false;
    return true;
  }

  bool refined(int id) const {
    if (id < roadmap_.edgeCount())
      return (!roadmap_state_.empty() && roadmap_state_[id] == kFine) || memo_->knownRoadmapEdge(id) != nullptr;
    auto found = local_labels_.find(id);
    return found != local_labels_.end() && found->second.first == kFine;
  }

  // Makes the edge's label more exact by a step. A goal's last edge takes
  // two: its approach, then its lift, the costlier (the object in the
  // hand), which a goal whose approach already makes it dearer than another
  // goal's bound is never asked.
  void refineStep(int id, int from, int to) {
    if (!approaches_.count(id)) {
      refine(id, from, to);
      return;
    }
    edgeLabel(id, from, to);  // the entry exists
    changed_.push_back(id);
    auto& entry = local_labels_[id];
    if (entry.first == kCoarse) entry = {kApproachOnly, approachLabel(id, from, to)};
    else entry = {kFine, exactLabel(id, from, to)};
  }

  // Sweeps the edge; true when that changed its label.
  bool refine(int id, int from, int to) {
    const EdgeLabel before = edgeLabel(id, from, to);  // a copy: the slot is overwritten below
    EdgeLabel label = exactLabel(id, from, to);
    const bool changed = label.valid != before.valid || (label.valid && label.obstacles != before.obstacles);
    if (changed) changed_.push_back(id);
    if (id < roadmap_.edgeCount()) {
      roadmap_labels_[id] = std::move(label);
      roadmap_state_[id] = kFine;
      roadmap_shape_[id] = kShapeUnknown;
    } else {
      local_labels_[id] = {kFine, std::move(label)};
    }
    return changed;
  }

  // The edge's label from its sweeps (made now if the memo lacks them),
  // with what a final check found sweeping it more finely, once it has.
  EdgeLabel exactLabel(int id, int from, int to) {
    EdgeLabel label;
    if (id < roadmap_.edgeCount()) {
      label = fromContact(labelFor(memo_->roadmapEdge(id, from, to), query_, false));
      addDense(&label, vertex(from), vertex(to), false);
    } else if (auto approach = approaches_.find(id); approach != approaches_.end()) {
      label = approachLabel(id, from, to);
      if (label.valid) {
        if (auto lifted = approach->second.lift.label()) {
          if (query_.present) *lifted &= *query_.present;
          label.obstacles |= *lifted;
        } else {
          label.valid = false;
        }
      }
    } else {
      const Contact* known = memo_->knownSegment(vertex(from), vertex(to), kMotionResolution);
      const Contact& swept =
          known ? *known
                : memo_->segment(vertex(from), vertex(to), kMotionResolution, &vertexContact(from), &vertexContact(to));
      label = fromContact(labelFor(swept, query_, false));
      addDense(&label, vertex(from), vertex(to), false);
    }
    return label;
  }

  // A goal's last edge without its lift: the approach's sweeps (made now if
  // the memo lacks them), a lower bound on the whole.
  EdgeLabel approachLabel(int id, int from, int to) {
    const Approach& approach = approaches_.at(id);
    if (approach.way->empty() && !approach.make()) return EdgeLabel{};  // no straight line in
    EdgeLabel label;
    label.valid = true;
    const std::vector<Eigen::VectorXd>& way = *approach.way;
    // The waypoints once each: every one but the ends begins one segment
    // and ends another.
    auto at = [&](std::size_t i) -> const Contact& {
      return i == 0 ? vertexContact(from) : i + 1 == way.size() ? vertexContact(to) : memo_->configuration(way[i]);
    };
    for (std::size_t i = 0; i + 1 < way.size() && label.valid; ++i) {
      // A segment in the memo needs no contact at its waypoints (asking
      // for one would check it).
      const Contact* known = memo_->knownSegment(way[i], way[i + 1], kMotionResolution);
      const Contact& swept = known ? *known : memo_->segment(way[i], way[i + 1], kMotionResolution, &at(i), &at(i + 1));
      const auto part = labelFor(swept, query_, true);
      if (part) label.obstacles |= *part;
      else label.valid = false;
      addDense(&label, way[i], way[i + 1], true);
    }
    return label;
  }

  // Forgets an edge's label: what it is made of changed (a lift checked
  // again, a denser sweep in the memo). The next use derives it anew.
  void relabel(int id) {
    changed_.push_back(id);
    if (id < roadmap_.edgeCount()) {
      if (!roadmap_state_.empty()) roadmap_state_[id] = kUnknown, roadmap_shape_[id] = kShapeUnknown;
    } else {
      local_labels_.erase(id);
    }
  }

  // Strikes an edge out for this query: it failed the dense check.
  void forbid(int id) {
    changed_.push_back(id);
    if (id < roadmap_.edgeCount()) {
      if (roadmap_state_.empty()) {
        roadmap_state_.assign(roadmap_.edgeCount(), kUnknown);
        roadmap_shape_.assign(roadmap_.edgeCount(), kShapeUnknown);
        roadmap_labels_.resize(roadmap_.edgeCount());
      }
      roadmap_labels_[id] = EdgeLabel{};
      roadmap_state_[id] = kFine;
      roadmap_shape_[id] = kShapeUnknown;
    } else {
      local_labels_[id] = {kFine, EdgeLabel{}};
    }
  }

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
  void addDense(EdgeLabel* label, const Eigen::VectorXd& a, const Eigen::VectorXd& b, bool hand_may_touch) const {
    if (!label->valid) return;
    const Contact* dense = memo_->knownSegment(a, b, kDenseResolution);
    if (!dense) return;
    const auto part = labelFor(*dense, query_, hand_may_touch);
    if (part) label->obstacles |= *part;
    else *label = EdgeLabel{};
  }
  // Whether a sample away from the goal's hand (the target untouchable)
  // may not be crossed or touches an object outside `allowed`.
  bool leaves(const Contact& sample, const ObjectSet& allowed) const {
    const auto label = labelFor(sample, query_, false);
    return !label || !label->isSubsetOf(allowed);
  }
  // A local edge swept in part: its bound holds what was swept, and is
  // exact when that already forbids the edge for this query.
  void addPartial(int id, int from, int to) {
    const Contact* partial = memo_->partialSegment(vertex(from), vertex(to));
    if (!partial) return;
    auto& entry = local_labels_[id];
    const auto seen = labelFor(*partial, query_, false);
    if (!seen) entry = {kFine, EdgeLabel{}};
    else entry.second.obstacles |= *seen;
  }
  static EdgeLabel fromContact(std::optional<ObjectSet> derived) {
    EdgeLabel label;
    label.valid = derived.has_value();
    if (derived) label.obstacles = std::move(*derived);
    return label;
  }
  void addLocalEdge(int a, int b, int id, double length, bool both_ways) {
    auto attach = [&](int from, int to) {
      if (from < roadmap_.vertexCount()) roadmap_links_[from].push_back(LocalEdge{to, id, length});
      else local_adjacency_[from - roadmap_.vertexCount()].push_back(LocalEdge{to, id, length});
    };
    attach(a, b);
    if (both_ways) attach(b, a);
  }

  const Roadmap& roadmap_;
  MinRemovalPlanner::ContactMemo* memo_;
  RobotCheckOptions query_;
  std::vector<Eigen::VectorXd> local_vertices_;
  std::vector<std::vector<LocalEdge>> local_adjacency_;
  std::vector<char> proven_valid_;  // per local vertex
  std::unordered_map<int, std::vector<LocalEdge>> roadmap_links_;
  std::unordered_map<int, Approach> approaches_;
  std::vector<int> terminal_flags_;  // per local vertex: a goal's terminal (its edge's place, plus one), or 0
  struct TerminalEdge {
    int from, terminal, id;
  };
  std::vector<TerminalEdge> terminal_edges_;
  // kApproachOnly: a goal's last edge with its approach swept and its lift
  // not yet, a lower bound like kCoarse.
  enum : char { kUnknown = 0, kCoarse = 1, kFine = 2, kApproachOnly = 3 };
  std::vector<char> roadmap_state_;
  enum : char { kShapeUnknown = 0, kNoObjects = 1, kSomeObjects = 2, kCrossingForbidden = 3 };
  std::vector<char> roadmap_shape_;  // per roadmap edge, read where roadmap_state_ is known
  std::vector<EdgeLabel> roadmap_labels_;
  std::unordered_map<int, std::pair<char, EdgeLabel>> local_labels_;
  std::vector<std::optional<ObjectSet>> vertex_labels_;
  std::vector<char> vertex_known_;
  std::vector<double> heuristic_;
  std::vector<int> changed_;
  int next_edge_id_ = std::numeric_limits<int>::max() / 2;  // above every roadmap edge id
};

}  // namespace

MinRemovalPlanner::MinRemovalPlanner(const Cell& cell, const CollisionWorld& world, MinRemovalOptions options)
    : cell_(cell), world_(world), options_(options), roadmaps_(cell.robots.size()), memos_(cell.robots.size()) {
  for (const RobotModel& robot : cell.robots) ik_.push_back(makeInverseKinematics(robot.chain));
}

MinRemovalPlanner::~MinRemovalPlanner() = default;

std::shared_ptr<const Roadmap> MinRemovalPlanner::roadmap(int robot, bool* built) {
  if (built) *built = false;
  if (!roadmaps_.at(robot)) {
    std::vector<const SceneObject*> fixed;
    for (const SceneObject& object : cell_.fixed) fixed.push_back(&object);
    for (int i = 0; i < world_.objectCount(); ++i)
      if (!world_.object(i).movable) fixed.push_back(&world_.object(i));
    std::uint64_t digest = roadmapDigest(cell_.robots[robot], fixed);
    if (world_.parksOtherRobots()) {  // the other arms at home are fixed too
      detail::Fnv1a parked;
      parked.add(&digest, sizeof digest);
      for (std::size_t o = 0; o < cell_.robots.size(); ++o) {
        if (static_cast<int>(o) == robot) continue;
        const RobotModel& other = cell_.robots[o];
        parked.add(other.urdf);
        parked.add(other.X_WB.matrix().data(), sizeof(double) * 16);
        parked.add(other.home.data(), sizeof(double) * static_cast<std::size_t>(other.home.size()));
        for (const CollisionBody& body : other.bodies) parked.add(&body.X_FS, sizeof body.X_FS);
      }
      digest = parked.value();
    }
    roadmaps_[robot] = cachedRoadmap(digest, world_, robot, cell_.robots[robot], options_.roadmap, built);
    memos_[robot] = std::make_unique<ContactMemo>(world_, robot, *roadmaps_[robot]);
  }
  return roadmaps_[robot];
}

namespace {

constexpr int kBridgedGoals = 6;          // goals nearest the start that get a bridge
constexpr int kLooseBound = 2;           // objects a goal's swept last edge adds beyond its bound
constexpr int kVerifyAttempts = 20;       // searches again after the dense check changed a label
constexpr double kBridgeSeconds = 0.05;   // per bridge

// Adds RRT-Connect paths (clear of fixed geometry, never touching the
// target) from the start to the goals nearest it as chains of local
// vertices: completeness where the roadmap has a gap the growth missed.
void bridgeToGoals(SearchGraph& graph, int start, const std::vector<int>& anchors,
                   const std::vector<Eigen::VectorXd>& goals, const MotionRequest& request,
                   const Termination& termination, MinRemovalPlanner::ContactMemo& memo, const KinematicChain& chain,
                   const RobotCheckOptions& options, MotionResult* result) {
  RrtConnectBridge bridge(
      chain,
      [&](const Eigen::VectorXd& q) {
        return labelFor(memo.segment(q, q, kMotionResolution), options, false).has_value();
      },
      request.seed);
  std::vector<std::size_t> order(goals.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (goals[a] - request.start).norm() < (goals[b] - request.start).norm();
  });
  for (std::size_t k = 0; k < order.size() && k < static_cast<std::size_t>(kBridgedGoals); ++k) {
    const auto path = bridge.connect(request.start, goals[order[k]], kBridgeSeconds, termination);
    if (!path) continue;
    int previous = start;
    for (std::size_t i = 1; i + 1 < path->size(); ++i) {
      const int v = graph.addVertex((*path)[i]);
      graph.link(previous, v);
      previous = v;
    }
    graph.link(previous, anchors[order[k] + 1]);  // anchors: the start, then each goal's pre-grasp
  }
  result->stats.validity_checks += bridge.checks();
}

}  // namespace

MotionResult MinRemovalPlanner::plan(const MotionRequest& request, const Termination& termination) {
  const auto started = std::chrono::steady_clock::now();
  validateMotionRequest(request, cell_, world_);
  if (termination.shouldStop()) {
    MotionResult stopped;
    stopped.status = MotionStatus::kTimeLimit;
    return stopped;
  }
  const RobotModel& model = cell_.robots[request.robot];
  const std::shared_ptr<const Roadmap> map = roadmap(request.robot);
  ContactMemo& memo = *memos_[request.robot];
  const long checks_before = memo.checks();

  MotionResult result;
  result.obstacles = ObjectSet(world_.objectCount());
  RobotCheckOptions options;
  options.present = request.present;
  options.grasp_object = request.object;
  long lift_checks = 0;
  auto finish = [&](MotionStatus status) {
    result.status = status;
    result.stats.validity_checks += memo.checks() - checks_before + lift_checks;
    result.stats.time_s = secondsSince(started);
    return result;
  };

  auto& cached = goal_cache_[{request.robot, request.object}];
  if (cached.grasps.size() != request.grasps.size() || cached.set.goals.empty() ||
      !std::equal(cached.grasps.begin(), cached.grasps.end(), request.grasps.begin(), [](const Grasp& a, const Grasp& b) {
        return a.X_OG.isApprox(b.X_OG, 0.0) && a.X_OPre.isApprox(b.X_OPre, 0.0);
      })) {
    cached.grasps = request.grasps;
    GraspGoalOptions lazy_and_listed;
    lazy_and_listed.lines = false;
    lazy_and_listed.list_removable = true;
    cached.set = computeGraspGoals(world_, request.robot, model, *ik_[request.robot], world_.object(request.object),
                                   request.object, request.grasps, nullptr, lazy_and_listed);
    cached.no_approach.assign(cached.set.goals.size(), 0);
    cached.lifts.assign(cached.set.goals.size(), std::nullopt);
    cached.lift_dense.assign(cached.set.goals.size(), 0);
    cached.pre_neighbours.clear();
    for (const GraspGoal& goal : cached.set.goals)
      cached.pre_neighbours.push_back(map->nearest(goal.q_pre, options_.goal_neighbours));
    result.stats.validity_checks += cached.set.checks;
    for (const GraspGoal& goal : cached.set.goals) {  // labelled by the checks that found them
      if (!goal.listed) continue;
      memo.learnConfiguration(goal.q_pre, goal.at_pre, request.object);
      memo.learnConfiguration(goal.q_grasp, goal.at_grasp, request.object);
    }
  }
  const GraspGoalSet& goals = cached.set;
  auto& lifts = cached.lifts;
  result.stats.goals = static_cast<int>(goals.goals.size());
  if (goals.goals.empty()) return finish(MotionStatus::kUnreachable);

  // Labels of segments and paths for this query, from the memo.
  auto segmentLabel = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution, bool hand_may_touch) {
    return labelFor(memo.segment(a, b, resolution), options, hand_may_touch);
  };
  auto pathLabel = [&](const std::vector<Eigen::VectorXd>& path, double resolution,
                       bool hand_may_touch) -> std::optional<ObjectSet> {
    ObjectSet all(world_.objectCount());
    if (path.size() == 1) return segmentLabel(path[0], path[0], resolution, hand_may_touch);
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const auto part = segmentLabel(path[i], path[i + 1], resolution, hand_may_touch);
      if (!part) return std::nullopt;
      all |= *part;
    }
    return all;
  };

  const auto at_start = segmentLabel(request.start, request.start, kMotionResolution, false);
  if (!at_start) return finish(MotionStatus::kBlockedByFixed);

  SearchGraph graph(*map, &memo, options);
  const int start = graph.addVertex(request.start);
  graph.linkToRoadmap(start, options_.start_neighbours);
  std::vector<Eigen::VectorXd> goal_configurations;
  std::vector<int> anchors = {start};  // the query's own vertices grown samples link to
  std::unordered_map<int, int> goal_of_terminal;
  for (std::size_t g = 0; g < goals.goals.size(); ++g) {
    const int pre = graph.addVertex(goals.goals[g].q_pre, /*proven_valid=*/true);  // checked with the goal
    anchors.push_back(pre);
    graph.linkTo(pre, cached.pre_neighbours[g]);
    graph.link(start, pre);  // often the direct way is free
    // Made and checked when the search first labels the goal's last edge:
    // most goals are never the answer's.
    auto lift = [this, &request, &model, &lifts, &lift_checks, g, &cached]() -> std::optional<ObjectSet> {
      if (!lifts[g]) {
        GraspGoal& goal = cached.set.goals[g];
        if (goal.lift.empty() && !planLift(model, *ik_[request.robot], &goal)) {
          lifts[g].emplace(std::nullopt);  // no straight lift from this grasp
        } else {
          long checks = 0;
          lifts[g] = checkLift(world_, request.robot, model, world_.object(request.object), request.object, goal,
                               kMotionResolution, &checks);
          lift_checks += checks;
        }
      }
      return *lifts[g];
    };
    auto known = [&lifts, g] { return lifts[g].has_value(); };
    auto approach = [this, &request, &model, &cached, g] {
      GraspGoal& goal = cached.set.goals[g];
      if (!goal.approach.empty()) return true;
      if (cached.no_approach[g]) return false;
      const bool made = planApproach(model, *ik_[request.robot], world_.object(request.object),
                                     cached.grasps[goal.grasp], &goal);
      cached.no_approach[g] = made ? 0 : 1;
      return made;
    };
    const GraspGoal& goal = goals.goals[g];
    goal_of_terminal[graph.addTerminal(pre, goal.q_grasp, {&goal.approach, approach, {known, lift}})] =
        static_cast<int>(g);
    goal_configurations.push_back(goals.goals[g].q_pre);
  }

  int removable = 0;
  for (int i = 0; i < world_.objectCount(); ++i) removable += world_.object(i).movable ? 1 : 0;
  bool exact = removable <= options_.removable_limit;
  std::mt19937_64 rng(request.seed);
  SearchResult found;
  std::optional<LabelSearch<SearchGraph>> search;
  bool repair = false;  // the last round's search stands but for the edges it found changed
  int relabels = 0;  // searches run again because the dense check added objects
  bool bridged = false;
  int round = 0;
  for (int attempt = 0;; ++attempt) {
  for (;; ++round) {
    if (repair && exact && options_.repair_search) {
      search->repair(graph.takeChangedEdges());
      ++result.stats.repaired_searches;
    } else {
      graph.takeChangedEdges();
      search.emplace(graph, start, *at_start,
                     [&](int v) { return graph.distanceToGoals(v, goal_configurations); }, exact,
                     options_.max_labels);
    }
    repair = false;
    found = search->run(termination);
    ++result.stats.searches;
    if (found.outcome == SearchOutcome::kOverBudget) {
      // A repaired search holds what earlier rounds dominated: a new one
      // may fit the budget. Only a new one over it gives way to greedy.
      if (!search->repaired()) exact = false;
      --round;
      continue;
    }
    if (found.outcome == SearchOutcome::kFound) {
      // What an edge of the path adds as the graph knows it now (-1: may not be crossed).
      auto adds = [&](std::size_t e) {
        const auto view = graph.edgeView(found.edges[e], found.vertices[e], found.vertices[e + 1]);
        return !view.valid ? -1 : view.obstacles ? view.obstacles->size() : 0;
      };
      // Sweep the path's unknown edges from the goal back and stop at the
      // first that adds an object beyond the path's set (or forbids it); the
      // search then runs again, and a path whose edges all keep within its
      // set is the answer (labels only grow: it is still the fewest). The
      // goal's end is where the clutter is, and a grown edge sends the
      // search another way, where sweeping the rest of this path would
      // often be wasted.
      bool grew = false;
      for (std::size_t e = found.edges.size(); e-- > 0 && !grew;) {
        if (graph.refined(found.edges[e])) continue;
        if (e + 1 < found.edges.size()) {
          grew = graph.refineWithin(found.edges[e], found.vertices[e], found.vertices[e + 1], found.obstacles);
          continue;
        }
        // The goal's last edge: its approach, then (if the path is still the
        // fewest) its lift.
        const int bound = adds(e);
        while (!grew && !graph.refined(found.edges[e])) {
          graph.refineStep(found.edges[e], found.vertices[e], found.vertices[e + 1]);
          grew = graph.grows(found.edges[e], found.vertices[e], found.vertices[e + 1], found.obstacles);
        }
        if (!grew) continue;
        // The goal's approach and lift held two objects or more beyond its
        // bound (or cannot be used): in clutter the other goals' bounds are
        // as loose, so make them exact now rather than one search round each.
        const int swept = adds(e);
        if (swept < 0 || swept - bound >= kLooseBound) graph.refineCheapestTerminals();
      }
      if (grew) {
        --round;
        repair = true;
        continue;
      }
      break;
    }
    if (found.outcome != SearchOutcome::kExhausted) break;
    if (round == options_.grow_rounds && !bridged) {
      // Growing did not reach a goal either: throw RRT-Connect bridges from
      // the start to the nearest goals and search once more over them.
      bridged = true;
      bridgeToGoals(graph, start, anchors, goal_configurations, request, termination, memo, model.chain, options,
                    &result);
      continue;
    }
    if (round >= options_.grow_rounds) break;
    // The roadmap reaches no goal: grow it around the goals (and the start).
    // Narrow passages first: the valid neighbourhood of a goal in a slot is
    // small, so start close and widen each round.
    std::normal_distribution<double> offset(0.0, 0.1 * (1 << round));
    const auto& joints = model.chain.joints();
    std::vector<Eigen::VectorXd> centres = goal_configurations;
    centres.push_back(request.start);
    std::vector<int> added;
    for (const auto& centre : centres) {
      for (int s = 0; s < options_.grow_samples; ++s) {
        Eigen::VectorXd q = centre;
        for (int i = 0; i < q.size(); ++i) q[i] = std::clamp(q[i] + offset(rng), joints[i].lower, joints[i].upper);
        if (memo.segment(q, q, kMotionResolution).valid) added.push_back(graph.addVertex(q));
      }
    }
    for (std::size_t a = 0; a < added.size(); ++a) {
      graph.linkToRoadmap(added[a], options_.start_neighbours);
      for (std::size_t b = a + 1; b < added.size(); ++b)
        if ((graph.vertex(added[a]) - graph.vertex(added[b])).norm() < 1.0) graph.link(added[a], added[b]);
    }
    for (int anchor : anchors) {
      for (int a : added)
        if ((graph.vertex(anchor) - graph.vertex(a)).norm() < 1.0) graph.link(anchor, a);
    }
  }
  result.stats.paths = 1;  // one query, one path: what Table I counts
  result.mode = exact ? "exact" : "greedy";
  if (found.outcome == SearchOutcome::kStopped) return finish(MotionStatus::kTimeLimit);
  if (found.outcome != SearchOutcome::kFound) return finish(MotionStatus::kBlockedByFixed);

  const GraspGoal& goal = goals.goals[goal_of_terminal.at(found.vertices.back())];
  std::vector<Eigen::VectorXd> path;
  for (std::size_t i = 0; i + 1 < found.vertices.size(); ++i) path.push_back(graph.vertex(found.vertices[i]));
  ObjectSet obstacles = found.obstacles;
  // Shortened first, greedily, without adding any object to SO: from each
  // kept waypoint a jump to the farthest one a straight segment reaches
  // within the path's set, checked at the dense resolution. The edges it
  // jumps over are not in the answer, and need no dense check below.
  std::vector<std::size_t> kept = {0};  // indices into `path`
  for (std::size_t from = 0; from + 1 < path.size();) {
    std::size_t to = path.size() - 1;
    for (; to > from + 1; --to) {
      // The dense sweep would fail where the search's does.
      if (!graph.segmentWithin(found.vertices[from], found.vertices[to], found.obstacles)) continue;
      const auto direct = segmentLabel(path[from], path[to], kDenseResolution, false);
      if (direct && direct->isSubsetOf(found.obstacles)) break;
    }
    kept.push_back(to);
    from = to;
  }
  // The final check, twice as fine as the search's, of the path's edges
  // the shortcut kept: an edge or approach that clips something fixed
  // between the search's steps is struck out for this query; one that
  // touches more than the search knew gets the denser label (the memo
  // keeps the sweep). Either way the search runs again, so the answer
  // stays the fewest over what was checked densely.
  int failed_edge = -1;
  bool grew = false;
  // The edge `e` of the path learns what its dense sweep found, even where
  // the path already has it from another edge; the search reruns only if
  // the path's own set grew.
  auto learn = [&](std::size_t e, const ObjectSet& dense) {
    const auto known = graph.edgeView(found.edges[e], found.vertices[e], found.vertices[e + 1]);
    if (known.obstacles ? !dense.isSubsetOf(*known.obstacles) : !dense.empty()) graph.relabel(found.edges[e]);
    if (!dense.isSubsetOf(obstacles)) {
      obstacles |= dense;
      grew = true;
    }
  };
  for (std::size_t k = 0; k + 1 < kept.size() && failed_edge < 0; ++k) {
    const std::size_t i = kept[k];
    if (kept[k + 1] != i + 1) continue;  // a jump, checked densely already
    const auto dense = segmentLabel(path[i], path[i + 1], kDenseResolution, false);
    if (dense) learn(i, *dense);
    else failed_edge = found.edges[i];
  }
  const auto approach = pathLabel(goal.approach, kDenseResolution, true);
  if (failed_edge < 0 && !approach) failed_edge = found.edges.back();
  if (failed_edge >= 0) {
    if (attempt >= kVerifyAttempts) return finish(MotionStatus::kBlockedByFixed);
    graph.forbid(failed_edge);
    continue;
  }
  learn(found.edges.size() - 1, *approach);
  if (grew && relabels < kVerifyAttempts) {  // its own budget: running out of it costs optimality, not the path
    ++relabels;
    --attempt;
    continue;
  }
  {
    // The lift too, as finely as the approach: the search labelled it at
    // its own resolution. What the dense check adds goes into the goal's
    // lift label, for this search and every later question.
    const std::size_t g = static_cast<std::size_t>(goal_of_terminal.at(found.vertices.back()));
    if (!cached.lift_dense[g]) {
      cached.lift_dense[g] = 1;
      long checks = 0;
      std::optional<ObjectSet> dense = checkLift(world_, request.robot, model, world_.object(request.object),
                                                 request.object, goal, kDenseResolution, &checks);
      lift_checks += checks;
      std::optional<ObjectSet> merged;
      if (dense && lifts[g] && *lifts[g]) {
        merged = **lifts[g];
        *merged |= *dense;
      }
      if (!merged || *merged != **lifts[g]) {
        lifts[g] = merged;
        graph.relabel(found.edges.back());
        if (attempt < kVerifyAttempts) continue;
        if (!merged) return finish(MotionStatus::kBlockedByFixed);
        // Out of attempts: the path stands, with the denser lift's objects.
      }
    }
    if (!lifts[g] || !*lifts[g]) return finish(MotionStatus::kBlockedByFixed);  // never chosen so
    ObjectSet lifted = **lifts[g];
    if (request.present) lifted &= *request.present;
    obstacles |= lifted;
  }
  std::vector<Eigen::VectorXd> shortened;
  for (std::size_t k : kept) shortened.push_back(path[k]);
  result.path = std::move(shortened);
  result.approach_start = static_cast<int>(result.path.size()) - 1;
  result.path.insert(result.path.end(), goal.approach.begin() + 1, goal.approach.end());
  result.lift = goal.lift;
  result.obstacles = obstacles;
  result.grasp = goal.grasp;
  result.optimal = exact && obstacles == found.obstacles;
  return finish(MotionStatus::kFound);
  }
}

const char* motionStatusName(MotionStatus status) {
  switch (status) {
    case MotionStatus::kFound: return "found";
    case MotionStatus::kUnreachable: return "unreachable";
    case MotionStatus::kBlockedByFixed: return "blocked_by_fixed";
    case MotionStatus::kTimeLimit: return "time_limit";
  }
  return "unknown";
}

}  // namespace reachgraph
