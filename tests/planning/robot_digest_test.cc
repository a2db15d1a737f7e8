#include "planning/robot/robot_digest.h"

#include <memory>

#include "planning/robot/builtin_cells.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

TEST_CASE("a robot's digest follows what makes it move and collide, not where it stands",
          "[robot]") {
  // Caches of what a robot alone decides (the body pairs that never touch)
  // key on this digest: a robot that collides otherwise must miss them.
  const auto cell = builtinCell("dual_ur5");
  const RobotModel& model = cell->robots[0];
  const Digest256 digest = robotDigest(model);
  CHECK(robotDigest(builtinCell("dual_ur5")->robots[0]) == digest);

  RobotModel elsewhere = model;
  elsewhere.X_WB.translation().x() += 0.5;
  CHECK(robotDigest(elsewhere) == digest);

  RobotModel shifted_body = model;
  shifted_body.bodies[2].X_FS.translation().z() += 0.01;
  CHECK(robotDigest(shifted_body) != digest);

  // Two meshes with the same bounding box but another vertex inside it.
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}, {0.02, 0.02, 0.02}};
  mesh->triangles = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 4}};
  auto moved_inside = std::make_shared<TriangleMesh>(*mesh);
  moved_inside->vertices[4] = {0.05, 0.02, 0.02};
  RobotModel with_mesh = model, with_other_mesh = model;
  with_mesh.bodies[2].shape = Mesh{mesh};
  with_other_mesh.bodies[2].shape = Mesh{moved_inside};
  CHECK(robotDigest(with_mesh) != robotDigest(with_other_mesh));
  CHECK(robotDigest(with_mesh) != digest);

  CHECK(robotDigest(cell->robots[1]) == digest);  // the same arm, placed elsewhere in the cell
}

}  // namespace
}  // namespace reachgraph
