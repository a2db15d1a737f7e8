#pragma once

#include <cstdint>

#include "planning/robot/robot_model.h"

namespace reachgraph {

/// A digest of everything that makes a robot move and collide as it does:
/// its URDF, chain (joint types, origins, axes, limits), collision bodies
/// (meshes vertex by vertex) and the body pairs allowed to touch. Where its
/// base stands is left out: caches of what the robot alone decides (which
/// of its bodies can never touch) key on this, and add the base pose where
/// it matters (a roadmap among fixed objects).
std::uint64_t robotDigest(const RobotModel& model);

}  // namespace reachgraph
