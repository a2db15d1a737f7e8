#include "planning/collision/detail/inscribed_capsule.h"

#include <algorithm>

namespace reachgraph::detail {

std::optional<Capsule> inscribedCapsule(const fcl::CollisionObjectd& object) {
  const fcl::CollisionGeometryd& geometry = *object.collisionGeometry();
  const fcl::Transform3d& X = object.getTransform();
  Eigen::Vector3d half_axis = Eigen::Vector3d::Zero();  // in the shape's frame
  double radius = 0.0;
  switch (geometry.getNodeType()) {
    case fcl::GEOM_SPHERE:
      radius = static_cast<const fcl::Sphered&>(geometry).radius;
      break;
    case fcl::GEOM_CYLINDER: {
      const auto& cylinder = static_cast<const fcl::Cylinderd&>(geometry);
      // A short, wide cylinder holds a sphere on its axis; a long one a
      // capsule whose caps touch its end faces.
      radius = std::min(cylinder.radius, 0.5 * cylinder.lz);
      half_axis.z() = 0.5 * cylinder.lz - radius;
      break;
    }
    case fcl::GEOM_BOX: {
      const Eigen::Vector3d half = 0.5 * static_cast<const fcl::Boxd&>(geometry).side;
      int longest = 0;
      half.maxCoeff(&longest);
      radius = std::min(half[(longest + 1) % 3], half[(longest + 2) % 3]);
      half_axis[longest] = half[longest] - radius;
      break;
    }
    default:
      return std::nullopt;
  }
  const Eigen::Vector3d centre = X.translation();
  const Eigen::Vector3d along = X.linear() * half_axis;
  return Capsule{centre - along, centre + along, radius};
}

NearestPoints nearestPoints(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                            const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  // The closest points p0 + s d1 and q0 + t d2, s and t clamped to [0, 1]
  // (Ericson, Real-Time Collision Detection, 5.1.9).
  constexpr double kTiny = 1e-18;
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) return {p0, q0};
  if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denominator = a * e - b * b;  // >= 0; 0 for parallel segments
      s = denominator > kTiny ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return {p0 + s * d1, q0 + t * d2};
}

}  // namespace reachgraph::detail
