#include "planning/collision/detail/narrow_phase.h"

#include <optional>

#include "planning/collision/detail/inscribed_capsule.h"
#include "planning/collision/detail/separating_axes.h"
#include "planning/geometry/pose.h"

namespace reachgraph::detail {

namespace {

// Farther apart than this (m), FCL's GJK never reports a contact: a pair
// proven apart by more is apart by FCL's answer too.
constexpr double kBeyondGjkTolerance = 1e-6;

}  // namespace

fcl::OBBd orientedBox(const fcl::CollisionObjectd& object) {
  const fcl::AABBd& local = object.collisionGeometry()->aabb_local;
  const Pose& X = object.getTransform();
  return fcl::OBBd(X.linear(), X * local.center(), 0.5 * (local.max_ - local.min_));
}

bool narrowPhase(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b) {
  // Apart is the common answer where the world boxes overlap (an arm link
  // at an angle, a cylinder beside the hand, a link over a cylinder's top),
  // and exact projections on a few axes prove most of those at a fraction
  // of GJK; oriented boxes on fifteen axes, looser round a cylinder, some
  // of the rest.
  if (provenApart(*a, *b, kBeyondGjkTolerance)) return false;
  if (!orientedBox(*a).overlap(orientedBox(*b))) return false;
  // Touching is the common answer past that in clutter (a hand among
  // cylinders): capsules inside both shapes that meet prove it at a
  // fraction of GJK.
  const std::optional<Capsule> inside_a = inscribedCapsule(*a);
  if (inside_a) {
    const std::optional<Capsule> inside_b = inscribedCapsule(*b);
    if (inside_b && capsulesOverlap(*inside_a, *inside_b)) return true;
  }
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(a, b, request, result) > 0;
}

}  // namespace reachgraph::detail
