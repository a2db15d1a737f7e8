#include "tests/support/test_scenes.h"

#include <stdexcept>

#include "planning/robot/builtin_cells.h"

namespace reachgraph::testing {

SceneObject standingCylinder(const std::string& id, double x, double y, double radius,
                             double height, bool movable) {
  SceneObject object;
  object.id = id;
  object.shape = Cylinder{radius, height};
  object.X_WO = makePose(Eigen::Vector3d(x, y, height / 2));
  object.movable = movable;
  return object;
}

SceneObject fixedBox(const std::string& id, const Eigen::Vector3d& centre,
                     const Eigen::Vector3d& size) {
  SceneObject object;
  object.id = id;
  object.shape = Box{size};
  object.X_WO = makePose(centre);
  object.movable = false;
  return object;
}

PlanRequest dualUr5Request(std::vector<SceneObject> objects, std::vector<Target> targets) {
  PlanRequest request;
  request.cell = builtinCell("dual_ur5");
  if (!request.cell) throw std::logic_error("the dual_ur5 cell is not built in");
  request.objects = std::move(objects);
  request.targets = std::move(targets);
  return request;
}

}  // namespace reachgraph::testing
