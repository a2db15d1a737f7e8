#pragma once

#include "planning/detail/sha256.h"
#include "planning/robot/robot_model.h"

namespace reachgraph {

/// A SHA-256 digest of everything that makes a robot move and collide as it does:
/// its URDF, chain (joint types, origins, axes, limits), collision bodies
/// (meshes vertex by vertex) and the body pairs allowed to touch. Where its
/// base stands is left out: caches of what the robot alone decides (which
/// of its bodies can never touch) key on this, and add the base pose where
/// it matters (a roadmap among fixed objects).
Digest256 robotDigest(const RobotModel& model);

}  // namespace reachgraph
