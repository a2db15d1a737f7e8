#include "planning/motion/roadmap.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/robot/builtin_cells.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

// The `count` vertices nearest q by sorting them all (ties: the lower index).
std::vector<int> sortedNearest(const Roadmap& roadmap, const Eigen::VectorXd& q, int count) {
  std::vector<int> all(static_cast<std::size_t>(roadmap.vertexCount()));
  std::iota(all.begin(), all.end(), 0);
  std::stable_sort(all.begin(), all.end(), [&](int a, int b) {
    return (roadmap.vertex(a) - q).squaredNorm() < (roadmap.vertex(b) - q).squaredNorm();
  });
  all.resize(static_cast<std::size_t>(std::min(count, roadmap.vertexCount())));
  return all;
}

TEST_CASE("a roadmap's nearest vertices are those a sort finds, and asked again they are kept",
          "[motion]") {
  const auto cell = builtinCell("dual_ur5");
  const CollisionWorld world(*cell, {});
  RoadmapOptions options;
  options.vertices = 300;
  const auto roadmap = Roadmap::build(world, 0, cell->robots[0], options);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> joint(-M_PI, M_PI);
  std::vector<Eigen::VectorXd> asked;
  for (int i = 0; i < 20; ++i) {
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j) q[j] = joint(rng);
    asked.push_back(q);
  }
  for (const Eigen::VectorXd& q : asked)
    CHECK(roadmap->keptNearest(q, 15) == sortedNearest(*roadmap, q, 15));
  CHECK(roadmap->keptNearestCount() == asked.size());
  for (const Eigen::VectorXd& q : asked)
    CHECK(roadmap->keptNearest(q, 15) == sortedNearest(*roadmap, q, 15));
  CHECK(roadmap->keptNearestCount() == asked.size());  // answered from what was kept
  // Another count is another question.
  CHECK(roadmap->keptNearest(asked[0], 4) == sortedNearest(*roadmap, asked[0], 4));
  CHECK(roadmap->keptNearestCount() == asked.size() + 1);
  CHECK(roadmap->keptNearest(asked[0], 1000).size() == 300u);
}

}  // namespace
}  // namespace reachgraph
