#pragma once

#include <optional>

#include <Eigen/Core>
#include <fcl/fcl.h>

namespace reachgraph::detail {

/// A capsule (the points within `radius` of the segment a-b) that lies
/// wholly inside a shape: where two shapes' inscribed capsules meet, the
/// shapes overlap, and a narrow phase can say so without GJK.
struct Capsule {
  Eigen::Vector3d a, b;
  double radius = 0.0;
};

/// The largest capsule along a box's longest axis or a cylinder's axis (a
/// sphere is its own), posed by the object's transform; nullopt for other
/// geometry.
std::optional<Capsule> inscribedCapsule(const fcl::CollisionObjectd& object);

/// The points of the segments p0-p1 and q0-q1 nearest each other.
struct NearestPoints {
  Eigen::Vector3d on_p, on_q;
};
NearestPoints nearestPoints(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                            const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

/// The distance between the segments p0-p1 and q0-q1.
inline double segmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  const NearestPoints nearest = nearestPoints(p0, p1, q0, q1);
  return (nearest.on_p - nearest.on_q).norm();
}

/// True when the capsules share a point: the shapes they lie in overlap.
inline bool capsulesOverlap(const Capsule& c, const Capsule& d) {
  return segmentDistance(c.a, c.b, d.a, d.b) < c.radius + d.radius;
}

}  // namespace reachgraph::detail
