#include "planning/motion/detail/search_graph.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <tuple>
#include <vector>

#include "planning/motion/detail/contact_memo.h"
#include "planning/motion/detail/roadmap_edge_labels.h"
#include "planning/robot/builtin_cells.h"
#include "tests/planning/probe_scene.h"

#include <Eigen/Core>
#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

using detail::ContactMemo;
using detail::EdgeLabel;
using detail::RoadmapEdgeLabels;
using detail::SearchGraph;

using testing::setOf;

// The probe scene, its contacts checked, with a memo of R1's sweeps on it.
struct Scene : testing::ProbeScene {
  Scene() { requireContacts(); }
  ContactMemo memo{world, 0, *roadmap};
};

using Edges = std::vector<std::tuple<int, int, double>>;  // (other end, id, length)

Edges edgesOf(const SearchGraph& graph, int v, bool into = false) {
  Edges out;
  auto visit = [&](int to, int id, double length) { out.emplace_back(to, id, length); };
  into ? graph.forEachEdgeInto(v, visit) : graph.forEachEdge(v, visit);
  return out;
}

// The id of the edge from `a` to `b`.
int edgeBetween(const SearchGraph& graph, int a, int b) {
  for (const auto& [to, id, length] : edgesOf(graph, a))
    if (to == b) return id;
  FAIL("no edge " << a << " -> " << b);
  return -1;
}

RobotCheckOptions asking(const ObjectSet* forbidden, int target = -1) {
  RobotCheckOptions options;
  options.forbidden = forbidden;
  options.grasp_object = target;
  return options;
}

// One query's graph on the scene's memo, with its own edge labels.
struct Query {
  explicit Query(Scene& on, const RobotCheckOptions& options = {})
      : scene(on), graph(*on.roadmap, &on.memo, &labels, options) {}
  struct Edge {
    int from, to, id;
  };
  // A local edge between two new vertices, the arm at these pans.
  Edge link(double from_pan, double to_pan) {
    const int from = graph.addVertex(scene.at(from_pan)), to = graph.addVertex(scene.at(to_pan));
    graph.link(from, to);
    return {from, to, edgeBetween(graph, from, to)};
  }
  const EdgeLabel& label(const Edge& e) { return graph.edgeLabel(e.id, e.from, e.to); }
  // What the search's inner loop reads of it: nullopt where it may not be crossed.
  std::optional<ObjectSet> view(const Edge& e) {
    const SearchGraph::EdgeView seen = graph.edgeView(e.id, e.from, e.to);
    if (!seen.valid) return std::nullopt;
    return seen.obstacles ? *seen.obstacles : setOf({});
  }
  void refine(const Edge& e) { graph.refine(e.id, e.from, e.to); }
  const EdgeLabel& into(int pre, int terminal) {
    return graph.edgeLabel(edgeBetween(graph, pre, terminal), pre, terminal);
  }
  Scene& scene;
  RoadmapEdgeLabels labels;
  SearchGraph graph;
};

// A goal's last edge as the planner gives it: its waypoints (given, or made
// on demand from `line`; none: no straight line in) and what its lift touches.
struct Goal {
  std::vector<Eigen::VectorXd> way, line;
  std::optional<ObjectSet> lifted = setOf({});
  int makes = 0, lifts = 0;
  SearchGraph::Approach approach() {
    return {&way,
            [this] { return ++makes, way = line, !line.empty(); },
            {[this] { return lifts > 0; }, [this] { return ++lifts, lifted; }}};
  }
};

TEST_CASE("an edge not swept is labelled by its ends and refined by its sweep, never smaller",
          "[search_graph]") {
  Scene scene;
  Query query(scene);
  SearchGraph& graph = query.graph;
  const Query::Edge ab = query.link(0.0, 1.2);
  const EdgeLabel coarse = query.label(ab);
  CHECK(*graph.vertexLabel(ab.from) == setOf({Scene::kA}));
  CHECK(*graph.vertexLabel(ab.to) == setOf({Scene::kB}));
  CHECK(coarse.valid);
  CHECK(coarse.obstacles == setOf({Scene::kA, Scene::kB}));
  CHECK_FALSE(graph.refined(ab.id));
  CHECK(scene.memo.knownSegment(scene.at(0.0), scene.at(1.2), kMotionResolution) == nullptr);
  const long before = scene.memo.checks();
  query.refine(ab);
  // The ends' contacts are the vertices' labels: only the samples between are checked.
  CHECK(scene.memo.checks() - before ==
        segmentSteps(scene.at(0.0), scene.at(1.2), kMotionResolution) - 1);
  CHECK(graph.refined(ab.id));
  CHECK(coarse.obstacles.isSubsetOf(query.label(ab).obstacles));
  CHECK(query.label(ab).obstacles == scene.sweep(scene.at(0.0), scene.at(1.2)).obstacles);
  CHECK(query.label(ab).obstacles == setOf({Scene::kA, Scene::kB, Scene::kC}));
  // Ends that touch nothing, a sweep over A.
  const Query::Edge over = query.link(-0.3, 0.3);
  CHECK(query.label(over).obstacles.empty());
  query.refine(over);
  CHECK(query.label(over).obstacles == setOf({Scene::kA}));
  // Roadmap edges alike: the bound of their ends, then the roadmap's sweep.
  const Roadmap& roadmap = *scene.roadmap;
  for (const RoadmapEdge& edge : roadmap.edges(0)) {
    const EdgeLabel bound = graph.edgeLabel(edge.id, 0, edge.to);
    REQUIRE(bound.valid);  // roadmap vertices are valid
    ObjectSet ends = *graph.vertexLabel(0);
    ends |= *graph.vertexLabel(edge.to);
    CHECK(bound.obstacles == ends);
    graph.refine(edge.id, 0, edge.to);
    const EdgeLabel& swept = graph.edgeLabel(edge.id, 0, edge.to);
    const SegmentCheck world = scene.sweep(roadmap.vertex(0), roadmap.vertex(edge.to));
    CHECK(swept.valid == world.valid);
    if (swept.valid) CHECK(bound.obstacles.isSubsetOf(swept.obstacles));
    if (swept.valid) CHECK(swept.obstacles == world.obstacles);
  }
  // The next query on the same memo knows both at once, without a check.
  const long checks = scene.memo.checks();
  Query next(scene);
  const Query::Edge again = next.link(0.0, 1.2);
  CHECK(next.label(again).obstacles == setOf({Scene::kA, Scene::kB, Scene::kC}));
  CHECK(next.graph.refined(again.id));
  for (const RoadmapEdge& edge : roadmap.edges(0))  // free or blocked, as swept before
    CHECK(next.graph.edgeView(edge.id, 0, edge.to).valid ==
          graph.edgeLabel(edge.id, 0, edge.to).valid);
  CHECK(scene.memo.checks() == checks);
}

TEST_CASE("a forbidden object walls an edge whose sweep touches it, open without it",
          "[search_graph]") {
  Scene scene;
  const ObjectSet forbid_c = setOf({Scene::kC});
  Query walled(scene, asking(&forbid_c));
  const Query::Edge ab = walled.link(0.0, 1.2);
  CHECK(walled.view(ab) == setOf({Scene::kA, Scene::kB}));  // its ends do not touch C: a bound
  walled.refine(ab);
  CHECK_FALSE(walled.view(ab).has_value());
  // An edge away from C is not walled.
  const Query::Edge over_a = walled.link(-0.3, 0.3);
  walled.refine(over_a);
  CHECK(walled.view(over_a) == setOf({Scene::kA}));
  // The same edge in a query that may pass through C.
  Query open(scene);
  CHECK(open.view(open.link(0.0, 1.2)) == setOf({Scene::kA, Scene::kB, Scene::kC}));
  // Forbidding an end's object walls the edge before any sweep.
  const ObjectSet forbid_a = setOf({Scene::kA});
  Query at_end(scene, asking(&forbid_a));
  const Query::Edge from_a = at_end.link(0.0, 0.9);
  CHECK_FALSE(at_end.graph.vertexLabel(from_a.from).has_value());
  const long checks = scene.memo.checks();
  CHECK_FALSE(at_end.view(from_a).has_value());
  CHECK(scene.memo.checks() == checks + 1);  // the other end's contact, no sweep
}

TEST_CASE("the target is never an obstacle: the hand may touch it at its goal, the arm nowhere",
          "[search_graph]") {
  Scene scene;
  Query query(scene, asking(nullptr, Scene::kT));
  SearchGraph& graph = query.graph;
  // Away from its goal the hand may not touch the target.
  const Query::Edge into_t = query.link(-0.3, -0.6);
  CHECK_FALSE(graph.vertexLabel(into_t.to).has_value());
  query.refine(into_t);
  CHECK_FALSE(query.label(into_t).valid);
  // At its goal, at the end of the approach, it may.
  Goal goal;
  goal.way = {scene.at(-0.3), scene.at(-0.6)};
  const int pre = graph.addVertex(scene.at(-0.3), /*proven_valid=*/true);
  const int terminal = graph.addTerminal(pre, scene.at(-0.6), goal.approach());
  CHECK(graph.vertexLabel(terminal) == setOf({}));
  const int last = edgeBetween(graph, pre, terminal);
  while (!graph.refined(last)) graph.refineStep(last, pre, terminal);
  CHECK(query.into(pre, terminal).valid);
  CHECK(query.into(pre, terminal).obstacles == setOf({}));  // T not among them
  CHECK(goal.lifts == 1);
  // With A the target, the arm's touch walls every edge over it.
  Query grasping_a(scene, asking(nullptr, Scene::kA));
  const Query::Edge over_a = grasping_a.link(-0.3, 0.3);
  grasping_a.refine(over_a);
  CHECK_FALSE(grasping_a.view(over_a).has_value());
  CHECK_FALSE(grasping_a.graph.vertexLabel(grasping_a.graph.addVertex(scene.at(0.0))));
  // Without a target the same sweep is an obstacle like any other.
  Query none(scene);
  CHECK(none.label(none.link(-0.3, 0.3)).obstacles == setOf({Scene::kA}));
}

TEST_CASE("local edges run both ways, a terminal's edge only into the terminal", "[search_graph]") {
  Scene scene;
  Query query(scene);
  SearchGraph& graph = query.graph;
  const Roadmap& roadmap = *scene.roadmap;
  CHECK(graph.vertexCount() == roadmap.vertexCount());
  const Eigen::VectorXd q = scene.at(-0.3);
  const int local = graph.addVertex(q);
  CHECK(local == roadmap.vertexCount());
  CHECK(graph.vertex(local) == q);
  graph.linkToRoadmap(local, 3);
  const std::vector<int> nearest = roadmap.nearest(q, 3);
  const Edges out = edgesOf(graph, local);
  REQUIRE(out.size() == nearest.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto& [to, id, length] = out[i];
    CHECK(to == nearest[i]);
    CHECK(id >= roadmap.edgeCount());
    CHECK(length == Approx((q - roadmap.vertex(to)).norm()));
    const Edges back = edgesOf(graph, to);  // the roadmap's own, then this one
    CHECK(back.size() == roadmap.edges(to).size() + 1);
    CHECK(std::count(back.begin(), back.end(), std::make_tuple(local, id, length)) == 1);
    CHECK(edgesOf(graph, to, /*into=*/true) == back);
  }
  const int other = graph.addVertex(scene.at(0.3));
  graph.link(local, other);
  const int id = edgeBetween(graph, local, other);
  const Edges to_local = {{local, id, (scene.at(0.3) - q).norm()}};
  CHECK(edgeBetween(graph, other, local) == id);
  CHECK(edgesOf(graph, other) == to_local);
  Goal goal;
  goal.way = {scene.at(0.3), scene.at(0.9)};
  const int terminal = graph.addTerminal(other, scene.at(0.9), goal.approach());
  CHECK(graph.isTerminal(terminal));
  CHECK_FALSE(graph.isTerminal(other));
  CHECK_FALSE(graph.isTerminal(0));
  CHECK(graph.vertexCount() == roadmap.vertexCount() + 3);
  const int last = edgeBetween(graph, other, terminal);
  CHECK(edgesOf(graph, terminal).empty());  // no way back out of a goal
  const Edges from_pre = {{other, last, (scene.at(0.9) - scene.at(0.3)).norm()}};
  CHECK(edgesOf(graph, terminal, /*into=*/true) == from_pre);
  CHECK(edgesOf(graph, other, /*into=*/true) == to_local);  // not the goal's last edge
  CHECK(goal.makes + goal.lifts == 0);                      // nothing asked of the goal yet
}

TEST_CASE("takeChangedEdges gives the edges whose labels changed since it was asked, then none",
          "[search_graph]") {
  Scene scene;
  Query query(scene);
  SearchGraph& graph = query.graph;
  const Query::Edge grows = query.link(0.0, 1.2), over_a = query.link(-0.3, 0.3);
  const Query::Edge clear = query.link(0.3, 0.35);
  REQUIRE(scene.sweep(scene.at(0.3), scene.at(0.35)).obstacles.empty());
  CHECK(graph.takeChangedEdges().empty());
  for (const Query::Edge& edge : {grows, over_a, clear}) {
    query.label(edge);  // the bound first, as the search reads it
    query.refine(edge);
  }
  std::vector<int> changed = graph.takeChangedEdges();
  std::sort(changed.begin(), changed.end());
  CHECK(changed == std::vector<int>{grows.id, over_a.id});  // `clear` swept as its ends said
  CHECK(graph.takeChangedEdges().empty());
  query.refine(grows);  // already exact
  CHECK(graph.takeChangedEdges().empty());
  graph.relabel(clear.id);
  CHECK(graph.takeChangedEdges() == std::vector<int>{clear.id});
  CHECK(query.label(clear).valid);
  graph.forbid(clear.id);
  CHECK(graph.takeChangedEdges() == std::vector<int>{clear.id});
  CHECK_FALSE(query.view(clear).has_value());
  // A roadmap edge forbidden for this query.
  const RoadmapEdge& edge = scene.roadmap->edges(0).front();
  graph.forbid(edge.id);
  CHECK(graph.takeChangedEdges() == std::vector<int>{edge.id});
  CHECK_FALSE(graph.edgeView(edge.id, 0, edge.to).valid);
  CHECK(graph.takeChangedEdges().empty());
}

TEST_CASE("anyTerminalCrossable is false while every goal's approach or lift meets a wall",
          "[search_graph]") {
  Scene scene;
  const ObjectSet forbid_c = setOf({Scene::kC});
  Query query(scene, asking(&forbid_c, Scene::kT));
  SearchGraph& graph = query.graph;
  // No straight line in; an approach through C, made on demand; a clear
  // approach whose lift hits C; then one whose lift touches only A.
  Goal no_line, through_c, lift_c, lift_a;
  through_c.line = {scene.at(0.3), scene.at(0.9)};
  REQUIRE(scene.sweep(scene.at(0.3), scene.at(0.9)).obstacles == setOf({Scene::kC}));
  lift_c.way = lift_a.way = {scene.at(-0.3), scene.at(-0.6)};
  lift_c.lifted = setOf({Scene::kC});
  lift_a.lifted = setOf({Scene::kA});
  const int pre_line = graph.addVertex(scene.at(0.3), true);
  const int pre_t = graph.addVertex(scene.at(-0.3), true);
  graph.addTerminal(pre_line, scene.at(0.9), no_line.approach());
  const int t_c = graph.addTerminal(pre_line, scene.at(0.9), through_c.approach());
  graph.addTerminal(pre_t, scene.at(-0.6), lift_c.approach());
  CHECK(through_c.makes == 0);  // made when first swept
  CHECK_FALSE(graph.anyTerminalCrossable());
  CHECK(no_line.makes == 1);  // a walled approach is exact: never made again
  CHECK(no_line.lifts == 0);
  CHECK(through_c.makes == 1);
  CHECK(through_c.lifts == 0);  // its approach already walls it
  CHECK(lift_c.lifts == 1);
  CHECK_FALSE(query.into(pre_line, t_c).valid);
  const int t_a = graph.addTerminal(pre_t, scene.at(-0.6), lift_a.approach());
  CHECK(graph.anyTerminalCrossable());
  CHECK(query.into(pre_t, t_a).valid);
  CHECK(query.into(pre_t, t_a).obstacles == setOf({Scene::kA}));
  // Where C may be passed, the approach through it is a way in.
  Query open(scene, asking(nullptr, Scene::kT));
  Goal again;
  again.line = through_c.line;
  const int pre = open.graph.addVertex(scene.at(0.3), true);
  const int t = open.graph.addTerminal(pre, scene.at(0.9), again.approach());
  CHECK(open.graph.anyTerminalCrossable());
  CHECK(open.into(pre, t).obstacles == setOf({Scene::kC}));
  CHECK(again.lifts == 1);
}

TEST_CASE("distanceToGoals is the joint-space distance to the nearest goal", "[search_graph]") {
  Scene scene;
  Query query(scene);
  SearchGraph& graph = query.graph;
  const std::vector<Eigen::VectorXd> goals = {scene.at(0.0), scene.at(1.2),
                                              scene.roadmap->vertex(5)};
  auto nearest = [&](int v) {
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::VectorXd& g : goals) best = std::min(best, (graph.vertex(v) - g).norm());
    return best;
  };
  const int local = graph.addVertex(scene.at(0.3));
  for (int v : {0, 1, 7, local}) CHECK(graph.distanceToGoals(v, goals) == Approx(nearest(v)));
  const int later = graph.addVertex(scene.at(1.0));  // added after the first question
  CHECK(graph.distanceToGoals(later, goals) == Approx(nearest(later)));
  CHECK(graph.distanceToGoals(graph.addVertex(scene.at(0.0)), goals) == 0.0);
  CHECK(graph.distanceToGoals(5, goals) == 0.0);
}

}  // namespace
}  // namespace reachgraph
