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

/// How far above its place (the pose it rests at) a delivered object is let
/// go, so that what it rests on is not touched while it is carried there:
/// it drops this far when the hand opens. A place is also tried this far up.
inline constexpr double kPlaceClearance = 0.002;  // m

/// The pose an object at rest at X_WO is let go at.
inline Pose releasePoseAbove(const Pose& X_WO) {
  Pose X_WO_release = X_WO;
  X_WO_release.translation().z() += kPlaceClearance;
  return X_WO_release;
}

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
