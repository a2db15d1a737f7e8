#include "planning/kinematics/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "planning/geometry/pose.h"
#include "planning/kinematics/kinematic_chain.h"
#include "planning/kinematics/numeric_inverse_kinematics.h"
#include "planning/kinematics/ur_inverse_kinematics.h"
#include "tests/support/ur5_chain.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

constexpr double kPositionTolerance = 1e-6;  // m: what the tests demand of every solution
constexpr double kRotationTolerance = 1e-6;  // rad
constexpr double kSameJoint = 1e-6;          // rad: "the source configuration is among them"

using testing::configuration;
using testing::revolute;
using testing::ur5Chain;

// A UR arm laid out as its DH table (every axis z, like the ROS 2
// ur_description): joint i's origin is DH link i-1's Tz(d) Tx(a) Rx(alpha).
KinematicChain dhLayoutChain(double d1, double a2, double a3, double d4, double d5, double d6) {
  const double d[6] = {d1, 0, 0, d4, d5, d6};
  const double a[6] = {0, a2, a3, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  const auto link = [&](int i) {
    return Pose(Eigen::Translation3d(a[i], 0, d[i]) *
                Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()));
  };
  std::vector<ChainJoint> joints;
  for (int i = 0; i < 6; ++i) {
    joints.push_back(revolute("joint_" + std::to_string(i + 1),
                              i == 0 ? Pose::Identity() : link(i - 1), Eigen::Vector3d::UnitZ(),
                              i == 2 ? M_PI : 2 * M_PI));
  }
  return KinematicChain(std::move(joints), link(5));
}

// An industrial arm with a spherical wrist (axes 4, 5, 6 meet): not UR-like.
KinematicChain sphericalWristChain() {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  std::vector<ChainJoint> joints = {
      revolute("a1", makePose({0, 0, 0.4}), z, M_PI),
      revolute("a2", makePose({0.025, 0, 0}), y, M_PI),
      revolute("a3", makePose({0, 0, 0.455}), y, 2.5),
      revolute("a4", makePose({0.42, 0, 0.035}), x, M_PI),
      revolute("a5", makePose({0, 0, 0}), y, 2.0),
      revolute("a6", makePose({0, 0, 0}), x, M_PI),
  };
  return KinematicChain(std::move(joints), makePoseRpy({0.08, 0, 0}, 0, M_PI / 2, 0));
}

KinematicChain planarThreeLinkChain() {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  std::vector<ChainJoint> joints = {
      revolute("p1", Pose::Identity(), z, M_PI),
      revolute("p2", makePose({0.4, 0, 0}), z, M_PI),
      revolute("p3", makePose({0.3, 0, 0}), z, M_PI),
  };
  return KinematicChain(std::move(joints), makePose({0.1, 0, 0}));
}

// Uniform from the generator's raw bits: identical on every standard library.
double uniform(std::mt19937_64* rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>((*rng)() >> 11) * 0x1.0p-53;
}

Eigen::VectorXd randomConfiguration(std::mt19937_64* rng, const KinematicChain& chain) {
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    q[i] = uniform(rng, chain.joints()[i].lower, chain.joints()[i].upper);
  }
  return q;
}

std::string describe(const Eigen::VectorXd& q) {
  std::ostringstream out;
  out.precision(17);
  out << "[" << q.transpose() << "]";
  return out.str();
}

// What is wrong with one returned solution, or empty when it is valid.
std::string solutionProblem(const KinematicChain& chain, const Pose& X_BT,
                            const Eigen::VectorXd& q) {
  if (q.size() != chain.dof()) return "wrong size";
  if (!q.allFinite()) return "not finite: " + describe(q);
  if (!chain.withinLimits(q)) return "outside limits: " + describe(q);
  const Pose X_BT_reached = chain.tipPose(q);
  const double translation = translationDistance(X_BT_reached, X_BT);
  const double rotation = rotationDistance(X_BT_reached, X_BT);
  if (translation > kPositionTolerance || rotation > kRotationTolerance) {
    std::ostringstream out;
    out << describe(q) << " misses the pose by " << translation << " m, " << rotation << " rad";
    return out.str();
  }
  return "";
}

bool contains(const std::vector<Eigen::VectorXd>& solutions, const Eigen::VectorXd& q) {
  return std::any_of(solutions.begin(), solutions.end(), [&](const Eigen::VectorXd& s) {
    return (s - q).cwiseAbs().maxCoeff() <= kSameJoint;
  });
}

// Round trips through the solver; failures carry the seed and configuration.
struct RoundTrip {
  int poses = 0;
  int solved = 0;        ///< poses with at least one solution
  int source_found = 0;  ///< poses whose source configuration came back
  int invalid = 0;       ///< returned solutions that are not valid
  int duplicated = 0;    ///< poses with two solutions within 1e-9 of each other
  std::size_t most_solutions = 0;
  std::string first_problem;
};

// The copy of q, shifted by whole turns within limits, that has each joint
// nearest zero: what the closed-form solver returns unless asked for all turns.
Eigen::VectorXd nearestZeroTurn(const KinematicChain& chain, const Eigen::VectorXd& q) {
  Eigen::VectorXd out = q;
  for (int i = 0; i < chain.dof(); ++i) {
    for (int turns = -3; turns <= 3; ++turns) {
      const double value = q[i] + turns * 2 * M_PI;
      if (value >= chain.joints()[i].lower - 1e-12 && value <= chain.joints()[i].upper + 1e-12 &&
          std::abs(value) < std::abs(out[i])) {
        out[i] = value;
      }
    }
  }
  return out;
}

RoundTrip roundTrips(const KinematicChain& chain, const InverseKinematics& ik, int poses,
                     std::uint64_t seed, bool check_distinct, bool expect_nearest_zero = false) {
  RoundTrip result;
  std::mt19937_64 rng(seed);
  for (int pose = 0; pose < poses; ++pose) {
    const Eigen::VectorXd q = randomConfiguration(&rng, chain);
    const Pose X_BT = chain.tipPose(q);
    const std::vector<Eigen::VectorXd> solutions = ik.solve(X_BT);
    ++result.poses;
    result.most_solutions = std::max(result.most_solutions, solutions.size());
    if (!solutions.empty()) ++result.solved;
    if (contains(solutions, expect_nearest_zero ? nearestZeroTurn(chain, q) : q)) {
      ++result.source_found;
    } else if (result.first_problem.empty()) {
      result.first_problem = "seed " + std::to_string(seed) + " pose " + std::to_string(pose) +
                             ": source " + describe(q) + " not among " +
                             std::to_string(solutions.size()) + " solutions";
    }
    for (const Eigen::VectorXd& s : solutions) {
      const std::string problem = solutionProblem(chain, X_BT, s);
      if (problem.empty()) continue;
      ++result.invalid;
      if (result.first_problem.empty()) {
        result.first_problem = "source " + describe(q) + ": " + problem;
      }
    }
    if (check_distinct) {
      for (std::size_t i = 0; i < solutions.size(); ++i) {
        for (std::size_t j = i + 1; j < solutions.size(); ++j) {
          if ((solutions[i] - solutions[j]).cwiseAbs().maxCoeff() <= 1e-9) ++result.duplicated;
        }
      }
    }
  }
  return result;
}

// Sets q[1] (shoulder lift) so the wrist centre lies in the plane of axes 1
// and 2: the UR shoulder singularity, where the two shoulder solutions merge;
// with d4 = 0 it puts the wrist centre on the base axis.
void makeShoulderSingular(const KinematicChain& chain, Eigen::VectorXd* q) {
  const auto offPlane = [&](double q2) {
    Eigen::VectorXd trial = *q;
    trial[1] = q2;
    std::vector<Pose> X_BF;
    chain.framePoses(trial, &X_BF);
    const Pose X_BJ1 = X_BF[0] * chain.joints()[0].X_PJ;
    const Pose X_BJ2 = X_BF[1] * chain.joints()[1].X_PJ;
    const Eigen::Vector3d z0 = X_BJ1.linear() * chain.joints()[0].axis;
    const Eigen::Vector3d z1 = X_BJ2.linear() * chain.joints()[1].axis;
    const Eigen::Vector3d wrist_centre = (X_BF[5] * chain.joints()[5].X_PJ).translation();
    return (wrist_centre - X_BJ1.translation()).dot(z0.cross(z1).normalized());
  };
  double lo = -M_PI;
  const double step = 2 * M_PI / 64;
  while (lo < M_PI && (offPlane(lo) > 0) == (offPlane(lo + step) > 0)) lo += step;
  REQUIRE(lo < M_PI);
  double hi = lo + step;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((offPlane(mid) > 0) == (offPlane(lo) > 0)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  (*q)[1] = 0.5 * (lo + hi);
}

double smallestSingularValue(const KinematicChain& chain, const Eigen::VectorXd& q) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(chain.jacobian(q)).singularValues().minCoeff();
}

void checkAllValid(const KinematicChain& chain, const Pose& X_BT,
                   const std::vector<Eigen::VectorXd>& solutions) {
  for (const Eigen::VectorXd& s : solutions) {
    const std::string problem = solutionProblem(chain, X_BT, s);
    INFO(problem);
    CHECK(problem.empty());
  }
}

}  // namespace

TEST_CASE("A UR5 chain is detected as UR and gets the published DH table", "[ik]") {
  const KinematicChain chain = ur5Chain();
  const std::unique_ptr<InverseKinematics> dut = makeInverseKinematics(chain);
  REQUIRE(dut);
  CHECK(dut->name() == "ur_analytic");

  const std::unique_ptr<UrInverseKinematics> ur = UrInverseKinematics::tryCreate(chain);
  REQUIRE(ur);
  const UrDhParameters& dh = ur->parameters();
  CHECK(dh.d1 == Approx(0.089159).margin(1e-12));
  CHECK(dh.a2 == Approx(-0.425).margin(1e-12));
  CHECK(dh.a3 == Approx(-0.39225).margin(1e-12));
  CHECK(dh.d4 == Approx(0.10915).margin(1e-12));
  CHECK(dh.d5 == Approx(0.09465).margin(1e-12));
  CHECK(dh.d6 == Approx(0.0823).margin(1e-12));
  // The fixed transforms kinematic_chain_test finds: base Rz(pi), tool0 = DH frame 6.
  CHECK(dh.X_B0.isApprox(Pose(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ())), 1e-12));
  CHECK(dh.X_6T.isApprox(Pose::Identity(), 1e-12));
  for (int i = 0; i < 6; ++i) {
    CHECK(dh.sign[i] == 1.0);
    CHECK(dh.offset[i] == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("UR detection is geometric, not tied to one URDF layout", "[ik]") {
  SECTION("the DH-table layout with every axis z") {
    const KinematicChain chain =
        dhLayoutChain(0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823);
    CHECK(makeInverseKinematics(chain)->name() == "ur_analytic");
  }
  SECTION("a UR10-sized arm with a TCP and a tilted base") {
    const KinematicChain chain = dhLayoutChain(0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922);
    const std::vector<ChainJoint>& j = chain.joints();
    std::vector<ChainJoint> moved(j.begin(), j.end());
    moved[0].X_PJ = makePoseRpy({1.0, 2.0, 0.5}, M_PI, 0.3, -1.0) * moved[0].X_PJ;
    const KinematicChain dut(moved, chain.tipOffset() * makePoseRpy({0, 0.05, 0.2}, 0, 0, 1.0));
    CHECK(makeInverseKinematics(dut)->name() == "ur_analytic");
  }
  SECTION("reversed joint axes and shifted zero positions become DH signs and offsets") {
    std::vector<ChainJoint> joints = ur5Chain().joints();
    joints[2].axis = -joints[2].axis;
    joints[3].axis = -joints[3].axis;
    joints[5].axis = -joints[5].axis;
    // Turning a joint's origin about its own axis moves that joint's zero.
    joints[1].X_PJ = joints[1].X_PJ * Eigen::AngleAxisd(0.5, joints[1].axis);
    joints[3].X_PJ = joints[3].X_PJ * Eigen::AngleAxisd(-0.3, joints[3].axis);
    joints[4].X_PJ = joints[4].X_PJ * Eigen::AngleAxisd(1.2, joints[4].axis);
    const KinematicChain chain(joints, ur5Chain().tipOffset());
    const std::unique_ptr<UrInverseKinematics> dut = UrInverseKinematics::tryCreate(chain);
    REQUIRE(dut);
    const UrDhParameters& dh = dut->parameters();
    CHECK(dh.sign[2] == -1.0);
    CHECK(dh.sign[3] == -1.0);
    CHECK(dh.offset[1] == Approx(0.5).margin(1e-12));
    // Reversing axis 6 also turns x5 = z5 x z4 by pi.
    CHECK(dh.offset[4] == Approx(1.2 - M_PI).margin(1e-12));
    const RoundTrip trips = roundTrips(chain, *dut, 50, 11, false, true);
    INFO(trips.first_problem);
    CHECK(trips.source_found == trips.poses);
    CHECK(trips.invalid == 0);
  }
}

TEST_CASE("UR5 closed form round trip over 1000 configurations", "[ik]") {
  const KinematicChain chain = ur5Chain();
  const std::unique_ptr<InverseKinematics> dut = makeInverseKinematics(chain);
  REQUIRE(dut->name() == "ur_analytic");
  // By default: one solution per branch, each joint at its turn nearest zero.
  const RoundTrip branches = roundTrips(chain, *dut, 1000, 42, true, true);
  INFO(branches.first_problem);
  CHECK(branches.source_found == branches.poses);
  CHECK(branches.invalid == 0);
  CHECK(branches.duplicated == 0);
  CHECK(branches.most_solutions <= 8);
}

TEST_CASE("UR5 closed form round trip over 1000 configurations, every turn", "[ik]") {
  const KinematicChain chain = ur5Chain();
  IkOptions options;
  options.all_turns = true;
  const std::unique_ptr<InverseKinematics> dut = makeInverseKinematics(chain, options);
  REQUIRE(dut->name() == "ur_analytic");
  const RoundTrip trips = roundTrips(chain, *dut, 1000, 42, true);
  INFO(trips.first_problem);
  CHECK(trips.poses == 1000);
  CHECK(trips.source_found == trips.poses);
  CHECK(trips.invalid == 0);
  CHECK(trips.duplicated == 0);
  // 8 branches, each joint but the elbow with up to two turns in +-2 pi.
  CHECK(trips.most_solutions <= 8 * 32 * 3);
  CHECK(trips.most_solutions >= 64);
}

TEST_CASE("One turn of every joint gives at most 8 closed-form solutions", "[ik]") {
  // Limits (-pi, pi] leave one copy per branch: shoulder x2, wrist x2, elbow x2.
  std::vector<ChainJoint> joints = ur5Chain().joints();
  for (ChainJoint& joint : joints) {
    joint.lower = -M_PI;
    joint.upper = M_PI;
  }
  const KinematicChain chain(joints, ur5Chain().tipOffset());
  const std::unique_ptr<InverseKinematics> dut = makeInverseKinematics(chain);
  REQUIRE(dut->name() == "ur_analytic");
  const Eigen::VectorXd q = configuration({0.4, -1.1, 1.3, -0.9, 0.8, 0.3});
  const Pose X_BT = chain.tipPose(q);
  const std::vector<Eigen::VectorXd> solutions = dut->solve(X_BT);
  CHECK(solutions.size() == 8);
  CHECK(contains(solutions, q));
  checkAllValid(chain, X_BT, solutions);
  const RoundTrip trips = roundTrips(chain, *dut, 200, 49, true);
  INFO(trips.first_problem);
  CHECK(trips.most_solutions <= 8);
  CHECK(trips.source_found == trips.poses);
  CHECK(trips.duplicated == 0);
}

TEST_CASE("UR5 with a TCP and an arbitrary base pose round trips", "[ik]") {
  const Pose X_WB = makePoseRpy({0.4, -0.3, 0.75}, 0.2, -0.15, 2.0);
  const Pose X_FT = makePoseRpy({0.01, -0.02, 0.15}, 0.3, -0.2, 0.5);
  const KinematicChain chain = ur5Chain(X_WB, X_FT);
  const std::unique_ptr<InverseKinematics> dut = makeInverseKinematics(chain);
  REQUIRE(dut->name() == "ur_analytic");
  const RoundTrip trips = roundTrips(chain, *dut, 1000, 43, false, true);
  INFO(trips.first_problem);
  CHECK(trips.source_found == trips.poses);
  CHECK(trips.invalid == 0);
}

TEST_CASE("Chains that are not UR-like fall back to the numeric solver", "[ik]") {
  IkOptions options;
  options.seed = 5;
  SECTION("UR5 with its elbow axis tilted off the shoulder's") {
    const KinematicChain chain = ur5Chain(Pose::Identity(), Pose::Identity(),
                                          Eigen::Vector3d(0, std::cos(0.1), std::sin(0.1)));
    CHECK(UrInverseKinematics::tryCreate(chain) == nullptr);
    const std::unique_ptr<InverseKinematics> dut = makeInverseKinematics(chain, options);
    REQUIRE(dut->name() == "numeric_dls");
    const RoundTrip trips = roundTrips(chain, *dut, 100, 44, false);
    INFO(trips.first_problem);
    CHECK(trips.solved >= 95);
    CHECK(trips.invalid == 0);
  }
  SECTION("an arm with a spherical wrist") {
    const KinematicChain chain = sphericalWristChain();
    const std::unique_ptr<InverseKinematics> dut = makeInverseKinematics(chain, options);
    REQUIRE(dut->name() == "numeric_dls");
    const RoundTrip trips = roundTrips(chain, *dut, 100, 45, false);
    INFO(trips.first_problem);
    CHECK(trips.solved >= 95);
    CHECK(trips.invalid == 0);
  }
  SECTION("a prismatic joint") {
    std::vector<ChainJoint> joints = ur5Chain().joints();
    joints[5].type = JointType::kPrismatic;
    joints[5].lower = -0.1;
    joints[5].upper = 0.1;
    CHECK(makeInverseKinematics(KinematicChain(joints, Pose::Identity()))->name() == "numeric_dls");
  }
  SECTION("three joints: only exact solutions count") {
    const KinematicChain chain = planarThreeLinkChain();
    const std::unique_ptr<InverseKinematics> dut = makeInverseKinematics(chain, options);
    REQUIRE(dut->name() == "numeric_dls");
    const RoundTrip trips = roundTrips(chain, *dut, 30, 46, false);
    INFO(trips.first_problem);
    CHECK(trips.solved == trips.poses);
    CHECK(trips.invalid == 0);
    // Out of the arm's plane: the least-squares best is not a solution.
    const Pose X_BT = chain.tipPose(configuration({0.3, 0.4, -0.5})) * makePose({0, 0, 0.01});
    CHECK(dut->solve(X_BT).empty());
  }
}

TEST_CASE("Singular poses give valid solutions and no NaN", "[ik]") {
  const KinematicChain chain = ur5Chain();
  const std::unique_ptr<InverseKinematics> dut = makeInverseKinematics(chain);
  REQUIRE(dut->name() == "ur_analytic");
  std::mt19937_64 rng(47);
  for (int sample = 0; sample < 20; ++sample) {
    Eigen::VectorXd q = randomConfiguration(&rng, chain);
    const int kind = sample % 5;
    if (kind == 0) q[4] = 0.0;   // wrist: axes 4 and 6 line up
    if (kind == 1) q[4] = M_PI;  // wrist, flipped
    if (kind == 2) q[2] = 0.0;   // elbow stretched
    if (kind == 3) makeShoulderSingular(chain, &q);
    if (kind == 4) {  // all three at once
      q[2] = 0.0;
      q[4] = 0.0;
      makeShoulderSingular(chain, &q);
    }
    INFO("kind " << kind << ", q = " << describe(q));
    CHECK(smallestSingularValue(chain, q) < 1e-9);
    const Pose X_BT = chain.tipPose(q);
    const std::vector<Eigen::VectorXd> solutions = dut->solve(X_BT);
    CHECK_FALSE(solutions.empty());
    checkAllValid(chain, X_BT, solutions);
  }

  SECTION("a UR-like arm with d4 = 0 and its wrist centre on the base axis") {
    const KinematicChain zero_offset =
        dhLayoutChain(0.089159, -0.425, -0.39225, 0.0, 0.09465, 0.0823);
    const std::unique_ptr<InverseKinematics> solver = makeInverseKinematics(zero_offset);
    REQUIRE(solver->name() == "ur_analytic");
    for (int sample = 0; sample < 5; ++sample) {
      Eigen::VectorXd q = randomConfiguration(&rng, zero_offset);
      if (sample % 2 == 1) q[4] = 0.0;
      makeShoulderSingular(zero_offset, &q);
      const Pose X_BT = zero_offset.tipPose(q);
      const std::vector<Eigen::VectorXd> solutions = solver->solve(X_BT);
      INFO("q = " << describe(q));
      CHECK_FALSE(solutions.empty());
      checkAllValid(zero_offset, X_BT, solutions);
    }
  }
}

TEST_CASE("Poses out of reach have no solutions", "[ik]") {
  const Pose X_BT = makePoseRpy({2.0, 0.0, 0.3}, 0.1, 0.2, 0.3);
  const KinematicChain chain = ur5Chain();
  CHECK(makeInverseKinematics(chain)->solve(X_BT).empty());
  CHECK(makeInverseKinematics(ur5Chain(makePose({0.1, 0.2, 0}), makePose({0, 0, 0.15})))
            ->solve(X_BT)
            .empty());
  IkOptions options;
  options.restarts = 3;
  CHECK(NumericInverseKinematics(chain, options).solve(X_BT).empty());
  // The wrist centre on the base axis: 0.10915 m shoulder offset makes it unreachable.
  // Tool z points down, so the wrist centre is d6 = 0.0823 m above the tip.
  const Pose X_BT_axis = makePoseRpy({0, 0, 0.5}, M_PI, 0, 0);
  CHECK(makeInverseKinematics(chain)->solve(X_BT_axis).empty());
}

TEST_CASE("The numeric solver is deterministic and honours its seed", "[ik]") {
  const KinematicChain chain = sphericalWristChain();
  IkOptions options;
  options.seed = 1234;
  const NumericInverseKinematics dut(chain, options);
  const NumericInverseKinematics twin(chain, options);
  std::mt19937_64 rng(48);
  for (int sample = 0; sample < 5; ++sample) {
    const Eigen::VectorXd q = randomConfiguration(&rng, chain);
    const Pose X_BT = chain.tipPose(q);
    const std::vector<Eigen::VectorXd> first = dut.solve(X_BT);
    const std::vector<Eigen::VectorXd> second = dut.solve(X_BT);
    const std::vector<Eigen::VectorXd> third = twin.solve(X_BT);
    REQUIRE(first.size() == second.size());
    REQUIRE(first.size() == third.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
      CHECK(first[i] == second[i]);
      CHECK(first[i] == third[i]);
    }
    checkAllValid(chain, X_BT, first);

    // Near a solution, solveNear returns the one next to the seed.
    Eigen::VectorXd seed = q;
    seed.array() += 0.02;
    const std::vector<Eigen::VectorXd> near = dut.solveNear(X_BT, seed);
    REQUIRE(near.size() == 1);
    CHECK((near[0] - q).norm() < 1e-6);
    checkAllValid(chain, X_BT, near);
  }
  CHECK_THROWS_AS(dut.solveNear(Pose::Identity(), Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST_CASE("Inverse kinematics misuse throws", "[ik]") {
  CHECK_THROWS_AS(makeInverseKinematics(KinematicChain()), std::invalid_argument);
  IkOptions bad;
  bad.position_tolerance = 0.0;
  CHECK_THROWS_AS(makeInverseKinematics(ur5Chain(), bad), std::invalid_argument);
  CHECK_THROWS_AS(NumericInverseKinematics(sphericalWristChain(), bad), std::invalid_argument);
  IkOptions negative;
  negative.restarts = -1;
  CHECK_THROWS_AS(NumericInverseKinematics(sphericalWristChain(), negative), std::invalid_argument);
}

}  // namespace reachgraph
