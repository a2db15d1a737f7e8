// Published robot descriptions as they come: joints off the base->tip
// chain (a gripper's fingers, a camera tilt) held still at a documented
// value, not refused; a grasp frame given as an offset from the tip link.
#include <string>

#include "planning/robot/builtin_cells.h"
#include "planning/robot/robot_model.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

// The built-in UR5 with a parallel gripper on its flange as published
// grippers come: two prismatic fingers, the second mimicking the first.
RobotDescription ur5WithFingers(const std::string& mimic = "finger_joint1") {
  std::string urdf = ur5Urdf();
  const std::string fingers =
      "<link name=\"finger_l\"><collision><geometry><box size=\"0.01 0.01 0.04\"/></geometry>"
      "</collision></link>"
      "<link name=\"finger_r\"><collision><geometry><box size=\"0.01 0.01 0.04\"/></geometry>"
      "</collision></link>"
      "<joint name=\"finger_joint1\" type=\"prismatic\"><parent link=\"tool0\"/>"
      "<child link=\"finger_l\"/><origin xyz=\"0 0 0.05\" rpy=\"0 0 0\"/><axis xyz=\"1 0 0\"/>"
      "<limit lower=\"0\" upper=\"0.04\" effort=\"20\" velocity=\"0.2\"/></joint>"
      "<joint name=\"finger_joint2\" type=\"prismatic\"><parent link=\"tool0\"/>"
      "<child link=\"finger_r\"/><origin xyz=\"0 0 0.05\" rpy=\"0 0 0\"/><axis xyz=\"-1 0 0\"/>"
      "<limit lower=\"0\" upper=\"0.04\" effort=\"20\" velocity=\"0.2\"/>"
      "<mimic joint=\"" +
      mimic + "\" multiplier=\"1\" offset=\"0\"/></joint>";
  urdf.insert(urdf.rfind("</robot>"), fingers);
  RobotDescription description;
  description.name = "R1";
  description.urdf = urdf;
  description.base_link = "base_link";
  description.tip_link = "tcp";
  description.home = Eigen::VectorXd::Zero(6);
  return description;
}

const CollisionBody& bodyOf(const RobotModel& robot, const std::string& link) {
  for (const CollisionBody& body : robot.bodies)
    if (body.link == link) return body;
  FAIL("no body of link " << link);
  return robot.bodies.front();
}

const RobotModel::FrozenJoint& frozenNamed(const RobotModel& robot, const std::string& name) {
  for (const RobotModel::FrozenJoint& joint : robot.frozen_joints)
    if (joint.name == name) return joint;
  FAIL("joint " << name << " is not held");
  return robot.frozen_joints.front();
}

// How far apart the fingers are, along the flange's x axis.
double fingerGap(const RobotModel& robot) {
  const CollisionBody& left = bodyOf(robot, "finger_l");
  const CollisionBody& right = bodyOf(robot, "finger_r");
  CHECK(left.frame == right.frame);
  return (left.X_FS.translation() - right.X_FS.translation()).norm();
}

TEST_CASE("fingers off the chain are held open, the mimic finger with its joint", "[robot]") {
  const RobotModel dut = loadRobotModel(ur5WithFingers());
  CHECK(dut.chain.dof() == 6);  // the fingers are not joints of the arm
  REQUIRE(dut.frozen_joints.size() == 2);
  CHECK(frozenNamed(dut, "finger_joint1").value == 0.04);
  CHECK(frozenNamed(dut, "finger_joint1").rule == RobotModel::FrozenRule::kOpen);
  CHECK(frozenNamed(dut, "finger_joint2").value == 0.04);
  CHECK(frozenNamed(dut, "finger_joint2").rule == RobotModel::FrozenRule::kMimic);
  CHECK(fingerGap(dut) == Approx(0.08).margin(1e-12));
  // Fixed to the tip's frame below the last moving joint: the hand.
  CHECK(bodyOf(dut, "finger_l").is_hand);
  CHECK(bodyOf(dut, "finger_r").is_hand);
  CHECK(bodyOf(dut, "finger_l").frame == dut.chain.dof());
}

TEST_CASE("a finger value the cell gives is where the fingers are held", "[robot]") {
  RobotDescription description = ur5WithFingers();
  description.joint_positions["finger_joint1"] = 0.01;
  const RobotModel dut = loadRobotModel(description);
  CHECK(frozenNamed(dut, "finger_joint1").rule == RobotModel::FrozenRule::kGiven);
  CHECK(frozenNamed(dut, "finger_joint2").value == 0.01);
  CHECK(fingerGap(dut) == Approx(0.02).margin(1e-12));
}

std::string errorOf(const RobotDescription& description, std::string* message) {
  try {
    loadRobotModel(description);
  } catch (const RobotModelError& error) {
    *message = error.what();
    return error.field();
  }
  return "";
}

TEST_CASE("held joints: a value out of range, a chain joint, a mimic of the arm are refused",
          "[robot]") {
  std::string message;
  SECTION("a value outside the joint's limits") {
    RobotDescription description = ur5WithFingers();
    description.joint_positions["finger_joint1"] = 0.5;
    CHECK(errorOf(description, &message) == "joint_positions");
    CHECK_THAT(message, Catch::Contains("finger_joint1") && Catch::Contains("limits"));
  }
  SECTION("a joint of the chain, which the planner moves") {
    RobotDescription description = ur5WithFingers();
    description.joint_positions["elbow_joint"] = 0.1;
    CHECK(errorOf(description, &message) == "joint_positions");
    CHECK_THAT(message, Catch::Contains("elbow_joint"));
  }
  SECTION("a joint the URDF does not have") {
    RobotDescription description = ur5WithFingers();
    description.joint_positions["thumb"] = 0.0;
    CHECK(errorOf(description, &message) == "joint_positions");
  }
  SECTION("a finger that mimics a joint of the arm") {
    CHECK(errorOf(ur5WithFingers("wrist_3_joint"), &message) == "urdf");
    CHECK_THAT(message, Catch::Contains("finger_joint2") && Catch::Contains("mimics"));
  }
}

TEST_CASE("a tcp_offset puts the grasp frame past a published tip link, the hand left there",
          "[robot]") {
  // The built-in UR5's TCP is a fixed link 10 cm past tool0: the same
  // robot with tool0 as its tip and that offset must grasp where it does.
  RobotDescription at_tcp = ur5WithFingers();
  RobotDescription at_flange = at_tcp;
  at_flange.tip_link = "tool0";
  at_flange.X_LG = makePose(Eigen::Vector3d(0, 0, 0.10));
  const RobotModel tcp = loadRobotModel(at_tcp);
  const RobotModel flange = loadRobotModel(at_flange);
  for (const double turn : {0.0, 0.4, -1.3}) {
    Eigen::VectorXd q = Eigen::VectorXd::Constant(6, turn);
    q[2] = 0.5 * turn;
    CHECK(flange.chain.tipPose(q).isApprox(tcp.chain.tipPose(q), 1e-12));
  }
  // Hand shapes are given in the tip link's frame, whatever the offset.
  at_flange.hand.push_back({Box{Eigen::Vector3d(0.02, 0.02, 0.02)}, Pose::Identity()});
  const RobotModel with_hand = loadRobotModel(at_flange);
  const CollisionBody& palm = with_hand.bodies.back();
  CHECK(palm.is_hand);
  CHECK(palm.X_FS.isApprox(with_hand.chain.tipOffset() * at_flange.X_LG.inverse(), 1e-12));
}

}  // namespace
}  // namespace reachgraph
