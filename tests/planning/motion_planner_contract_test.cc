#include "planning/motion/motion_planner.h"

// What every planner owes its callers whatever the scene: misuse is an
// exception, and a roadmap is shared only by cells that agree on it.

#include <variant>

#include "planning/motion/min_removal_planner.h"
#include "planning/robot/builtin_cells.h"
#include "tests/support/test_scenes.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

TEST_CASE("a malformed motion request is misuse, not an outcome", "[motion]") {
  const auto cell = builtinCell("dual_ur5");
  const std::vector<SceneObject> objects = {testing::standingCylinder("T", 0.55, 0.0)};
  const CollisionWorld world(*cell, objects);
  auto dut = makeMotionPlanner(PlannerKind::kMinRemoval, *cell, world);
  MotionRequest request;
  request.robot = 0;
  request.start = cell->robots[0].home;
  request.object = 3;
  CHECK_THROWS_WITH(dut->plan(request, Termination()), Catch::Contains("unknown object"));
  request.object = 0;
  request.robot = 2;
  CHECK_THROWS_WITH(dut->plan(request, Termination()), Catch::Contains("unknown robot"));
  request.robot = 0;
  request.start = Eigen::VectorXd::Zero(5);
  CHECK_THROWS_WITH(dut->plan(request, Termination()), Catch::Contains("wrong size"));
}

// Grows a primitive shape by a fifth.
struct GrowByAFifth {
  void operator()(Cylinder& c) const {
    c.radius *= 1.2;
    c.height *= 1.2;
  }
  void operator()(Box& b) const { b.size *= 1.2; }
  void operator()(Sphere& s) const { s.radius *= 1.2; }
  void operator()(Mesh&) const { FAIL("the built-in hand has no mesh"); }
};

TEST_CASE("two cells that differ only in the parked arm's hand size share no roadmap", "[motion]") {
  // With the other arm parked at home it is fixed geometry of this arm's
  // roadmap: its every body's shape and size is part of the cache key.
  const Cell cell = *builtinCell("dual_ur5");
  Cell bigger_hand = cell;
  int hands = 0;
  for (CollisionBody& body : bigger_hand.robots[1].bodies) {
    if (!body.is_hand) continue;
    ++hands;
    std::visit(GrowByAFifth{}, body.shape);
  }
  REQUIRE(hands > 0);
  CollisionWorldOptions parked;
  parked.park_other_robots = true;
  const CollisionWorld world(cell, {}, parked), other_world(bigger_hand, {}, parked);
  MinRemovalOptions options;
  options.roadmap.vertices = 150;
  options.roadmap.seed = 0x5eed0f4a17;  // no other test's roadmap
  bool built = false;
  const auto first = MinRemovalPlanner(cell, world, options).roadmap(0, &built);
  CHECK(built);
  const auto other = MinRemovalPlanner(bigger_hand, other_world, options).roadmap(0, &built);
  CHECK(built);
  CHECK(other != first);
  // The same cell again is a hit.
  const auto again = MinRemovalPlanner(cell, world, options).roadmap(0, &built);
  CHECK_FALSE(built);
  CHECK(again == first);
}

}  // namespace
}  // namespace reachgraph
