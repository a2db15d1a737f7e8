// Where on the dual_ur5 table each arm can side-grasp a cylinder (r 3 cm,
// h 12 cm) with some grasp whose IK solution is clear of fixed geometry and
// of itself: the map behind the README's "reach" figures.
//   build/bench/reach_region
#include <cstdio>

#include "planning/collision/collision_world.h"
#include "planning/kinematics/inverse_kinematics.h"
#include "planning/robot/builtin_cells.h"
#include "planning/scene/grasps.h"

using namespace reachgraph;

int main() {
  const auto cell = builtinCell("dual_ur5");
  std::vector<std::unique_ptr<InverseKinematics>> solvers;
  for (const auto& robot : cell->robots) solvers.push_back(makeInverseKinematics(robot.chain));
  std::printf(
      "side-grasp reach on the table (x forward from the bases, y left); "
      "B both arms, 1 R1 only, 2 R2 only, . neither\n");
  std::printf("  y:  ");
  for (int iy = 12; iy >= -12; --iy) std::printf("%c", iy % 4 == 0 ? '|' : ' ');
  std::printf("   (| every 0.2 m from +0.6 to -0.6)\n");
  double both_x_min = 9, both_x_max = -9, both_y_min = 9, both_y_max = -9;
  for (int ix = 4; ix <= 20; ++ix) {
    const double x = 0.05 * ix;
    std::printf("x %.2f ", x);
    for (int iy = 12; iy >= -12; --iy) {
      const double y = 0.05 * iy;
      SceneObject object;
      object.id = "probe";
      object.shape = Cylinder{0.03, 0.12};
      object.X_WO = makePose(Eigen::Vector3d(x, y, 0.06));
      const CollisionWorld world(*cell, {object});
      bool reach[2] = {false, false};
      for (int r = 0; r < 2; ++r) {
        const Pose X_BW = cell->robots[r].X_WB.inverse();
        for (const Grasp& grasp : autoGrasps(object)) {
          for (const auto& q : solvers[r]->solve(X_BW * object.X_WO * grasp.X_OG)) {
            RobotCheckOptions options;
            options.grasp_object = 0;
            const RobotContacts contacts = world.checkRobot(r, q, options);
            if (contacts.valid() && !contacts.grasp_object_by_arm) reach[r] = true;
          }
          if (reach[r]) break;
        }
      }
      if (reach[0] && reach[1]) {
        both_x_min = std::min(both_x_min, x), both_x_max = std::max(both_x_max, x);
        both_y_min = std::min(both_y_min, y), both_y_max = std::max(both_y_max, y);
      }
      std::printf("%c", reach[0] && reach[1] ? 'B' : reach[0] ? '1' : reach[1] ? '2' : '.');
    }
    std::printf("\n");
  }
  std::printf("both arms reach: x %.2f..%.2f m, y %.2f..%.2f m (bounding box of B cells)\n",
              both_x_min, both_x_max, both_y_min, both_y_max);
  return 0;
}
