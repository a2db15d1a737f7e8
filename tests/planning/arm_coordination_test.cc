#include "planning/execution/arm_coordination.h"

#include "planning/collision/collision_world.h"
#include "planning/execution/swept_bounds.h"
#include "planning/execution/time_parameterization.h"
#include "planning/robot/builtin_cells.h"
#include "tests/support/test_scenes.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

// Home, then the base turned towards the other arm by `turn` (the hand over
// the middle of the table), then home again.
std::vector<TrajectoryPoint> sweepToMiddle(const RobotModel& robot, double turn) {
  Eigen::VectorXd out = robot.home;
  out[0] += turn;
  return timePath({robot.home, out, robot.home}, jointLimitsOf(robot), 0.0);
}

TEST_CASE("arms that cross in the middle of the table: one waits, then both run",
          "[coordination]") {
  const auto cell = builtinCell("dual_ur5");
  const CollisionWorld world(*cell, {});
  // R1 stands at y = +0.35 and turns right, R2 at y = -0.35 turns left:
  // at the same time their hands meet over y = 0.
  const ArmMotion r1(sweepToMiddle(cell->robots[0], -0.9), std::nullopt, 0.0);
  const ArmMotion r2(sweepToMiddle(cell->robots[1], 0.9), std::nullopt, 0.0);
  long checks = 0;
  REQUIRE_FALSE(armsStayApart(world, r1, 0.0, r2, 0.0, 0.003, &checks));
  const Coordination timing = coordinateArms(world, r1, r2);
  REQUIRE(timing.feasible);
  CHECK(timing.delayed >= 0);
  CHECK(timing.delay_s > 0.0);
  CHECK(timing.delay_s < r1.duration());  // overlapping, not one after the other
  CHECK(timing.duration_s == Approx(std::max(r1.duration(), r2.duration()) + timing.delay_s));
  const double d0 = timing.delayed == 0 ? timing.delay_s : 0.0;
  const double d1 = timing.delayed == 1 ? timing.delay_s : 0.0;
  CHECK(armsStayApart(world, r1, d0, r2, d1, 0.001, &checks));
  // Shortest: the delay one step shorter collides.
  const double shorter = timing.delay_s - 0.1;
  CHECK_FALSE(armsStayApart(world, r1, timing.delayed == 0 ? shorter : 0.0, r2,
                            timing.delayed == 1 ? shorter : 0.0, 0.003, &checks));
}

TEST_CASE(
    "arms whose paths never meet start together, and one parked in the way cannot be waited out",
    "[coordination]") {
  const auto cell = builtinCell("dual_ur5");
  const CollisionWorld world(*cell, {});
  // Both turn outwards: they never meet.
  const ArmMotion r1(sweepToMiddle(cell->robots[0], 0.9), std::nullopt, 0.0);
  const ArmMotion r2(sweepToMiddle(cell->robots[1], -0.9), std::nullopt, 0.0);
  const Coordination free = coordinateArms(world, r1, r2);
  REQUIRE(free.feasible);
  CHECK(free.delayed == -1);
  CHECK(free.delay_s == 0.0);
  // R2 parked with its hand over the middle: R1's sweep hits it whatever the timing.
  Eigen::VectorXd parked = cell->robots[1].home;
  parked[0] += 0.9;
  const ArmMotion r1_in(sweepToMiddle(cell->robots[0], -0.9), std::nullopt, 0.0);
  const Coordination blocked = coordinateArms(world, r1_in, ArmMotion::still(parked));
  CHECK_FALSE(blocked.feasible);
}

}  // namespace
}  // namespace reachgraph

namespace reachgraph {
namespace {

TEST_CASE("an arm's swept boxes hold it, and what it holds, at every moment", "[coordination]") {
  const auto cell = builtinCell("dual_ur5");
  const CollisionWorld world(*cell, {testing::standingCylinder("T", 0.55, 0.0)});
  HeldObject held;
  held.object = 0;
  held.X_TO.translation() = Eigen::Vector3d(0.0, 0.0, 0.15);
  for (int robot : {0, 1}) {
    const ArmMotion arm(sweepToMiddle(cell->robots[robot], robot == 0 ? -0.9 : 0.9), held, 0.4,
                        1.2);
    const SweptBounds swept(world, robot, arm, 0.025);
    REQUIRE(swept.windowCount() >= 2);
    for (int k = 0; k <= 2000; ++k) {
      const double t = -0.5 + (arm.duration() + 1.0) * k / 2000.0;
      const CollisionWorld::RobotBound at = world.robotBound(robot, arm.at(t), arm.heldAt(t));
      const Eigen::AlignedBox3d& box = swept.at(t);
      INFO("robot " << robot << " at t = " << t);
      CHECK(box.contains(Eigen::AlignedBox3d(at.min, at.max)));
    }
  }
}

TEST_CASE("screening by swept boxes finds the same timings with fewer checks", "[coordination]") {
  const auto cell = builtinCell("dual_ur5");
  const CollisionWorld world(*cell, {});
  CoordinationOptions exact;
  exact.sweep_screen = false;
  for (double turn : {0.3, 0.6, 0.9, 1.2}) {
    const ArmMotion r1(sweepToMiddle(cell->robots[0], -turn), std::nullopt, 0.0);
    const ArmMotion r2(sweepToMiddle(cell->robots[1], turn), std::nullopt, 0.0);
    const Coordination screened = coordinateArms(world, r1, r2);
    const Coordination checked = coordinateArms(world, r1, r2, exact);
    INFO("turn " << turn);
    CHECK(screened.feasible == checked.feasible);
    CHECK(screened.delayed == checked.delayed);
    CHECK(screened.delay_s == checked.delay_s);
    CHECK(screened.duration_s == checked.duration_s);
    CHECK(screened.checks <= checked.checks);
    CHECK(checked.screened == 0);
  }
}

}  // namespace
}  // namespace reachgraph
