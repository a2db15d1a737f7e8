#include "planning/scene/grasps.h"

#include "tests/support/test_scenes.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

TEST_CASE("automatic grasps wrap the vertical axis, never from the top") {
  const SceneObject object = testing::standingCylinder("O1", 0.5, 0.1, 0.03, 0.12);
  const std::vector<Grasp> dut = autoGrasps(object);
  REQUIRE(dut.size() == 35);
  for (const Grasp& grasp : dut) {
    const Eigen::Matrix3d R = grasp.X_OG.linear();
    CHECK(std::abs(R.col(2).z()) < 1e-12);                        // approach horizontal
    CHECK((R.col(1) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);  // fingers wrap the axis
    CHECK(R.determinant() == Approx(1.0));
    CHECK(grasp.X_OG.translation().head<2>().norm() < 1e-12);  // the grasp centre is on the axis
    // The pre-grasp backs off along the approach, outside the object.
    const Eigen::Vector3d back = grasp.X_OG.translation() - grasp.X_OPre.translation();
    CHECK((back - 0.10 * R.col(2)).norm() < 1e-12);
  }
  // Approach directions are spread all round: any two differ.
  CHECK((dut[0].X_OG.linear().col(2) - dut[17].X_OG.linear().col(2)).norm() > 1.0);
}

TEST_CASE("given grasps take precedence, and heights spread along the axis") {
  SceneObject object = testing::standingCylinder("O1", 0.5, 0.1);
  AutoGraspOptions options;
  options.count = 6;
  options.heights = 3;
  const std::vector<Grasp> spread = autoGrasps(object, options);
  CHECK(spread[0].X_OG.translation().z() == Approx(-0.03));
  CHECK(spread[1].X_OG.translation().z() == Approx(0.0).margin(1e-12));
  CHECK(spread[2].X_OG.translation().z() == Approx(0.03));
  object.grasps = std::vector<Grasp>{graspWithPreGrasp(Pose::Identity(), 0.05)};
  CHECK(graspsOf(object, options).size() == 1);
}

}  // namespace
}  // namespace reachgraph
