#pragma once

#include <fcl/fcl.h>

namespace reachgraph::detail {

// The object's shape's local box, posed: as tight as the shape for a box
// and around a cylinder, unlike the world-axis box the broad phase uses.
fcl::OBBd orientedBox(const fcl::CollisionObjectd& object);

/// Whether two posed FCL objects touch: oriented boxes apart first, then
/// inscribed capsules that meet, then FCL's own test.
bool narrowPhase(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b);

}  // namespace reachgraph::detail
