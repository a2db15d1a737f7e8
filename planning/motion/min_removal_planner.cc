#include "planning/motion/min_removal_planner.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>
#include <queue>
#include <random>
#include <unordered_map>

#include "planning/motion/grasp_goals.h"
#include "planning/motion/path_checks.h"
#include "planning/motion/path_shortcut.h"

namespace reachgraph {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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

// A search label: one way to reach `vertex`, carrying the obstacles on it.
struct Label {
  int vertex = 0;
  int parent = -1;
  int via_edge = -1;  // the edge from the parent
  double length = 0.0;
  ObjectSet obstacles;
  int size = 0;
  bool dead = false;
};

struct QueueEntry {
  int size;
  double f;  // length so far plus the distance to the nearest goal
  int label;
  bool operator>(const QueueEntry& other) const {
    if (size != other.size) return size > other.size;
    if (f != other.f) return f > other.f;
    return label > other.label;  // deterministic among equals
  }
};

// The roadmap plus this request's own vertices (start, goals, grown samples)
// and the lazily computed labels of every edge the search touched.
class SearchGraph {
 public:
  using Contact = MinRemovalPlanner::Contact;

  SearchGraph(const Roadmap& roadmap, const CollisionWorld& world, int robot, const RobotCheckOptions& options,
              MinRemovalPlanner::ContactCache* cache)
      : roadmap_(roadmap), world_(world), robot_(robot), options_(options), cache_(cache) {
    untargeted_.grasp_object = -1;
    untargeted_.present = nullptr;
    if (cache_->vertices.size() < static_cast<std::size_t>(roadmap_.vertexCount())) {
      cache_->vertices.resize(roadmap_.vertexCount());
      cache_->vertex_known.resize(roadmap_.vertexCount(), 0);
    }
  }

  int addVertex(const Eigen::VectorXd& q) {
    local_vertices_.push_back(q);
    local_adjacency_.emplace_back();
    return roadmap_.vertexCount() + static_cast<int>(local_vertices_.size()) - 1;
  }
  // A terminal: reached from `from` through a fixed waypoint path (the approach).
  int addTerminal(int from, const std::vector<Eigen::VectorXd>* approach) {
    const int terminal = addVertex(approach->back());
    const int id = next_edge_id_++;
    approaches_[id] = approach;
    terminals_.emplace(terminal, true);
    addLocalEdge(from, terminal, id, pathLength(*approach), /*both_ways=*/false);
    return terminal;
  }
  void link(int a, int b) {
    addLocalEdge(a, b, next_edge_id_++, (vertex(a) - vertex(b)).norm(), true);
  }
  void linkToRoadmap(int local, int count) {
    for (int v : roadmap_.nearest(vertex(local), count)) link(local, v);
  }

  const Eigen::VectorXd& vertex(int v) const {
    return v < roadmap_.vertexCount() ? roadmap_.vertex(v) : local_vertices_[v - roadmap_.vertexCount()];
  }
  bool isTerminal(int v) const { return terminals_.count(v) > 0; }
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

  // What a vertex touches; nullopt when the arm cannot be there (fixed,
  // itself, or the target by anything but the hand at a terminal).
  const std::optional<ObjectSet>& vertexLabel(int v) {
    if (static_cast<int>(vertex_labels_.size()) < vertexCount()) {
      vertex_labels_.resize(vertexCount());
      vertex_known_.resize(vertexCount(), 0);
    }
    if (vertex_known_[v]) return vertex_labels_[v];
    vertex_known_[v] = 1;
    if (v < roadmap_.vertexCount()) {
      if (!cache_->vertex_known[v]) {
        const RobotContacts contacts = world_.checkRobot(robot_, vertex(v), untargeted_);
        ++checks_;
        cache_->vertices[v] = Contact{contacts.valid(), contacts.removable_by_hand, contacts.removable_by_arm};
        cache_->vertex_known[v] = 1;
      }
      vertex_labels_[v] = forThisQuery(cache_->vertices[v], /*hand_may_touch=*/false);
      return vertex_labels_[v];
    }
    const RobotContacts contacts = world_.checkRobot(robot_, vertex(v), options_);
    ++checks_;
    const bool target_ok = !contacts.grasp_object_by_arm && (isTerminal(v) || !contacts.grasp_object_by_hand);
    if (contacts.valid() && target_ok) vertex_labels_[v] = contacts.removable;
    return vertex_labels_[v];
  }

  // The edge's label as far as it is known: swept at the motion resolution
  // once refined, else the union of its ends' labels, which can only grow
  // when refined. A search on these is a lower bound; a path whose edges are
  // all refined is exact.
  EdgeLabel edgeLabel(int id, int from, int to) {
    auto fine = fine_labels_.find(id);
    if (fine != fine_labels_.end()) return fine->second;
    EdgeLabel label;
    if (id < roadmap_.edgeCount() && roadmap_.edgeState(id) == Roadmap::EdgeState::kBlocked) return label;
    if (id < roadmap_.edgeCount()) {
      // Swept by an earlier query of this planner: exact already.
      auto cached = cache_->edges.find(id);
      if (cached != cache_->edges.end()) {
        const std::optional<ObjectSet> derived = forThisQuery(cached->second, false);
        label.valid = derived.has_value();
        if (derived) label.obstacles = *derived;
        return label;
      }
    }
    const auto& a = vertexLabel(from);
    const auto& b = vertexLabel(to);
    if (!a || !b) return label;
    label.valid = true;
    label.obstacles = *a;
    label.obstacles |= *b;
    return label;
  }

  bool refined(int id) const {
    return fine_labels_.count(id) > 0 || (id < roadmap_.edgeCount() && cache_->edges.count(id) > 0);
  }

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

  // Sweeps the edge; true when that changed its label. Roadmap edges blocked
  // by fixed geometry are remembered in the shared roadmap.
  bool refine(int id, int from, int to) {
    const EdgeLabel before = edgeLabel(id, from, to);
    EdgeLabel label;
    if (id < roadmap_.edgeCount()) {
      auto cached = cache_->edges.find(id);
      if (cached == cache_->edges.end()) {
        const SegmentCheck check = checkSegment(world_, robot_, vertex(from), vertex(to), untargeted_,
                                                GraspObjectRule::kUntouchable, kMotionResolution);
        checks_ += check.checks;
        roadmap_.setEdgeState(id, check.valid ? Roadmap::EdgeState::kFree : Roadmap::EdgeState::kBlocked);
        cached = cache_->edges.emplace(id, Contact{check.valid, check.by_hand, check.by_arm}).first;
      }
      const std::optional<ObjectSet> derived = forThisQuery(cached->second, false);
      label.valid = derived.has_value();
      if (derived) label.obstacles = *derived;
    } else {
      SegmentCheck check;
      auto approach = approaches_.find(id);
      if (approach != approaches_.end()) {
        check = checkPath(world_, robot_, *approach->second, options_, GraspObjectRule::kHandOnly, kMotionResolution);
      } else {
        check = checkSegment(world_, robot_, vertex(from), vertex(to), options_, GraspObjectRule::kUntouchable,
                             kMotionResolution);
      }
      checks_ += check.checks;
      label.valid = check.valid;
      label.obstacles = std::move(check.obstacles);
    }
    const bool changed = label.valid != before.valid || (label.valid && label.obstacles != before.obstacles);
    fine_labels_[id] = std::move(label);
    return changed;
  }

  long checks() const { return checks_; }

 private:
  // A cached contact as this query sees it: only objects still present, the
  // target never an obstacle, and touching the target disqualifies.
  std::optional<ObjectSet> forThisQuery(const Contact& contact, bool hand_may_touch) const {
    const int target = options_.grasp_object;
    if (!contact.valid || contact.by_arm.contains(target) || (!hand_may_touch && contact.by_hand.contains(target)))
      return std::nullopt;
    ObjectSet label = contact.by_arm;
    label |= contact.by_hand;
    if (options_.present) label &= *options_.present;
    label.erase(target);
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
  const CollisionWorld& world_;
  int robot_;
  RobotCheckOptions options_;
  RobotCheckOptions untargeted_;  // every object present, no target: what the cache holds
  MinRemovalPlanner::ContactCache* cache_;
  std::vector<Eigen::VectorXd> local_vertices_;
  std::vector<std::vector<LocalEdge>> local_adjacency_;
  std::unordered_map<int, std::vector<LocalEdge>> roadmap_links_;
  std::unordered_map<int, const std::vector<Eigen::VectorXd>*> approaches_;
  std::unordered_map<int, bool> terminals_;  // few: one per goal
  std::unordered_map<int, EdgeLabel> fine_labels_;
  std::vector<double> heuristic_;
  std::vector<std::optional<ObjectSet>> vertex_labels_;
  std::vector<char> vertex_known_;
  int next_edge_id_ = std::numeric_limits<int>::max() / 2;  // above every roadmap edge id
  long checks_ = 0;
};

enum class SearchOutcome { kFound, kExhausted, kStopped, kOverBudget };

struct SearchResult {
  SearchOutcome outcome = SearchOutcome::kExhausted;
  std::vector<int> vertices;  // start ... terminal
  std::vector<int> edges;     // the edge into each vertex after the start
  ObjectSet obstacles;
};

SearchResult search(SearchGraph& graph, int start, const ObjectSet& start_obstacles,
                    const std::vector<Eigen::VectorXd>& goal_configurations, bool exact, std::size_t max_labels,
                    const Termination& termination) {
  auto heuristic = [&](int v) { return graph.distanceToGoals(v, goal_configurations); };
  std::vector<Label> labels;
  std::vector<std::vector<int>> at_vertex(graph.vertexCount());
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<QueueEntry>> open;
  labels.push_back(Label{start, -1, -1, 0.0, start_obstacles, start_obstacles.size(), false});
  at_vertex[start].push_back(0);
  open.push(QueueEntry{labels[0].size, heuristic(start), 0});
  long pops = 0;
  SearchResult result;
  while (!open.empty()) {
    if ((++pops & 63) == 0 && termination.shouldStop()) {
      result.outcome = SearchOutcome::kStopped;
      return result;
    }
    if (exact && labels.size() > max_labels) {
      result.outcome = SearchOutcome::kOverBudget;
      return result;
    }
    const int current = open.top().label;
    open.pop();
    if (labels[current].dead) continue;
    const int v = labels[current].vertex;
    if (graph.isTerminal(v)) {
      result.outcome = SearchOutcome::kFound;
      result.obstacles = labels[current].obstacles;
      for (int l = current; l >= 0; l = labels[l].parent) {
        result.vertices.push_back(labels[l].vertex);
        if (labels[l].via_edge >= 0) result.edges.push_back(labels[l].via_edge);
      }
      std::reverse(result.vertices.begin(), result.vertices.end());
      std::reverse(result.edges.begin(), result.edges.end());
      return result;
    }
    graph.forEachEdge(v, [&](int w, int id, double length) {
      const EdgeLabel edge = graph.edgeLabel(id, v, w);
      if (!edge.valid) return;
      ObjectSet obstacles = labels[current].obstacles;
      obstacles |= edge.obstacles;
      const double total = labels[current].length + length;
      const int size = obstacles.size();
      std::vector<int>& here = at_vertex[w];
      // A subset of obstacles dominates whatever its length: every way on
      // from here costs it no more removals. Equal sets compare by length.
      auto dominates = [](const ObjectSet& a, double a_length, int a_size, const ObjectSet& b, double b_length,
                          int b_size) {
        if (!a.isSubsetOf(b)) return false;
        return a_size < b_size || a_length <= b_length;
      };
      for (int other : here) {
        const Label& old = labels[other];
        if (old.dead) continue;
        if (exact ? dominates(old.obstacles, old.length, old.size, obstacles, total, size)
                  : (old.size < size || (old.size == size && old.length <= total)))
          return;
      }
      for (int other : here) {
        Label& old = labels[other];
        if (!old.dead && (!exact || dominates(obstacles, total, size, old.obstacles, old.length, old.size)))
          old.dead = true;
      }
      labels.push_back(Label{w, current, id, total, std::move(obstacles), size, false});
      const int index = static_cast<int>(labels.size()) - 1;
      here.push_back(index);
      open.push(QueueEntry{size, total + heuristic(w), index});
    });
  }
  return result;
}

}  // namespace

MinRemovalPlanner::MinRemovalPlanner(const Cell& cell, const CollisionWorld& world, MinRemovalOptions options)
    : cell_(cell), world_(world), options_(options), roadmaps_(cell.robots.size()),
      contact_caches_(cell.robots.size()) {
  for (const RobotModel& robot : cell.robots) ik_.push_back(makeInverseKinematics(robot.chain));
}

std::shared_ptr<const Roadmap> MinRemovalPlanner::roadmap(int robot, bool* built) {
  if (built) *built = false;
  if (!roadmaps_.at(robot)) {
    std::vector<const SceneObject*> fixed;
    for (const SceneObject& object : cell_.fixed) fixed.push_back(&object);
    for (int i = 0; i < world_.objectCount(); ++i)
      if (!world_.object(i).movable) fixed.push_back(&world_.object(i));
    const std::uint64_t digest = roadmapDigest(cell_.robots[robot], fixed);
    roadmaps_[robot] = cachedRoadmap(digest, world_, robot, cell_.robots[robot], options_.roadmap, built);
  }
  return roadmaps_[robot];
}

MotionResult MinRemovalPlanner::plan(const MotionRequest& request, const Termination& termination) {
  const auto started = std::chrono::steady_clock::now();
  validateMotionRequest(request, cell_, world_);
  const RobotModel& model = cell_.robots[request.robot];
  if (termination.shouldStop()) {
    MotionResult stopped;
    stopped.status = MotionStatus::kTimeLimit;
    return stopped;
  }

  MotionResult result;
  result.obstacles = ObjectSet(world_.objectCount());
  RobotCheckOptions options;
  options.present = request.present;
  options.grasp_object = request.object;

  auto& cached = goal_cache_[{request.robot, request.object}];
  if (cached.first.size() != request.grasps.size() || cached.second.goals.empty() ||
      !std::equal(cached.first.begin(), cached.first.end(), request.grasps.begin(), [](const Grasp& a, const Grasp& b) {
        return a.X_OG.isApprox(b.X_OG, 0.0) && a.X_OPre.isApprox(b.X_OPre, 0.0);
      })) {
    cached.first = request.grasps;
    cached.second = computeGraspGoals(world_, request.robot, model, *ik_[request.robot], world_.object(request.object),
                                      request.object, request.grasps, nullptr);
    result.stats.validity_checks += cached.second.checks;
  }
  const GraspGoalSet& goals = cached.second;
  result.stats.goals = static_cast<int>(goals.goals.size());
  auto finish = [&](MotionStatus status) {
    result.status = status;
    result.stats.time_s = secondsSince(started);
    return result;
  };
  if (goals.goals.empty()) return finish(MotionStatus::kUnreachable);

  const SegmentCheck at_start = checkSegment(world_, request.robot, request.start, request.start, options,
                                             GraspObjectRule::kUntouchable, kMotionResolution);
  result.stats.validity_checks += at_start.checks;
  if (!at_start.valid) return finish(MotionStatus::kBlockedByFixed);

  const std::shared_ptr<const Roadmap> map = roadmap(request.robot);
  SearchGraph graph(*map, world_, request.robot, options, &contact_caches_[request.robot]);
  const int start = graph.addVertex(request.start);
  graph.linkToRoadmap(start, options_.goal_neighbours);
  std::vector<Eigen::VectorXd> goal_configurations;
  std::vector<int> anchors = {start};  // the request's own vertices grown samples link to
  std::unordered_map<int, int> goal_of_terminal;
  for (std::size_t g = 0; g < goals.goals.size(); ++g) {
    const int pre = graph.addVertex(goals.goals[g].q_pre);
    anchors.push_back(pre);
    graph.linkToRoadmap(pre, options_.goal_neighbours);
    graph.link(start, pre);  // often the direct way is free
    goal_of_terminal[graph.addTerminal(pre, &goals.goals[g].approach)] = static_cast<int>(g);
    goal_configurations.push_back(goals.goals[g].q_pre);
  }

  int removable = 0;
  for (int i = 0; i < world_.objectCount(); ++i) removable += world_.object(i).movable ? 1 : 0;
  bool exact = removable <= options_.removable_limit;
  std::mt19937_64 rng(request.seed);
  SearchResult found;
  for (int round = 0;; ++round) {
    found = search(graph, start, at_start.obstacles, goal_configurations, exact, options_.max_labels, termination);
    ++result.stats.searches;
    if (found.outcome == SearchOutcome::kOverBudget) {
      exact = false;
      --round;
      continue;
    }
    if (found.outcome == SearchOutcome::kFound) {
      // Sweep the path's edges; search again until none of them changes.
      bool changed = false;
      for (std::size_t e = 0; e < found.edges.size(); ++e) {
        if (!graph.refined(found.edges[e]))
          changed = graph.refine(found.edges[e], found.vertices[e], found.vertices[e + 1]) || changed;
      }
      if (changed) {
        --round;
        continue;
      }
      break;
    }
    if (found.outcome != SearchOutcome::kExhausted || round >= options_.grow_rounds) break;
    // The roadmap reaches no goal: grow it around the goals (and the start).
    // Narrow passages first: the valid neighbourhood of a goal in a slot is
    // small, so start close and widen each round.
    std::normal_distribution<double> offset(0.0, 0.1 * (1 << round));
    const auto& joints = model.chain.joints();
    const ObjectSet none(world_.objectCount());
    RobotCheckOptions fixed_only = options;
    fixed_only.present = &none;
    std::vector<Eigen::VectorXd> centres = goal_configurations;
    centres.push_back(request.start);
    std::vector<int> added;
    for (const auto& centre : centres) {
      for (int s = 0; s < options_.grow_samples; ++s) {
        Eigen::VectorXd q = centre;
        for (int i = 0; i < q.size(); ++i) q[i] = std::clamp(q[i] + offset(rng), joints[i].lower, joints[i].upper);
        ++result.stats.validity_checks;
        if (world_.checkRobot(request.robot, q, fixed_only).valid()) added.push_back(graph.addVertex(q));
      }
    }
    for (std::size_t a = 0; a < added.size(); ++a) {
      graph.linkToRoadmap(added[a], options_.goal_neighbours);
      for (std::size_t b = a + 1; b < added.size(); ++b)
        if ((graph.vertex(added[a]) - graph.vertex(added[b])).norm() < 1.0) graph.link(added[a], added[b]);
    }
    for (int anchor : anchors) {
      for (int a : added)
        if ((graph.vertex(anchor) - graph.vertex(a)).norm() < 1.0) graph.link(anchor, a);
    }
  }
  result.stats.validity_checks += graph.checks();
  result.stats.paths = 1;  // one query, one path: what Table I counts
  result.mode = exact ? "exact" : "greedy";
  if (found.outcome == SearchOutcome::kStopped) return finish(MotionStatus::kTimeLimit);
  if (found.outcome != SearchOutcome::kFound) return finish(MotionStatus::kBlockedByFixed);

  const GraspGoal& goal = goals.goals[goal_of_terminal.at(found.vertices.back())];
  std::vector<Eigen::VectorXd> path;
  for (std::size_t i = 0; i + 1 < found.vertices.size(); ++i) path.push_back(graph.vertex(found.vertices[i]));
  ObjectSet obstacles = found.obstacles;
  // Shorten without adding any object to SO; keep the search's path if the
  // shorter one fails the dense check.
  std::vector<Eigen::VectorXd> shortened = path;
  result.stats.validity_checks += shortcutPath(world_, request.robot, options, obstacles, &shortened);
  SegmentCheck dense = checkPath(world_, request.robot, shortened, options, GraspObjectRule::kUntouchable,
                                 kDenseResolution, &obstacles);
  result.stats.validity_checks += dense.checks;
  if (!dense.valid) {
    shortened = path;
    dense = checkPath(world_, request.robot, shortened, options, GraspObjectRule::kUntouchable, kDenseResolution);
    result.stats.validity_checks += dense.checks;
    if (!dense.valid) return finish(MotionStatus::kBlockedByFixed);
    obstacles |= dense.obstacles;
  }
  const SegmentCheck approach = checkPath(world_, request.robot, goal.approach, options, GraspObjectRule::kHandOnly,
                                          kDenseResolution);
  result.stats.validity_checks += approach.checks;
  if (!approach.valid) return finish(MotionStatus::kBlockedByFixed);
  obstacles |= approach.obstacles;
  result.path = std::move(shortened);
  result.path.insert(result.path.end(), goal.approach.begin() + 1, goal.approach.end());
  result.obstacles = obstacles;
  result.grasp = goal.grasp;
  result.optimal = exact && obstacles == found.obstacles;
  return finish(MotionStatus::kFound);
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
