#include "planning/motion/detail/label_search.h"

#include <random>
#include <vector>

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

using detail::LabelSearch;
using detail::SearchOutcome;
using detail::SearchResult;

constexpr int kObjects = 8;

ObjectSet objects(std::initializer_list<int> members) {
  ObjectSet set(kObjects);
  for (int m : members) set.insert(m);
  return set;
}

// A graph whose edge labels a test writes: what SearchGraph derives from
// sweeps, LabelSearch only reads through this interface.
struct ScriptedGraph {
  struct Edge {
    int from, to;
    double length;
    ObjectSet obstacles;
    bool valid = true;
    bool one_way = false;
  };
  struct View {
    bool valid;
    const ObjectSet* obstacles;
  };

  explicit ScriptedGraph(int vertices) : out(vertices), in(vertices), terminal(vertices, 0) {}
  int connect(int a, int b, double length, ObjectSet obstacles = ObjectSet(kObjects)) {
    edges.push_back(Edge{a, b, length, std::move(obstacles)});
    const int id = static_cast<int>(edges.size()) - 1;
    out[a].push_back(id), in[b].push_back(id);
    out[b].push_back(id), in[a].push_back(id);
    return id;
  }
  // A terminal is entered only from its one edge, as a goal's grasp is.
  int finish(int from, int goal, double length, ObjectSet obstacles = ObjectSet(kObjects)) {
    edges.push_back(Edge{from, goal, length, std::move(obstacles), true, true});
    const int id = static_cast<int>(edges.size()) - 1;
    out[from].push_back(id), in[goal].push_back(id);
    terminal[goal] = 1;
    return id;
  }

  int vertexCount() const { return static_cast<int>(out.size()); }
  int edgeIndex(int id) const { return id; }
  bool isTerminal(int v) const { return terminal[v] != 0; }
  template <class Visit>
  void forEachEdge(int v, Visit&& visit) const {
    for (int id : out[v])
      visit(edges[id].from == v ? edges[id].to : edges[id].from, id, edges[id].length);
  }
  template <class Visit>
  void forEachEdgeInto(int v, Visit&& visit) const {
    for (int id : in[v])
      visit(edges[id].to == v ? edges[id].from : edges[id].to, id, edges[id].length);
  }
  View edgeView(int id, int, int) const {
    const Edge& e = edges[id];
    return {e.valid, e.valid && !e.obstacles.empty() ? &e.obstacles : nullptr};
  }
  std::vector<ObjectSet> terminalBounds() const {
    std::vector<ObjectSet> bounds;
    for (const Edge& e : edges)
      if (e.one_way && e.valid) bounds.push_back(e.obstacles);
    return bounds;
  }

  std::vector<Edge> edges;
  std::vector<std::vector<int>> out, in;
  std::vector<char> terminal;
};

double lengthOf(const ScriptedGraph& graph, const SearchResult& result) {
  double length = 0.0;
  for (int id : result.edges) length += graph.edges[id].length;
  return length;
}

// The fewest removals by brute force: the smallest set of objects whose
// removal lets a terminal be reached over edges that touch nothing else.
int fewestByEnumeration(const ScriptedGraph& graph) {
  int fewest = -1;
  for (unsigned mask = 0; mask < (1u << kObjects); ++mask) {
    ObjectSet removed(kObjects);
    for (int o = 0; o < kObjects; ++o)
      if (mask & (1u << o)) removed.insert(o);
    if (fewest >= 0 && removed.size() >= fewest) continue;
    std::vector<char> seen(graph.vertexCount(), 0);
    std::vector<int> stack = {0};
    seen[0] = 1;
    bool reached = false;
    while (!stack.empty() && !reached) {
      const int v = stack.back();
      stack.pop_back();
      reached = graph.isTerminal(v);
      graph.forEachEdge(v, [&](int w, int id, double) {
        const auto& e = graph.edges[id];
        if (!seen[w] && e.valid && e.obstacles.isSubsetOf(removed)) seen[w] = 1, stack.push_back(w);
      });
    }
    if (reached) fewest = removed.size();
  }
  return fewest;
}

// A new search, in `storage` as an earlier search may have left it.
SearchResult searchFresh(ScriptedGraph& graph, bool exact, detail::LabelStorage& storage) {
  LabelSearch<ScriptedGraph> search(
      graph, 0, ObjectSet(kObjects), [](int) { return 0.0; }, exact, 1000000, storage);
  return search.run(Termination());
}

SearchResult searchFresh(ScriptedGraph& graph, bool exact) {
  detail::LabelStorage storage;
  return searchFresh(graph, exact, storage);
}

TEST_CASE("the label search finds the fewest obstacles, then the shortest way", "[motion]") {
  // 0 -> 3 directly through two objects, or around through one of them by a
  // longer way, or through the other one by a longer way still.
  ScriptedGraph graph(5);
  graph.connect(0, 3, 1.0, objects({0, 1}));
  graph.connect(0, 1, 2.0, objects({0}));
  graph.connect(1, 3, 2.0);
  graph.connect(0, 2, 3.0);
  graph.connect(2, 3, 3.0, objects({1}));
  graph.finish(3, 4, 0.5);
  const SearchResult found = searchFresh(graph, true);
  REQUIRE(found.outcome == SearchOutcome::kFound);
  CHECK(found.obstacles == objects({0}));
  CHECK(found.vertices == std::vector<int>{0, 1, 3, 4});
  CHECK(lengthOf(graph, found) == Approx(4.5));
}

TEST_CASE("exact keeps the ways a greedy search drops", "[motion]") {
  // Two ways to 2: through {0} (short) and through {1} (long). On from 2
  // the only edge touches 1, so the long way costs one removal in all and
  // the short one two. Greedy keeps one way per vertex, the short one.
  ScriptedGraph graph(4);
  graph.connect(0, 2, 1.0, objects({0}));
  graph.connect(0, 1, 1.0);
  graph.connect(1, 2, 2.0, objects({1}));
  graph.finish(2, 3, 1.0, objects({1}));
  const SearchResult exact = searchFresh(graph, true);
  REQUIRE(exact.outcome == SearchOutcome::kFound);
  CHECK(exact.obstacles == objects({1}));
  const SearchResult greedy = searchFresh(graph, false);
  REQUIRE(greedy.outcome == SearchOutcome::kFound);
  CHECK(greedy.obstacles == objects({0, 1}));
}

TEST_CASE("the label search says when no terminal can be reached", "[motion]") {
  ScriptedGraph graph(4);
  graph.connect(0, 1, 1.0, objects({2}));
  const int blocked = graph.connect(1, 2, 1.0);
  graph.edges[blocked].valid = false;
  graph.finish(2, 3, 1.0);
  CHECK(searchFresh(graph, true).outcome == SearchOutcome::kExhausted);
}

TEST_CASE("a repaired label search answers as a new one on the changed graph", "[motion]") {
  // Random grids whose edges grow (an object more, or forbidden) between
  // rounds, on the path found and elsewhere, the way sweeps teach
  // min_removal. After each change the repaired search and a new one must
  // find the fewest removals, which brute force confirms. (The way may
  // differ: a subset of obstacles prunes a shorter way with more.)
  int repairs = 0;
  // Kept from seed to seed, as the planner keeps one per arm: what a search
  // leaves in its storage must not change the next one's answer.
  detail::LabelStorage repaired_storage, fresh_storage;
  for (unsigned seed = 0; seed < 150; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> length(1.0, 2.0);
    std::bernoulli_distribution touches(0.2);
    std::uniform_int_distribution<int> object(0, kObjects - 1);
    auto randomObstacles = [&] {
      ObjectSet set(kObjects);
      for (int o = 0; o < kObjects; ++o)
        if (touches(rng)) set.insert(o);
      return set;
    };
    constexpr int kSide = 5, kGoals = 3;
    ScriptedGraph graph(kSide * kSide + kGoals);
    for (int r = 0; r < kSide; ++r) {
      for (int c = 0; c < kSide; ++c) {
        const int v = r * kSide + c;
        if (c + 1 < kSide) graph.connect(v, v + 1, length(rng), randomObstacles());
        if (r + 1 < kSide) graph.connect(v, v + kSide, length(rng), randomObstacles());
        if (r + 1 < kSide && c + 1 < kSide && touches(rng))
          graph.connect(v, v + kSide + 1, length(rng) * 1.4);
      }
    }
    std::uniform_int_distribution<int> far(kSide * kSide / 2, kSide * kSide - 1);
    for (int g = 0; g < kGoals; ++g)
      graph.finish(far(rng), kSide * kSide + g, length(rng), randomObstacles());

    LabelSearch<ScriptedGraph> repaired(
        graph, 0, ObjectSet(kObjects), [](int) { return 0.0; }, true, 1000000, repaired_storage);
    std::uniform_int_distribution<int> any_edge(0, static_cast<int>(graph.edges.size()) - 1);
    std::bernoulli_distribution forbid(0.15);
    for (int round = 0; round < 8; ++round) {
      const SearchResult kept = repaired.run(Termination());
      const SearchResult fresh = searchFresh(graph, true, fresh_storage);
      INFO("seed " << seed << " round " << round);
      REQUIRE(kept.outcome == fresh.outcome);
      if (fresh.outcome != SearchOutcome::kFound) {
        CHECK(fewestByEnumeration(graph) < 0);
        break;
      }
      CHECK(kept.obstacles.size() == fresh.obstacles.size());
      const SearchResult in_new_storage = searchFresh(graph, true);
      CHECK(in_new_storage.vertices == fresh.vertices);
      CHECK(in_new_storage.edges == fresh.edges);
      CHECK(fresh.obstacles.size() == fewestByEnumeration(graph));
      std::vector<int> changed;
      auto grow = [&](int id) {
        if (forbid(rng))
          graph.edges[id].valid = false;
        else
          graph.edges[id].obstacles.insert(object(rng));
        changed.push_back(id);
      };
      std::uniform_int_distribution<std::size_t> on_path(0, kept.edges.size() - 1);
      grow(kept.edges[on_path(rng)]);
      grow(any_edge(rng));
      repaired.repair(changed);
      ++repairs;
    }
  }
  CHECK(repairs > 500);
}

}  // namespace
}  // namespace reachgraph
