#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planning/geometry/pose.h"
#include "planning/geometry/shape.h"

namespace reachgraph {

/// A grasp: where the hand's tip (TCP) goes, in the grasped object's frame,
/// and the pre-grasp pose it approaches from along its own z axis.
struct Grasp {
  Pose X_OG = Pose::Identity();    ///< the tip at the grasp, in the object frame
  Pose X_OPre = Pose::Identity();  ///< the tip at the pre-grasp, in the object frame
};

/// One object of a workspace: a table, a wall, a cylinder to remove or to grasp.
struct SceneObject {
  std::string id;
  Shape shape = Cylinder{};
  Pose X_WO = Pose::Identity();  ///< the object's frame in the world
  bool movable = true;           ///< false: a fixed obstacle, never crossed
  /// Grasps given with the object; nullopt means generate them ("auto").
  std::optional<std::vector<Grasp>> grasps;
};

}  // namespace reachgraph
