#pragma once

#include <string>
#include <vector>

#include "planning/plan_request.h"
#include "planning/scene/scene_object.h"

namespace reachgraph::testing {

/// A cylinder standing on the table top (z = 0) with its centre at (x, y).
SceneObject standingCylinder(const std::string& id, double x, double y, double radius = 0.03,
                             double height = 0.12, bool movable = true);

/// A fixed box centred at `centre`.
SceneObject fixedBox(const std::string& id, const Eigen::Vector3d& centre,
                     const Eigen::Vector3d& size);

/// A request on the built-in dual_ur5 cell.
PlanRequest dualUr5Request(std::vector<SceneObject> objects, std::vector<Target> targets);

}  // namespace reachgraph::testing
