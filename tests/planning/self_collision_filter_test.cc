#include "planning/collision/self_collision_filter.h"

#include <algorithm>
#include <random>

#include "planning/collision/detail/fcl_geometry.h"
#include "planning/robot/builtin_cells.h"

#include <catch2/catch.hpp>
#include <fcl/fcl.h>

namespace reachgraph {
namespace {

// Whether bodies a and b of the robot touch at joint values q, by FCL alone.
bool bodiesTouch(const RobotModel& robot, int a, int b, const Eigen::VectorXd& q) {
  std::vector<Pose> X_BF;
  robot.chain.framePoses(q, &X_BF);
  auto posed = [&](int i) {
    const CollisionBody& body = robot.bodies[i];
    return fcl::CollisionObjectd(detail::makeFclGeometry(body.shape), X_BF[body.frame] * body.X_FS);
  };
  const fcl::CollisionObjectd first = posed(a), second = posed(b);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&first, &second, request, result) > 0;
}

Eigen::VectorXd randomConfiguration(const RobotModel& robot, std::mt19937_64* rng) {
  Eigen::VectorXd q(robot.chain.dof());
  for (int i = 0; i < q.size(); ++i) {
    const ChainJoint& joint = robot.chain.joints()[i];
    q[i] = std::uniform_real_distribution<double>(joint.lower, joint.upper)(*rng);
  }
  return q;
}

TEST_CASE("pairs proven apart are two joints apart and never touch at sampled joint values",
          "[collision]") {
  const RobotModel& ur5 = builtinCell("dual_ur5")->robots[0];
  const auto pairs = pairsThatNeverTouch(ur5);
  REQUIRE_FALSE(pairs.empty());
  std::mt19937_64 rng(3);
  for (const auto& [a, b] : pairs) {
    INFO("bodies " << a << " and " << b);
    CHECK(std::abs(ur5.bodies[a].frame - ur5.bodies[b].frame) == 2);
    for (int sample = 0; sample < 3000; ++sample) {
      const Eigen::VectorXd q = randomConfiguration(ur5, &rng);
      if (bodiesTouch(ur5, a, b, q)) FAIL("they touch at " << q.transpose());
    }
  }
  SelfCollisionMemory memory(1);
  CHECK(memory.pairsThatNeverTouch(ur5) == pairs);
  CHECK(memory.pairsThatNeverTouch(ur5) == pairs);
  CHECK(memory.size() == 1);
}

TEST_CASE("a pair two joints apart that can touch is not proven apart", "[collision]") {
  const RobotModel& ur5 = builtinCell("dual_ur5")->robots[0];
  const auto pairs = pairsThatNeverTouch(ur5);
  // Every pair two joints apart that some sampled configuration brings
  // together must be missing from the list.
  std::mt19937_64 rng(5);
  int touching_pairs = 0;
  for (std::size_t a = 0; a < ur5.bodies.size(); ++a) {
    for (std::size_t b = a + 1; b < ur5.bodies.size(); ++b) {
      if (std::abs(ur5.bodies[a].frame - ur5.bodies[b].frame) != 2) continue;
      bool touched = false;
      for (int sample = 0; sample < 4000 && !touched; ++sample)
        touched = bodiesTouch(ur5, static_cast<int>(a), static_cast<int>(b),
                              randomConfiguration(ur5, &rng));
      if (!touched) continue;
      ++touching_pairs;
      INFO("bodies " << a << " and " << b << " touch");
      CHECK(std::find(pairs.begin(), pairs.end(), std::pair<int, int>(a, b)) == pairs.end());
    }
  }
  CHECK(touching_pairs > 0);  // the wrist and the hand do, for one
}

}  // namespace
}  // namespace reachgraph
