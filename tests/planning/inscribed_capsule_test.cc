#include "planning/collision/detail/inscribed_capsule.h"

#include <random>

#include "planning/collision/detail/fcl_geometry.h"
#include "planning/geometry/pose.h"

#include <catch2/catch.hpp>
#include <fcl/fcl.h>

namespace reachgraph::detail {
namespace {

TEST_CASE("segment distance: crossing, parallel, skew, and degenerate segments", "[collision]") {
  using V = Eigen::Vector3d;
  CHECK(segmentDistance(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 0), V(0, 1, 0)) ==
        Approx(0.0).margin(1e-15));
  CHECK(segmentDistance(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 2), V(0, 1, 2)) == Approx(2.0));
  CHECK(segmentDistance(V(0, 0, 0), V(1, 0, 0), V(0, 0.5, 0), V(1, 0.5, 0)) ==
        Approx(0.5));  // parallel
  CHECK(segmentDistance(V(0, 0, 0), V(1, 0, 0), V(3, 0, 0), V(4, 0, 0)) ==
        Approx(2.0));  // collinear, apart
  CHECK(segmentDistance(V(0, 0, 0), V(1, 0, 0), V(2, 1, 0), V(3, 5, 0)) ==
        Approx(std::sqrt(2.0)));  // ends nearest
  CHECK(segmentDistance(V(0, 0, 0), V(0, 0, 0), V(1, -1, 1), V(1, 1, 1)) ==
        Approx(std::sqrt(2.0)));  // a point
  CHECK(segmentDistance(V(2, 0, 0), V(2, 0, 0), V(0, 0, 0), V(0, 0, 0)) ==
        Approx(2.0));  // two points
}

// Points on the capsule's surface, by FCL: each a tiny sphere that must be
// inside the shape (touching it, and not reaching past its own box).
TEST_CASE("the inscribed capsule lies inside its shape", "[collision]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Quaterniond tilted(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  for (const Shape& shape :
       {Shape{Cylinder{0.03, 0.12}}, Shape{Cylinder{0.05, 0.04}}, Shape{Box{{0.02, 0.024, 0.10}}},
        Shape{Box{{0.10, 0.10, 0.04}}}, Shape{Sphere{0.04}}}) {
    const fcl::CollisionObjectd object(makeFclGeometry(shape),
                                       makePose(Eigen::Vector3d(0.3, -0.2, 0.5), tilted));
    const auto capsule = inscribedCapsule(object);
    REQUIRE(capsule);
    CHECK(capsule->radius > 0.0);
    for (int i = 0; i < 200; ++i) {
      const double s = 0.5 * (unit(rng) + 1.0);
      Eigen::Vector3d direction(unit(rng), unit(rng), unit(rng));
      direction.normalize();
      // Just inside the capsule's surface.
      const Eigen::Vector3d point =
          capsule->a + s * (capsule->b - capsule->a) + 0.999 * capsule->radius * direction;
      const fcl::CollisionObjectd probe(std::make_shared<fcl::Sphered>(1e-6), makePose(point));
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      CHECK(fcl::collide(&object, &probe, request, result) > 0);
    }
  }
  auto tetrahedron = std::make_shared<TriangleMesh>();
  tetrahedron->vertices = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}};
  tetrahedron->triangles = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  const fcl::CollisionObjectd mesh(makeFclGeometry(Shape{Mesh{tetrahedron}}), Pose::Identity());
  CHECK_FALSE(inscribedCapsule(mesh));
}

TEST_CASE("where inscribed capsules meet, FCL finds the shapes touching", "[collision]") {
  // The narrow phase answers from the capsules without GJK: it must never
  // call touching what FCL calls apart. Random poses of a hand finger, an
  // arm link and a standing cylinder, near one another.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::vector<Shape> shapes = {Cylinder{0.03, 0.12}, Box{{0.02, 0.024, 0.10}},
                                     Cylinder{0.06, 0.4}, Box{{0.10, 0.10, 0.04}}, Sphere{0.03}};
  int met = 0;
  for (int i = 0; i < 4000; ++i) {
    auto random_pose = [&] {
      return makePose(0.08 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)),
                      Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)).normalized());
    };
    const fcl::CollisionObjectd a(makeFclGeometry(shapes[i % shapes.size()]), random_pose());
    const fcl::CollisionObjectd b(makeFclGeometry(shapes[(i / shapes.size()) % shapes.size()]),
                                  random_pose());
    if (!capsulesOverlap(*inscribedCapsule(a), *inscribedCapsule(b))) continue;
    ++met;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    CHECK(fcl::collide(&a, &b, request, result) > 0);
  }
  CHECK(met > 500);
}

}  // namespace
}  // namespace reachgraph::detail
