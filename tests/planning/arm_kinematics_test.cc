#include "planning/kinematics/arm_kinematics.h"

#include <vector>

#include "tests/support/ur5_chain.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

using testing::ur5Chain;

// A reachable pose in front of the arm, the tool pointing down.
Pose poseInFront(double x) {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(x, 0.15, 0.25);
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return X;
}

TEST_CASE("kinematics answers come from the memory the second time, the same as solved",
          "[kinematics]") {
  KinematicsMemory memory(1u << 20);
  const KinematicChain chain = ur5Chain();
  const ArmKinematics unkept(chain, {}, nullptr);
  const Pose X_a = poseInFront(0.40);
  Pose X_b = X_a;
  X_b.translation().z() += 0.10;

  for (int round = 0; round < 2; ++round) {
    // A new ArmKinematics each round, as each request makes its own.
    const ArmKinematics kept(chain, {}, &memory);
    const std::vector<Eigen::VectorXd> solutions = kept.solve(X_a);
    REQUIRE_FALSE(solutions.empty());
    CHECK(solutions == unkept.solve(X_a));
    const auto on_branch = kept.solveOnBranch(X_b, solutions.front());
    REQUIRE(on_branch);
    CHECK(*on_branch == *unkept.solveOnBranch(X_b, solutions.front()));
    const auto line = kept.straightLine(solutions.front(), X_a, *on_branch, X_b);
    REQUIRE(line);
    CHECK(*line == *unkept.straightLine(solutions.front(), X_a, *on_branch, X_b));
    CHECK(line->front() == solutions.front());
    CHECK(line->back() == *on_branch);
    const auto moved = kept.straightMove(solutions.front(), X_a, Eigen::Vector3d(0, 0, 0.10));
    REQUIRE(moved);
    CHECK(*moved == *line);
    // Out of reach: no answer, and that is kept too.
    CHECK(kept.solve(poseInFront(3.0)).empty());

    const KinematicsMemory::Stats stats = memory.stats();
    CHECK(stats.answers ==
          4);  // two solves, the branch, the line: straightMove asked the last two again
    if (round == 0) {
      CHECK(stats.misses == 4);
      CHECK(stats.hits == 2);
    } else {
      CHECK(stats.misses == 4);
      CHECK(stats.hits == 8);
    }
  }
}

TEST_CASE("kinematics answers of one arm are never taken for another's", "[kinematics]") {
  KinematicsMemory memory(1u << 20);
  const KinematicChain chain = ur5Chain();
  std::vector<ChainJoint> joints = chain.joints();
  joints[0].lower = -1.0;  // the same arm with a narrower base joint: other answers
  joints[0].upper = 1.0;
  const KinematicChain narrower(joints, chain.tipOffset());
  const ArmKinematics first(chain, {}, &memory);
  const ArmKinematics second(narrower, {}, &memory);
  const ArmKinematics first_again(chain, {}, &memory);
  const Pose X = poseInFront(0.40);
  const auto wide = first.solve(X);
  const auto narrow = second.solve(X);
  CHECK(narrow.size() < wide.size());
  CHECK(narrow == ArmKinematics(narrower, {}, nullptr).solve(X));
  CHECK(first_again.solve(X) == wide);
  CHECK(memory.stats().arms == 2);
  CHECK(memory.stats().misses == 2);
  CHECK(memory.stats().hits == 1);
}

TEST_CASE("the kinematics memory keeps within its bytes, the least recently asked going first",
          "[kinematics]") {
  KinematicsMemory memory(4096);
  const ArmKinematics kept(ur5Chain(), {}, &memory);
  for (int i = 0; i < 40; ++i) kept.solve(poseInFront(0.30 + 0.005 * i));
  const KinematicsMemory::Stats stats = memory.stats();
  CHECK(stats.bytes <= 4096);
  CHECK(stats.answers > 0);
  CHECK(stats.answers < 40);
  // The newest is still there; the first has gone.
  const std::uint64_t misses = stats.misses;
  kept.solve(poseInFront(0.30 + 0.005 * 39));
  CHECK(memory.stats().misses == misses);
  kept.solve(poseInFront(0.30));
  CHECK(memory.stats().misses == misses + 1);
}

}  // namespace
}  // namespace reachgraph
