#include "planning/collision/detail/separating_axes.h"

#include <random>
#include <vector>

#include "planning/collision/detail/fcl_geometry.h"
#include "planning/collision/detail/narrow_phase.h"
#include "planning/geometry/pose.h"

#include <catch2/catch.hpp>
#include <fcl/fcl.h>

namespace reachgraph::detail {
namespace {

bool fclTouches(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

// Shapes of the built-in cells: arm links, a hand's palm and finger, a
// standing cylinder, a sphere; posed at random near one another, some
// turned only about z as cylinders stand on a table.
const std::vector<Shape>& shapes() {
  static const std::vector<Shape> all = {Cylinder{0.03, 0.12},    Cylinder{0.054, 0.36},
                                         Cylinder{0.0375, 0.04},  Box{{0.02, 0.024, 0.10}},
                                         Box{{0.10, 0.10, 0.04}}, Sphere{0.03}};
  return all;
}

TEST_CASE("what the separating axes prove apart, FCL finds apart", "[collision]") {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto random_pose = [&](bool upright) {
    const Eigen::Quaterniond turn =
        upright ? Eigen::Quaterniond(Eigen::AngleAxisd(M_PI * unit(rng), Eigen::Vector3d::UnitZ()))
                : Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)).normalized();
    return makePose(0.12 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)), turn);
  };
  int apart = 0, proven = 0;
  for (int i = 0; i < 30000; ++i) {
    const std::size_t n = shapes().size();
    const fcl::CollisionObjectd a(makeFclGeometry(shapes()[i % n]), random_pose(i % 3 == 0));
    const fcl::CollisionObjectd b(makeFclGeometry(shapes()[(i / n) % n]), random_pose(i % 5 == 0));
    const bool touches = fclTouches(a, b);
    if (provenApart(a, b, 0.0)) {
      ++proven;
      CHECK_FALSE(touches);
    }
    if (!touches) ++apart;
    // The narrow phase, with this test inside, answers as FCL does.
    CHECK(narrowPhase(&a, &b) == touches);
  }
  // Most pairs FCL finds apart the test proves apart (the rest go to GJK).
  CHECK(proven > apart / 2);
}

TEST_CASE("separating axes: a margin, two boxes, and shapes they do not know", "[collision]") {
  const auto cylinder = makeFclGeometry(Shape{Cylinder{0.05, 0.2}});
  // Two standing cylinders 0.1 m + 1 mm apart, centre to centre 0.101 m.
  const fcl::CollisionObjectd a(cylinder, makePose(Eigen::Vector3d::Zero()));
  const fcl::CollisionObjectd b(cylinder, makePose(Eigen::Vector3d(0.101, 0.0, 0.0)));
  CHECK(provenApart(a, b, 0.0));
  CHECK(provenApart(a, b, 0.0009));
  CHECK_FALSE(provenApart(a, b, 0.0011));
  // Lying across the other's top face, 1 mm above it.
  const fcl::CollisionObjectd lying(
      cylinder,
      makePose(Eigen::Vector3d(0.0, 0.0, 0.151),
               Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))));
  CHECK(provenApart(a, lying, 0.0));
  CHECK_FALSE(fclTouches(a, lying));
  // Two boxes: their oriented boxes are exact, nothing to prove here.
  const auto box = makeFclGeometry(Shape{Box{{0.1, 0.1, 0.1}}});
  const fcl::CollisionObjectd box_a(box, makePose(Eigen::Vector3d::Zero()));
  const fcl::CollisionObjectd box_b(box, makePose(Eigen::Vector3d(1.0, 0.0, 0.0)));
  CHECK_FALSE(provenApart(box_a, box_b, 0.0));
  auto tetrahedron = std::make_shared<TriangleMesh>();
  tetrahedron->vertices = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}};
  tetrahedron->triangles = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  const fcl::CollisionObjectd mesh(makeFclGeometry(Shape{Mesh{tetrahedron}}),
                                   makePose(Eigen::Vector3d(1.0, 0.0, 0.0)));
  CHECK_FALSE(provenApart(a, mesh, 0.0));
}

}  // namespace
}  // namespace reachgraph::detail
