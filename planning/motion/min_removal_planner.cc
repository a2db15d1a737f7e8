#include "planning/motion/min_removal_planner.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <random>
#include <unordered_map>
#include <utility>

#include "planning/detail/digest_builder.h"
#include "planning/detail/seconds_since.h"
#include "planning/motion/detail/contact_memo.h"
#include "planning/motion/detail/label_search.h"
#include "planning/motion/detail/roadmap_growth.h"
#include "planning/motion/detail/search_graph.h"
#include "planning/motion/path_checks.h"
#include "planning/robot/robot_digest.h"
#include "planning/stage_times.h"

namespace reachgraph {

using detail::Contact;
using detail::ContactMemo;
using detail::LabelSearch;
using detail::SearchGraph;
using detail::SearchOutcome;
using detail::SearchResult;
using detail::secondsSince;

MinRemovalPlanner::MinRemovalPlanner(const Cell& cell, const CollisionWorld& world,
                                     MinRemovalOptions options, PlanningCaches& caches)
    : cell_(cell),
      world_(world),
      options_(options),
      caches_(caches),
      roadmaps_(cell.robots.size()),
      goal_cache_(cell.robots.size()),
      growth_(cell.robots.size()),
      memos_(cell.robots.size()),
      edge_labels_(cell.robots.size()) {
  for (const RobotModel& robot : cell.robots) {
    kinematics_.emplace_back(robot.chain, IkOptions{}, &caches.kinematics);
    label_storage_.push_back(std::make_unique<detail::LabelStorage>());
  }
}

MinRemovalPlanner::~MinRemovalPlanner() = default;

std::shared_ptr<const Roadmap> MinRemovalPlanner::roadmap(int robot, bool* built) {
  if (built) *built = false;
  if (!roadmaps_.at(robot)) {
    std::vector<const SceneObject*> fixed;
    for (const SceneObject& object : cell_.fixed) fixed.push_back(&object);
    for (int i = 0; i < world_.objectCount(); ++i)
      if (!world_.object(i).movable) fixed.push_back(&world_.object(i));
    Digest256 digest = roadmapDigest(cell_.robots[robot], fixed);
    if (world_.parksOtherRobots()) {  // the other arms at home are fixed too: all of each counts
      detail::DigestBuilder parked;
      parked.add(digest);
      for (std::size_t o = 0; o < cell_.robots.size(); ++o) {
        if (static_cast<int>(o) == robot) continue;
        const RobotModel& other = cell_.robots[o];
        parked.add(robotDigest(other));  // its URDF, chain and every body's shape, size and mesh
        parked.add(other.X_WB);
        parked.add(other.home.data(), sizeof(double) * static_cast<std::size_t>(other.home.size()));
      }
      digest = parked.value();
    }
    std::shared_ptr<const Roadmap> made =
        caches_.roadmaps.get(digest, world_, robot, cell_.robots[robot], options_.roadmap, built);
    const std::lock_guard<std::mutex> lock(roadmaps_mutex_);
    roadmaps_[robot] = std::move(made);
    memos_[robot] = std::make_unique<ContactMemo>(world_, robot, *roadmaps_[robot]);
    edge_labels_[robot] = std::make_unique<detail::RoadmapEdgeLabels>();
  }
  return roadmaps_[robot];
}

namespace {

constexpr int kLooseBound = 2;       // objects a goal's swept last edge adds beyond its bound
constexpr int kVerifyAttempts = 20;  // searches again after the dense check changed a label

}  // namespace

bool MinRemovalPlanner::keptGoalValidity(const Roadmap& map, int robot, const Eigen::VectorXd& q,
                                         long* checks) const {
  if (const std::optional<bool> kept = map.keptValidity(q)) return *kept;
  RobotCheckOptions fixed_and_self;
  fixed_and_self.list_removable = false;
  const bool valid = world_.checkRobot(robot, q, fixed_and_self).valid();
  ++*checks;
  map.keepValidity(q, valid);
  return valid;
}

MinRemovalPlanner::CachedGoals& MinRemovalPlanner::goalsFor(const MotionRequest& request,
                                                            const Roadmap& map,
                                                            detail::ContactMemo& memo,
                                                            long* validity_checks) {
  const RobotModel& model = cell_.robots[request.robot];
  CachedGoals& cached = goal_cache_[request.robot][request.object];
  if (cached.grasps.size() != request.grasps.size() || cached.set.goals.empty() ||
      !std::equal(cached.grasps.begin(), cached.grasps.end(), request.grasps.begin(),
                  [](const Grasp& a, const Grasp& b) {
                    return a.X_OG.isApprox(b.X_OG, 0.0) && a.X_OPre.isApprox(b.X_OPre, 0.0);
                  })) {
    const StageScope stage(Stage::kGraspGoals);
    cached.grasps = request.grasps;
    GraspGoalOptions lazy;
    lazy.lines = false;
    // Each end as the world would answer it, from what is kept: its
    // validity by the roadmap (fixed geometry and the arm itself), what it
    // touches of each removable object (the target too) by the memo and the
    // roadmap's per-object contacts, which also labels it for the search.
    // The same goals again, from this request or a later one on the same
    // table, cost no check.
    long checked = 0;
    const int target = request.object;
    lazy.check = [&](const Eigen::VectorXd& q) {
      RobotContacts contacts;
      if (!keptGoalValidity(map, request.robot, q, &checked)) {
        contacts.fixed = true;  // or itself: only valid() is read
        return contacts;
      }
      const detail::Contact& touched = memo.configuration(q, /*proven_valid=*/true);
      contacts.removable_by_hand = touched.by_hand;
      contacts.removable_by_arm = touched.by_arm;
      contacts.grasp_object_by_hand = touched.by_hand.contains(target);
      contacts.grasp_object_by_arm = touched.by_arm.contains(target);
      contacts.removable_by_hand.erase(target);
      contacts.removable_by_arm.erase(target);
      contacts.removable = contacts.removable_by_hand;
      contacts.removable |= contacts.removable_by_arm;
      return contacts;
    };
    cached.set = computeGraspGoals(world_, request.robot, model, kinematics_[request.robot],
                                   world_.object(request.object), request.object, request.grasps,
                                   nullptr, lazy);
    cached.no_approach.assign(cached.set.goals.size(), 0);
    cached.lifts.assign(cached.set.goals.size(), std::nullopt);
    cached.lift_dense.assign(cached.set.goals.size(), 0);
    cached.pre_neighbours.clear();
    for (const GraspGoal& goal : cached.set.goals)
      cached.pre_neighbours.push_back(map.keptNearest(goal.q_pre, options_.goal_neighbours));
    *validity_checks += checked;  // the memo counts its own
  }
  return cached;
}

std::optional<long> MinRemovalPlanner::prepareChecked(const MotionRequest& request,
                                                      const std::function<bool()>& stop) {
  std::shared_ptr<const Roadmap> map;
  const ContactMemo* memo = nullptr;
  {
    const std::lock_guard<std::mutex> lock(roadmaps_mutex_);
    map = roadmaps_[request.robot];
    memo = memos_[request.robot].get();  // made with the roadmap, never replaced
  }
  if (!map) return std::nullopt;  // the arm's first question builds or loads it
  const StageScope stage(Stage::kWorkAhead);
  long checked = 0;
  GraspGoalOptions ahead;
  ahead.lines = false;
  ahead.stop = stop;
  // As goalsFor's check asks: validity, kept with the roadmap, then for a
  // valid configuration what it touches of the removable objects, kept in
  // the roadmap's per-object tables, where the question's memo finds it. A
  // pre-grasp is made here for every valid grasp, also one whose arm the
  // question will find touching the target, which only fills the caches
  // the more.
  ahead.check = [&](const Eigen::VectorXd& q) {
    RobotContacts contacts;
    contacts.fixed = !keptGoalValidity(*map, request.robot, q, &checked);
    if (!contacts.fixed && !stop()) checked += memo->prepareConfiguration(q);
    return contacts;
  };
  const GraspGoalSet set = computeGraspGoals(
      world_, request.robot, cell_.robots[request.robot], kinematics_[request.robot],
      world_.object(request.object), request.object, request.grasps, nullptr, ahead);
  for (const GraspGoal& goal : set.goals) {
    if (stop()) break;
    map->keptNearest(goal.q_pre, options_.goal_neighbours);
  }
  return checked;
}

void MinRemovalPlanner::checkRequest(const MotionRequest& request) const {
  validateMotionRequest(request, cell_, world_);
}

MotionResult MinRemovalPlanner::planChecked(const MotionRequest& request,
                                            const Termination& termination) {
  const StageScope question(Stage::kQuestionOther);  // what the stages inside leave
  const auto started = std::chrono::steady_clock::now();
  const RobotModel& model = cell_.robots[request.robot];
  const std::shared_ptr<const Roadmap> map = roadmap(request.robot);
  ContactMemo& memo = *memos_[request.robot];
  const long checks_before = memo.checks();

  MotionResult result;
  result.obstacles = ObjectSet(world_.objectCount());
  RobotCheckOptions options;
  options.present = request.present;
  options.forbidden = request.forbidden;
  options.grasp_object = request.object;
  long lift_checks = 0;
  auto finish = [&](MotionStatus status) {
    result.status = status;
    result.stats.validity_checks += memo.checks() - checks_before + lift_checks;
    result.stats.time_s = secondsSince(started);
    return result;
  };

  CachedGoals& cached = goalsFor(request, *map, memo, &result.stats.validity_checks);
  const GraspGoalSet& goals = cached.set;
  auto& lifts = cached.lifts;
  result.stats.goals = static_cast<int>(goals.goals.size());
  if (goals.goals.empty()) return finish(MotionStatus::kUnreachable);

  // Labels of segments and paths for this query, from the memo.
  auto segmentLabel = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution,
                          bool hand_may_touch) {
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

  SearchGraph graph(*map, &memo, edge_labels_[request.robot].get(), options);
  const int start = graph.addVertex(request.start);
  graph.linkToRoadmap(start, options_.start_neighbours);
  std::vector<Eigen::VectorXd> goal_configurations;
  std::vector<int> anchors = {start};  // the query's own vertices grown samples link to
  std::unordered_map<int, int> goal_of_terminal;
  for (std::size_t g = 0; g < goals.goals.size(); ++g) {
    if (request.graspExcluded(goals.goals[g].grasp)) continue;
    const int pre =
        graph.addVertex(goals.goals[g].q_pre, /*proven_valid=*/true);  // checked with the goal
    anchors.push_back(pre);
    graph.linkTo(pre, cached.pre_neighbours[g]);
    graph.link(start, pre);  // often the direct way is free
    // Made and checked when the search first labels the goal's last edge:
    // most goals are never the answer's.
    auto lift = [this, &request, &model, &lifts, &lift_checks, g, &cached,
                 &memo]() -> std::optional<ObjectSet> {
      if (!lifts[g]) {
        const StageScope stage(Stage::kApproachLift);
        GraspGoal& goal = cached.set.goals[g];
        if (goal.lift.empty() && !planLift(model, kinematics_[request.robot], &goal)) {
          lifts[g].emplace(std::nullopt);  // no straight lift from this grasp
        } else {
          lifts[g] = memo.lift(goal.lift, request.object, kMotionResolution, [&] {
            return checkLift(world_, request.robot, model, world_.object(request.object),
                             request.object, goal, kMotionResolution, &lift_checks);
          });
        }
      }
      return *lifts[g];
    };
    auto known = [&lifts, g] { return lifts[g].has_value(); };
    auto approach = [this, &request, &model, &cached, g] {
      GraspGoal& goal = cached.set.goals[g];
      if (!goal.approach.empty()) return true;
      if (cached.no_approach[g]) return false;
      const StageScope stage(Stage::kApproachLift);
      const bool made =
          planApproach(model, kinematics_[request.robot], world_.object(request.object),
                       cached.grasps[goal.grasp], &goal);
      cached.no_approach[g] = made ? 0 : 1;
      return made;
    };
    const GraspGoal& goal = goals.goals[g];
    goal_of_terminal[graph.addTerminal(
        pre, goal.q_grasp, {&goal.approach, approach, {known, lift}})] = static_cast<int>(g);
    goal_configurations.push_back(goals.goals[g].q_pre);
  }

  int removable = 0;
  for (int i = 0; i < world_.objectCount(); ++i) removable += world_.object(i).movable ? 1 : 0;
  bool exact = removable <= options_.removable_limit;
  std::mt19937_64 rng(request.seed);
  SearchResult found;
  std::optional<LabelSearch<SearchGraph>> search;
  bool repair = false;  // the last round's search stands but for the edges it found changed
  int relabels = 0;     // searches run again because the dense check added objects
  bool bridged = false;
  int round = 0;
  // Whether any terminal can be reached at all over the edges as they are
  // labelled now: where walls (fixed geometry, forbidden objects) cut every
  // way, the label search would exhaust every set of obstacles at every
  // vertex to say the same, and it is the common case of a question asked
  // around dead ends.
  auto reachesTerminal = [&graph, start] {
    std::vector<char> seen(static_cast<std::size_t>(graph.vertexCount()), 0);
    std::vector<int> pending = {start};
    seen[start] = 1;
    while (!pending.empty()) {
      const int v = pending.back();
      pending.pop_back();
      if (graph.isTerminal(v)) return true;
      graph.forEachEdge(v, [&](int w, int id, double) {
        if (seen[w] || !graph.edgeView(id, v, w).valid) return;
        seen[w] = 1;
        pending.push_back(w);
      });
    }
    return false;
  };
  for (int attempt = 0;; ++attempt) {
    for (;; ++round) {
      bool reachable = true;
      if (repair && exact && options_.repair_search) {
        const StageScope stage(Stage::kLabelSearch);
        search->repair(graph.takeChangedEdges());
        ++result.stats.repaired_searches;
      } else {
        const StageScope stage(Stage::kLabelSearch);
        reachable = reachesTerminal();
        graph.takeChangedEdges();
        if (reachable)
          search.emplace(
              graph, start, *at_start,
              [&](int v) { return graph.distanceToGoals(v, goal_configurations); }, exact,
              options_.max_labels, *label_storage_[request.robot]);
      }
      repair = false;
      if (reachable) {
        const StageScope stage(Stage::kLabelSearch);
        found = search->run(termination);
      } else {
        found = SearchResult{};  // exhausted, as the search would have found
      }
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
          const auto view =
              graph.edgeView(found.edges[e], found.vertices[e], found.vertices[e + 1]);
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
            grew = graph.refineWithin(found.edges[e], found.vertices[e], found.vertices[e + 1],
                                      found.obstacles);
            continue;
          }
          // The goal's last edge: its approach, then (if the path is still the
          // fewest) its lift.
          const int bound = adds(e);
          while (!grew && !graph.refined(found.edges[e])) {
            graph.refineStep(found.edges[e], found.vertices[e], found.vertices[e + 1]);
            grew = graph.grows(found.edges[e], found.vertices[e], found.vertices[e + 1],
                               found.obstacles);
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
      if (!graph.anyTerminalCrossable()) break;  // no way in would help: every goal is walled
      if (round == options_.grow_rounds && !bridged) {
        // Growing did not reach a goal either: throw RRT-Connect bridges from
        // the start to the nearest goals and search once more over them.
        bridged = true;
        detail::bridgeToGoals(graph, start, anchors, goal_configurations, request, termination,
                              memo, model.chain, options, &result);
        continue;
      }
      if (round >= options_.grow_rounds) break;
      // The roadmap reaches no goal: grow it around the goals (and the start).
      grow(request, round, goal_configurations, anchors, *map, memo, &graph, &rng);
    }
    result.stats.paths = 1;  // one query, one path: what Table I counts
    result.mode = exact ? SearchMode::kExact : SearchMode::kGreedy;
    if (found.outcome == SearchOutcome::kStopped) return finish(MotionStatus::kTimeLimit);
    if (found.outcome != SearchOutcome::kFound) return finish(MotionStatus::kBlockedByFixed);

    std::optional<StageScope> dense_stage(Stage::kDenseRecheck);  // to the end of this attempt
    const GraspGoal& goal = goals.goals[goal_of_terminal.at(found.vertices.back())];
    std::vector<Eigen::VectorXd> path;
    for (std::size_t i = 0; i + 1 < found.vertices.size(); ++i)
      path.push_back(graph.vertex(found.vertices[i]));
    ObjectSet obstacles = found.obstacles;
    // The way in must not touch the target at all, and sampling can step
    // over a graze: each of its segments is proven clear of it.
    auto clearOfTarget = [&](std::size_t from, std::size_t to) {
      return world_.segmentClearOf(request.robot, path[from], path[to], request.object);
    };
    // Shortened first, greedily, without adding any object to SO: from each
    // kept waypoint a jump to the farthest one a straight segment reaches
    // within the path's set, checked at the dense resolution. The edges it
    // jumps over are not in the answer, and need no dense check below.
    std::vector<std::size_t> kept = {0};  // indices into `path`
    for (std::size_t from = 0; from + 1 < path.size();) {
      std::size_t to = path.size() - 1;
      for (; to > from + 1; --to) {
        // The dense sweep would fail where the search's does.
        if (!graph.segmentWithin(found.vertices[from], found.vertices[to], found.obstacles))
          continue;
        const auto direct = segmentLabel(path[from], path[to], kDenseResolution, false);
        if (direct && direct->isSubsetOf(found.obstacles) && clearOfTarget(from, to)) break;
      }
      kept.push_back(to);
      from = to;
    }
    // The final check, twice as fine as the search's, of the path's edges
    // the shortcut kept: an edge or approach that clips something fixed
    // between the search's steps, or grazes the target, is struck out for
    // this query; one that touches more than the search knew gets the denser
    // label (the memo keeps the sweep). Either way the search runs again, so
    // the answer stays the fewest over what was checked densely.
    int failed_edge = -1;
    bool grew = false;
    // The edge `e` of the path learns what its dense sweep found, even where
    // the path already has it from another edge; the search reruns only if
    // the path's own set grew.
    auto learn = [&](std::size_t e, const ObjectSet& dense) {
      const auto known = graph.edgeView(found.edges[e], found.vertices[e], found.vertices[e + 1]);
      if (known.obstacles ? !dense.isSubsetOf(*known.obstacles) : !dense.empty())
        graph.relabel(found.edges[e]);
      if (!dense.isSubsetOf(obstacles)) {
        obstacles |= dense;
        grew = true;
      }
    };
    for (std::size_t k = 0; k + 1 < kept.size() && failed_edge < 0; ++k) {
      const std::size_t i = kept[k];
      if (kept[k + 1] != i + 1) continue;  // a jump, checked densely already
      const auto dense = segmentLabel(path[i], path[i + 1], kDenseResolution, false);
      if (dense && clearOfTarget(i, i + 1))
        learn(i, *dense);
      else
        failed_edge = found.edges[i];
    }
    std::optional<ObjectSet> approach;
    {
      const StageScope stage(Stage::kApproachLift);
      approach = pathLabel(goal.approach, kDenseResolution, true);
    }
    if (failed_edge < 0 && !approach) failed_edge = found.edges.back();
    if (failed_edge >= 0) {
      if (attempt >= kVerifyAttempts) return finish(MotionStatus::kBlockedByFixed);
      graph.forbid(failed_edge);
      continue;
    }
    learn(found.edges.size() - 1, *approach);
    if (grew &&
        relabels <
            kVerifyAttempts) {  // its own budget: running out of it costs optimality, not the path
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
        const StageScope stage(Stage::kApproachLift);
        std::optional<ObjectSet> dense =
            memo.lift(goal.lift, request.object, kDenseResolution, [&] {
              return checkLift(world_, request.robot, model, world_.object(request.object),
                               request.object, goal, kDenseResolution, &lift_checks);
            });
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
      const std::optional<ObjectSet> lifted = request.obstaclesAmong(**lifts[g]);
      if (!lifted) return finish(MotionStatus::kBlockedByFixed);
      obstacles |= *lifted;
    }
    std::vector<Eigen::VectorXd> shortened;
    shortened.reserve(kept.size());
    for (std::size_t k : kept) shortened.push_back(path[k]);
    result.path = MotionPath::through(std::move(shortened), goal.approach, goal.lift);
    result.obstacles = obstacles;
    result.grasp = goal.grasp;
    result.optimal = exact && obstacles == found.obstacles;
    return finish(MotionStatus::kFound);
  }
}

const char* motionStatusName(MotionStatus status) {
  switch (status) {
    case MotionStatus::kFound:
      return "found";
    case MotionStatus::kUnreachable:
      return "unreachable";
    case MotionStatus::kBlockedByFixed:
      return "blocked_by_fixed";
    case MotionStatus::kTimeLimit:
      return "time_limit";
  }
  return "unknown";
}

}  // namespace reachgraph
