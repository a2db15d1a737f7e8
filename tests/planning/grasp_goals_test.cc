#include "planning/motion/grasp_goals.h"

#include "planning/robot/builtin_cells.h"
#include "planning/scene/grasps.h"
#include "tests/support/test_scenes.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

TEST_CASE("goals made without their lines get, on request, the lines made with them", "[motion]") {
  // min_removal asks for the approach and the lift only of the goals its
  // search reaches: they must be the waypoints of the eager goals.
  const auto cell = builtinCell("dual_ur5");
  const std::vector<SceneObject> objects = {testing::standingCylinder("T", 0.50, 0.10),
                                            testing::standingCylinder("N", 0.45, 0.05)};
  const CollisionWorld world(*cell, objects);
  for (int robot : {0, 1}) {
    const RobotModel& model = cell->robots[robot];
    const ArmKinematics kinematics(model.chain);
    const std::vector<Grasp> grasps = graspsOf(objects[0]);
    const GraspGoalSet eager =
        computeGraspGoals(world, robot, model, kinematics, objects[0], 0, grasps, nullptr);
    GraspGoalOptions without_lines;
    without_lines.lines = false;
    GraspGoalSet lazy = computeGraspGoals(world, robot, model, kinematics, objects[0], 0, grasps,
                                          nullptr, without_lines);
    REQUIRE_FALSE(eager.goals.empty());
    CHECK(lazy.checks == eager.checks);
    std::size_t matched = 0;
    for (GraspGoal& goal : lazy.goals) {
      CHECK(goal.approach.empty());
      CHECK(goal.lift.empty());
      if (!planApproach(model, kinematics, objects[0], grasps[goal.grasp], &goal) ||
          !planLift(model, kinematics, &goal))
        continue;
      // The eager set holds exactly the goals whose lines could be made, in order.
      REQUIRE(matched < eager.goals.size());
      const GraspGoal& same = eager.goals[matched++];
      CHECK(goal.grasp == same.grasp);
      CHECK(goal.q_pre == same.q_pre);
      CHECK(goal.q_grasp == same.q_grasp);
      CHECK(goal.approach == same.approach);
      // The lift starts from the pose the grasp reaches rather than the one
      // asked for: the same line, to rounding.
      REQUIRE(goal.lift.size() == same.lift.size());
      for (std::size_t i = 0; i < goal.lift.size(); ++i)
        CHECK((goal.lift[i] - same.lift[i]).norm() < 1e-9);
      CHECK(goal.approach.front() == goal.q_pre);
      CHECK(goal.approach.back() == goal.q_grasp);
    }
    CHECK(matched == eager.goals.size());
  }
}

TEST_CASE("a straight climb keeps the tip on the vertical line and its orientation", "[motion]") {
  const auto cell = builtinCell("dual_ur5");
  for (const RobotModel& model : cell->robots) {
    const ArmKinematics kinematics(model.chain);
    const Eigen::VectorXd& q = model.home;
    const auto climb = planStraightUp(model, kinematics, q, 0.15);
    INFO(model.name);
    REQUIRE(climb.has_value());
    REQUIRE(climb->size() >= 2);
    CHECK((climb->front() - q).norm() == 0.0);
    const Pose X_W0 = model.X_WB * model.chain.tipPose(q);
    const Pose X_W1 = model.X_WB * model.chain.tipPose(climb->back());
    const Eigen::Vector3d rise = X_W1.translation() - X_W0.translation();
    CHECK(std::abs(rise.z() - 0.15) < 1e-3);
    CHECK(rise.head<2>().norm() < 1e-3);
    CHECK((X_W1.linear() - X_W0.linear()).norm() < 1e-3);
    for (const Eigen::VectorXd& waypoint : *climb) {
      const Eigen::Vector3d at = (model.X_WB * model.chain.tipPose(waypoint)).translation();
      CHECK((at - X_W0.translation()).head<2>().norm() < 5e-3);  // on the vertical line
    }
  }
}

}  // namespace
}  // namespace reachgraph
