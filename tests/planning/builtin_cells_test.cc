#include "planning/robot/builtin_cells.h"

#include "planning/collision/collision_world.h"
#include "planning/kinematics/inverse_kinematics.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

TEST_CASE("dual_ur5 is built in: two UR5 arms facing one table") {
  CHECK(builtinCellNames() == std::vector<std::string>{"dual_ur5"});
  CHECK(builtinCell("nope") == nullptr);
  const auto dut = builtinCell("dual_ur5");
  REQUIRE(dut);
  CHECK(dut == builtinCell("dual_ur5"));  // built once, shared
  REQUIRE(dut->robots.size() == 2);
  CHECK(dut->robots[0].name == "R1");
  CHECK(dut->robots[1].name == "R2");
  CHECK(dut->robotIndex("R2") == 1);
  CHECK(dut->robots[0].X_WB.translation().y() == Approx(0.35));
  CHECK(dut->robots[1].X_WB.translation().y() == Approx(-0.35));
  bool has_table = false;
  for (const SceneObject& object : dut->fixed) {
    CHECK_FALSE(object.movable);
    has_table = has_table || object.id == "table";
  }
  CHECK(has_table);
  for (const RobotModel& robot : dut->robots) {
    int hand_bodies = 0;
    for (const CollisionBody& body : robot.bodies) hand_bodies += body.is_hand ? 1 : 0;
    CHECK(hand_bodies == 5);  // palm, three fingers, thumb
  }
}

TEST_CASE("each arm can put an object down at its disposal pose") {
  const auto cell = builtinCell("dual_ur5");
  const CollisionWorld world(*cell, {});
  for (int r = 0; r < 2; ++r) {
    const RobotModel& robot = cell->robots[r];
    const auto ik = makeInverseKinematics(robot.chain);
    const Pose X_BD = robot.X_WB.inverse() * robot.X_W_disposal;
    int usable = 0;
    for (const Eigen::VectorXd& q : ik->solve(X_BD))
      usable += world.checkRobot(r, q).valid() ? 1 : 0;
    CHECK(usable > 0);
    // Off the table: beyond its side edge at |y| = 0.6.
    CHECK(std::abs(robot.X_W_disposal.translation().y()) > 0.6);
  }
}

}  // namespace
}  // namespace reachgraph
