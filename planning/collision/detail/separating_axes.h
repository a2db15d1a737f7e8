#pragma once

#include <fcl/fcl.h>

namespace reachgraph::detail {

/// True when a separating-axis test proves two posed FCL objects apart by
/// more than `margin`: boxes, cylinders and spheres, each projected by its
/// exact support (a cylinder's round side is no corner of its oriented box),
/// on the axes where such shapes come apart most often: each one's own axes,
/// their cross products, the line between the centres and, for two round
/// shapes, the line between their axes' nearest points. False means unproven,
/// not touching; false for other geometry and for two boxes (their oriented
/// boxes are exact).
bool provenApart(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b, double margin);

}  // namespace reachgraph::detail
