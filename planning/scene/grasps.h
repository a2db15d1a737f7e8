#pragma once

#include <vector>

#include "planning/scene/scene_object.h"

namespace reachgraph {

/// How far a grasped object is lifted straight up before it is carried.
constexpr double kLiftHeight = 0.10;  // m
/// Below this rise a lifted object is still leaving its support: only the
/// hand may touch it there, and its own contacts (with the table it stood
/// on) do not count.
constexpr double kLiftOffHeight = 0.005;  // m

/// How automatic side grasps are laid out.
struct AutoGraspOptions {
  int count = 35;                  ///< grasps per object, as in the paper's experiments
  double pre_grasp_offset = 0.10;  ///< metres the pre-grasp backs off along the approach
  int heights = 1;                 ///< grasp heights along the axis (1: the centre)
  double height_fraction = 0.5;    ///< the heights span this fraction of the object's height
};

/// Side grasps wrapping the object's vertical (z) axis at evenly spaced
/// approach angles, never from the top: the tip's z axis (approach) is
/// horizontal and points at the axis, its y axis lies along the object's axis.
std::vector<Grasp> autoGrasps(const SceneObject& object, const AutoGraspOptions& options = {});

/// The object's own grasps, or automatic ones when it has none.
std::vector<Grasp> graspsOf(const SceneObject& object, const AutoGraspOptions& options = {});

/// Builds a grasp from the tip pose in the object frame, with its pre-grasp
/// backed off by `offset` along the tip's approach (z) axis.
Grasp graspWithPreGrasp(const Pose& X_OG, double offset);

}  // namespace reachgraph
