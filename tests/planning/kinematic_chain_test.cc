#include "planning/kinematics/kinematic_chain.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "planning/geometry/pose.h"
#include "tests/support/ur5_chain.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

using testing::configuration;
using testing::ur5Chain;

// Universal Robots' published DH model: the flange in DH frame 0.
Pose publishedDhFlange(const Eigen::VectorXd& q) {
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  Pose X_06 = Pose::Identity();
  for (int i = 0; i < 6; ++i) {
    X_06 = X_06 * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) *
           Eigen::Translation3d(a[i], 0, d[i]) *
           Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
  }
  return X_06;
}

Eigen::VectorXd randomConfiguration(std::mt19937_64* rng, const KinematicChain& chain) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    q[i] =
        chain.joints()[i].lower + (chain.joints()[i].upper - chain.joints()[i].lower) * unit(*rng);
  }
  return q;
}

Eigen::Matrix3d rotationFromColumns(const Eigen::Vector3d& x, const Eigen::Vector3d& y,
                                    const Eigen::Vector3d& z) {
  Eigen::Matrix3d R;
  R << x, y, z;
  return R;
}

void checkPose(const Pose& X_actual, const Eigen::Vector3d& p_expected,
               const Eigen::Matrix3d& R_expected) {
  INFO("translation " << X_actual.translation().transpose() << ", expected "
                      << p_expected.transpose());
  CHECK((X_actual.translation() - p_expected).norm() < 1e-12);
  INFO("rotation\n" << X_actual.linear() << "\nexpected\n" << R_expected);
  CHECK((X_actual.linear() - R_expected).norm() < 1e-12);
}

}  // namespace

TEST_CASE("UR5 forward kinematics matches poses worked out by hand", "[kinematic_chain]") {
  const KinematicChain dut = ur5Chain();
  REQUIRE(dut.dof() == 6);
  // Link orientations at q = 0: shoulder_lift and wrist_1 each pitch by pi/2,
  // so links 2-3 are Ry(pi/2) and links 4-6 are Ry(pi); tool0 adds Rx(-pi/2).
  // Tool0's axes at q = 0 are Ry(pi) Rx(-pi/2) e_x = -x, e_y -> +z, e_z -> +y.
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d ey = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d R_home = rotationFromColumns(-ex, ez, ey);

  SECTION("q = 0: stretched along +x") {
    // x: upper arm 0.425 + forearm 0.39225 = 0.81725 (Ry(pi/2) turns the
    //    links' z offsets into world x).
    // y: 0.13585 - 0.1197 + 0.093 (wrist_2) + 0.0823 (tool0) = 0.19145.
    // z: 0.089159 (shoulder) - 0.09465 (wrist_3 offset, along Ry(pi) z = -z)
    //    = -0.005491.
    checkPose(dut.tipPose(Eigen::VectorXd::Zero(6)), {0.81725, 0.19145, -0.005491}, R_home);
  }
  SECTION("shoulder pan pi/2: the whole arm turns about z") {
    // Rz(pi/2) maps (x, y, z) to (-y, x, z).
    checkPose(dut.tipPose(configuration({M_PI / 2, 0, 0, 0, 0, 0})), {-0.19145, 0.81725, -0.005491},
              rotationFromColumns(-ey, ez, -ex));
  }
  SECTION("shoulder lift -pi/2: the arm points up") {
    // Rotation about the world y axis through (x, z) = (0, 0.089159) by -pi/2
    // maps an offset (dx, dz) to (-dz, dx): tool0's offset at q = 0 is
    // (0.81725, -0.09465), so x = 0.09465 and z = 0.089159 + 0.81725 = 0.906409.
    // Orientation Ry(-pi/2) R_home: -x -> (0, 0, -1), z -> (-1, 0, 0), y -> y.
    checkPose(dut.tipPose(configuration({0, -M_PI / 2, 0, 0, 0, 0})), {0.09465, 0.19145, 0.906409},
              rotationFromColumns(-ez, -ex, ey));
  }
  SECTION("shoulder -pi/2, elbow +pi/2: an L, upper arm up and forearm out") {
    // The elbow axis rises to (x, z) = (0, 0.089159 + 0.425 = 0.514159); the
    // two rotations cancel, so everything past the elbow keeps its q = 0
    // offset from it: (0.81725 - 0.425, -0.005491 - 0.089159) = (0.39225,
    // -0.09465), giving x = 0.39225, z = 0.514159 - 0.09465 = 0.419509.
    checkPose(dut.tipPose(configuration({0, -M_PI / 2, M_PI / 2, 0, 0, 0})),
              {0.39225, 0.19145, 0.419509}, R_home);
  }
  SECTION("wrist 2 pi/2: the flange swings about the vertical wrist axis") {
    // Wrist 2's axis is Ry(pi) z = -z through (0.81725, 0.10915); +pi/2 about
    // -z is Rz(-pi/2), mapping (x, y) to (y, -x): the 0.0823 y offset becomes
    // +x, so x = 0.81725 + 0.0823 = 0.89955, y = 0.10915.
    // Orientation Rz(-pi/2) R_home: -x -> +y, z -> z, y -> +x.
    checkPose(dut.tipPose(configuration({0, 0, 0, 0, M_PI / 2, 0})), {0.89955, 0.10915, -0.005491},
              rotationFromColumns(ey, ez, ex));
  }
}

TEST_CASE("UR5 URDF layout equals the published DH model", "[kinematic_chain]") {
  // Fixed transforms between the two descriptions: the URDF base is the DH
  // base turned by pi about z (X_B0 = Rz(pi), no translation), and tool0 IS DH
  // frame 6 (X_6T = identity): at q = 0 both have axes (-x, +z, +y) and origin
  // (0.81725, 0.19145, -0.005491) in the URDF base. Joint values are equal.
  const KinematicChain dut = ur5Chain();
  const Pose X_B0(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  const Pose X_6T = Pose::Identity();
  std::mt19937_64 rng(20130101);
  double worst_translation = 0.0;
  double worst_rotation = 0.0;
  for (int sample = 0; sample < 100; ++sample) {
    const Eigen::VectorXd q = randomConfiguration(&rng, dut);
    const Pose X_BT_urdf = dut.tipPose(q);
    const Pose X_BT_dh = X_B0 * publishedDhFlange(q) * X_6T;
    worst_translation = std::max(worst_translation, translationDistance(X_BT_urdf, X_BT_dh));
    worst_rotation = std::max(worst_rotation, rotationDistance(X_BT_urdf, X_BT_dh));
  }
  CHECK(worst_translation < 1e-12);
  CHECK(worst_rotation < 1e-12);
}

TEST_CASE("Frame poses end at the tip", "[kinematic_chain]") {
  const KinematicChain dut = ur5Chain();
  const Eigen::VectorXd q = configuration({0.3, -1.2, 1.9, -0.4, 1.1, 2.5});
  std::vector<Pose> X_BF;
  dut.framePoses(q, &X_BF);
  REQUIRE(X_BF.size() == 7);
  CHECK(X_BF[0].isApprox(Pose::Identity()));
  CHECK((X_BF[6] * dut.tipOffset()).isApprox(dut.tipPose(q), 1e-14));
}

TEST_CASE("The Jacobian matches finite differences", "[kinematic_chain]") {
  // A prismatic joint in the middle exercises both column kinds.
  std::vector<ChainJoint> joints(4);
  joints[0].axis = Eigen::Vector3d::UnitZ();
  joints[1].X_PJ = makePoseRpy({0.1, 0.05, 0.3}, 0.4, -0.2, 0.7);
  joints[1].axis = Eigen::Vector3d(1, 2, 0.5);
  joints[2].X_PJ = makePoseRpy({0.2, 0, 0.1}, 0, 0.3, 0);
  joints[2].type = JointType::kPrismatic;
  joints[2].axis = Eigen::Vector3d(0, 1, 1);
  joints[3].X_PJ = makePoseRpy({0, 0.3, 0}, -0.5, 0, 0.2);
  joints[3].axis = Eigen::Vector3d::UnitY();
  const KinematicChain mixed(joints, makePoseRpy({0.05, 0.1, 0.15}, 0.1, 0.2, 0.3));

  for (const KinematicChain& dut : {ur5Chain(), mixed}) {
    std::mt19937_64 rng(7);
    for (int sample = 0; sample < 10; ++sample) {
      const Eigen::VectorXd q = randomConfiguration(&rng, dut);
      const Eigen::MatrixXd J = dut.jacobian(q);
      REQUIRE(J.rows() == 6);
      REQUIRE(J.cols() == dut.dof());
      const double h = 1e-6;
      Eigen::MatrixXd J_numeric(6, dut.dof());
      for (int i = 0; i < dut.dof(); ++i) {
        Eigen::VectorXd q_plus = q;
        Eigen::VectorXd q_minus = q;
        q_plus[i] += h;
        q_minus[i] -= h;
        const Pose X_plus = dut.tipPose(q_plus);
        const Pose X_minus = dut.tipPose(q_minus);
        J_numeric.block<3, 1>(0, i) = (X_plus.translation() - X_minus.translation()) / (2 * h);
        // The angular velocity is the rotation vector of R+ R-^T over 2h.
        const Eigen::AngleAxisd turn(X_plus.linear() * X_minus.linear().transpose());
        J_numeric.block<3, 1>(3, i) = turn.angle() * turn.axis() / (2 * h);
      }
      INFO("q = " << q.transpose() << "\nJ =\n" << J << "\nfinite differences =\n" << J_numeric);
      CHECK((J - J_numeric).cwiseAbs().maxCoeff() < 1e-8);
    }
  }
}

TEST_CASE("Joint limits", "[kinematic_chain]") {
  const KinematicChain dut = ur5Chain();
  CHECK(dut.lowerLimits().isApprox(
      configuration({-2 * M_PI, -2 * M_PI, -M_PI, -2 * M_PI, -2 * M_PI, -2 * M_PI})));
  CHECK(dut.upperLimits().isApprox(
      configuration({2 * M_PI, 2 * M_PI, M_PI, 2 * M_PI, 2 * M_PI, 2 * M_PI})));
  CHECK(dut.withinLimits(Eigen::VectorXd::Zero(6)));
  CHECK(dut.withinLimits(configuration({2 * M_PI, -2 * M_PI, M_PI, 0, 0, 0})));
  CHECK_FALSE(dut.withinLimits(configuration({0, 0, M_PI + 1e-6, 0, 0, 0})));
  CHECK(dut.withinLimits(configuration({0, 0, M_PI + 1e-6, 0, 0, 0}), 1e-5));
  CHECK_FALSE(dut.withinLimits(configuration({0, 0, 0, 0, 0, -7})));
  CHECK_FALSE(dut.withinLimits(Eigen::VectorXd::Zero(5)));
}

TEST_CASE("Misuse of a chain throws", "[kinematic_chain]") {
  std::vector<ChainJoint> joints(1);
  joints[0].name = "broken";
  joints[0].axis = Eigen::Vector3d::Zero();
  CHECK_THROWS_WITH(KinematicChain(joints, Pose::Identity()), Catch::Contains("broken"));
  const KinematicChain dut = ur5Chain();
  CHECK_THROWS_AS(dut.tipPose(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  CHECK_THROWS_AS(dut.jacobian(Eigen::VectorXd::Zero(7)), std::invalid_argument);
}

}  // namespace reachgraph
