#include "planning/scene/grasps.h"

#include <algorithm>
#include <cmath>

namespace reachgraph {

Grasp graspWithPreGrasp(const Pose& X_OG, double offset) {
  Grasp grasp;
  grasp.X_OG = X_OG;
  grasp.X_OPre = X_OG * Pose(Eigen::Translation3d(0, 0, -offset));
  return grasp;
}

std::vector<Grasp> autoGrasps(const SceneObject& object, const AutoGraspOptions& options) {
  const int count = std::max(1, options.count);
  const int heights = std::clamp(options.heights, 1, count);
  const double half_height = localHalfExtents(object.shape).z();
  std::vector<Grasp> grasps;
  grasps.reserve(count);
  for (int i = 0; i < count; ++i) {
    // Angles interleave across heights so any prefix of the list stays spread out.
    const int level = i % heights;
    const double angle = 2.0 * M_PI * i / count;
    const double z =
        heights == 1 ? 0.0
                     : half_height * options.height_fraction * (2.0 * level / (heights - 1) - 1.0);
    // The tip sits on the object's axis (the grasp centre is where the axis
    // passes between the fingers); it approaches horizontally from direction
    // `angle`, so its z axis points from outside towards the axis.
    const Eigen::Vector3d approach(-std::cos(angle), -std::sin(angle), 0.0);
    const Eigen::Vector3d along_axis = Eigen::Vector3d::UnitZ();
    Eigen::Matrix3d R_OG;
    R_OG.col(2) = approach;
    R_OG.col(1) = along_axis;
    R_OG.col(0) = along_axis.cross(approach);
    Pose X_OG = Pose::Identity();
    X_OG.linear() = R_OG;
    X_OG.translation() = Eigen::Vector3d(0, 0, z);
    grasps.push_back(graspWithPreGrasp(X_OG, options.pre_grasp_offset));
  }
  return grasps;
}

std::vector<Grasp> graspsOf(const SceneObject& object, const AutoGraspOptions& options) {
  if (object.grasps) return *object.grasps;
  return autoGrasps(object, options);
}

}  // namespace reachgraph
