#pragma once

#include <memory>

#include "planning/geometry/shape.h"

#include <fcl/fcl.h>

namespace reachgraph::detail {

/// The FCL geometry of a shape: primitives for primitives, an OBBRSS
/// bounding-volume hierarchy for a mesh.
std::shared_ptr<fcl::CollisionGeometryd> makeFclGeometry(const Shape& shape);

}  // namespace reachgraph::detail
