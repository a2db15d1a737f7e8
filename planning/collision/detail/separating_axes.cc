#include "planning/collision/detail/separating_axes.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "planning/collision/detail/inscribed_capsule.h"

namespace reachgraph::detail {

namespace {

enum class Kind { kBox, kCylinder, kSphere };

// A posed convex shape as the test projects it.
struct Solid {
  Kind kind = Kind::kSphere;
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;  // columns: the shape frame's axes in the world
  Eigen::Vector3d half;  // a box's half sides; a cylinder's half length in z
  double radius = 0.0;   // a cylinder's or a sphere's

  // Half the width of the shape's shadow on the unit direction d.
  double support(const Eigen::Vector3d& d) const {
    switch (kind) {
      case Kind::kBox:
        return half.x() * std::abs(d.dot(axes.col(0))) + half.y() * std::abs(d.dot(axes.col(1))) +
               half.z() * std::abs(d.dot(axes.col(2)));
      case Kind::kCylinder: {
        const double along = d.dot(axes.col(2));
        return half.z() * std::abs(along) + radius * std::sqrt(std::max(0.0, 1.0 - along * along));
      }
      case Kind::kSphere:
        break;
    }
    return radius;
  }

  // The segment a round shape is the points within `radius` of (a sphere's
  // is its centre), for the nearest-points axis.
  std::array<Eigen::Vector3d, 2> core() const {
    const Eigen::Vector3d along = half.z() * axes.col(2);
    return {centre - along, centre + along};
  }
};

// False for geometry the test does not know.
bool solidOf(const fcl::CollisionGeometryd& geometry, const fcl::Transform3d& X, Solid* solid) {
  solid->centre = X.translation();
  solid->axes = X.linear();
  solid->half.setZero();
  switch (geometry.getNodeType()) {
    case fcl::GEOM_BOX:
      solid->kind = Kind::kBox;
      solid->half = 0.5 * static_cast<const fcl::Boxd&>(geometry).side;
      return true;
    case fcl::GEOM_CYLINDER: {
      const auto& cylinder = static_cast<const fcl::Cylinderd&>(geometry);
      solid->kind = Kind::kCylinder;
      solid->half.z() = 0.5 * cylinder.lz;
      solid->radius = cylinder.radius;
      return true;
    }
    case fcl::GEOM_SPHERE:
      solid->kind = Kind::kSphere;
      solid->radius = static_cast<const fcl::Sphered&>(geometry).radius;
      return true;
    default:
      return false;
  }
}

// The shape's own axes: a box's three, a cylinder's one, a sphere none.
int ownAxes(const Solid& solid, std::array<Eigen::Vector3d, 3>* out) {
  switch (solid.kind) {
    case Kind::kBox:
      for (int i = 0; i < 3; ++i) (*out)[i] = solid.axes.col(i);
      return 3;
    case Kind::kCylinder:
      (*out)[0] = solid.axes.col(2);
      return 1;
    case Kind::kSphere:
      break;
  }
  return 0;
}

}  // namespace

bool provenApart(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b, double margin) {
  const fcl::CollisionGeometryd& shape_a = *a.collisionGeometry();
  const fcl::CollisionGeometryd& shape_b = *b.collisionGeometry();
  if (shape_a.getNodeType() == fcl::GEOM_BOX && shape_b.getNodeType() == fcl::GEOM_BOX)
    return false;
  Solid solid_a, solid_b;
  if (!solidOf(shape_a, a.getTransform(), &solid_a) ||
      !solidOf(shape_b, b.getTransform(), &solid_b))
    return false;
  const Solid* first = &solid_a;
  const Solid* second = &solid_b;
  const Eigen::Vector3d between = second->centre - first->centre;
  auto separates = [&](const Eigen::Vector3d& d) {  // d: unit length
    return std::abs(d.dot(between)) > first->support(d) + second->support(d) + margin;
  };
  auto separatesAlong = [&](const Eigen::Vector3d& v) {  // v: any length, or none
    const double length = v.norm();
    return length > 1e-9 && separates(v / length);
  };
  // Round shapes apart beside each other: the line between their cores.
  if (first->kind != Kind::kBox && second->kind != Kind::kBox) {
    const auto p = first->core(), q = second->core();
    const NearestPoints nearest = nearestPoints(p[0], p[1], q[0], q[1]);
    if (separatesAlong(nearest.on_q - nearest.on_p)) return true;
  }
  if (separatesAlong(between)) return true;
  std::array<Eigen::Vector3d, 3> axes_a, axes_b;
  const int count_a = ownAxes(*first, &axes_a), count_b = ownAxes(*second, &axes_b);
  for (int i = 0; i < count_a; ++i)
    if (separates(axes_a[i])) return true;
  for (int j = 0; j < count_b; ++j)
    if (separates(axes_b[j])) return true;
  for (int i = 0; i < count_a; ++i)
    for (int j = 0; j < count_b; ++j)
      if (separatesAlong(axes_a[i].cross(axes_b[j]))) return true;
  return false;
}

}  // namespace reachgraph::detail
