#include "planning/robot/robot_model.h"

#include "planning/robot/builtin_cells.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

RobotDescription ur5Description() {
  RobotDescription description;
  description.name = "R1";
  description.urdf = ur5Urdf();
  description.base_link = "base_link";
  description.tip_link = "tcp";
  description.home = Eigen::VectorXd::Zero(6);
  return description;
}

std::string fieldOfError(const RobotDescription& description, std::string* message = nullptr) {
  try {
    loadRobotModel(description);
  } catch (const RobotModelError& error) {
    if (message) *message = error.what();
    return error.field();
  }
  return "";
}

// The URDF with its first `from` made `to` (which the test requires is there).
std::string replacedOnce(std::string urdf, const std::string& from, const std::string& to) {
  const std::size_t at = urdf.find(from);
  REQUIRE(at != std::string::npos);
  return urdf.replace(at, from.size(), to);
}

std::string insertBeforeRobotEnd(std::string urdf, const std::string& text) {
  urdf.insert(urdf.rfind("</robot>"), text);
  return urdf;
}

const char* kTetrahedronStl =
    "solid t\n"
    "facet normal 0 0 -1\n outer loop\n vertex 0 0 0\n vertex 0.05 0 0\n vertex 0 0.05 0\n "
    "endloop\nendfacet\n"
    "facet normal 0 -1 0\n outer loop\n vertex 0 0 0\n vertex 0 0 0.05\n vertex 0.05 0 0\n "
    "endloop\nendfacet\n"
    "facet normal -1 0 0\n outer loop\n vertex 0 0 0\n vertex 0 0.05 0\n vertex 0 0 0.05\n "
    "endloop\nendfacet\n"
    "facet normal 1 1 1\n outer loop\n vertex 0.05 0 0\n vertex 0 0 0.05\n vertex 0 0.05 0\n "
    "endloop\nendfacet\n"
    "endsolid t\n";

TEST_CASE("the UR5 URDF gives a six-joint chain with the published limits") {
  const RobotModel dut = loadRobotModel(ur5Description());
  REQUIRE(dut.chain.dof() == 6);
  CHECK(dut.jointNames() == std::vector<std::string>{"shoulder_pan_joint", "shoulder_lift_joint",
                                                     "elbow_joint", "wrist_1_joint",
                                                     "wrist_2_joint", "wrist_3_joint"});
  for (const ChainJoint& joint : dut.chain.joints()) {
    CHECK(joint.velocity == Approx(3.15));
    const double limit = joint.name == "elbow_joint" ? M_PI : 2 * M_PI;
    CHECK(joint.lower == Approx(-limit));
    CHECK(joint.upper == Approx(limit));
  }
  // Every link but the two empty frames carries collision geometry.
  int arm_bodies = 0;
  for (const CollisionBody& body : dut.bodies) {
    CHECK_FALSE(body.is_hand);
    ++arm_bodies;
  }
  CHECK(arm_bodies == 9);
}

TEST_CASE("the TCP is 10 cm in front of the flange along its approach axis") {
  RobotDescription flange = ur5Description();
  flange.tip_link = "tool0";
  const RobotModel to_tcp = loadRobotModel(ur5Description());
  const RobotModel to_flange = loadRobotModel(flange);
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, -1.1, 0.9, -0.4, 1.2, 0.7).finished();
  const Pose X_B_tool0 = to_flange.chain.tipPose(q);
  const Pose X_B_tcp = to_tcp.chain.tipPose(q);
  CHECK((X_B_tcp.translation() - X_B_tool0 * Eigen::Vector3d(0, 0, 0.10)).norm() < 1e-12);
  CHECK(rotationDistance(X_B_tcp, X_B_tool0) < 1e-12);
}

TEST_CASE("hand shapes and URDF links below the TCP are the hand") {
  RobotDescription description = ur5Description();
  description.urdf = insertBeforeRobotEnd(
      description.urdf,
      "<link name=\"palm\"><collision><geometry><box size=\"0.1 0.1 "
      "0.04\"/></geometry></collision></link>\n"
      "<joint name=\"palm_joint\" type=\"fixed\"><parent link=\"tcp\"/><child link=\"palm\"/>"
      "<origin xyz=\"0 0 -0.08\"/></joint>\n");
  description.hand.push_back(HandShape{Sphere{0.02}, makePose(Eigen::Vector3d(0, 0, -0.02))});
  const RobotModel dut = loadRobotModel(description);
  int hand_bodies = 0;
  for (const CollisionBody& body : dut.bodies) {
    if (!body.is_hand) continue;
    ++hand_bodies;
    CHECK(body.frame == 6);
  }
  CHECK(hand_bodies == 2);
}

TEST_CASE("a URDF mesh is used only with its bytes supplied") {
  RobotDescription description = ur5Description();
  description.urdf = insertBeforeRobotEnd(description.urdf,
                                          "<link name=\"cover\"><collision><geometry><mesh "
                                          "filename=\"package://cell/cover.stl\"/></geometry>"
                                          "</collision></link>\n<joint name=\"cover_joint\" "
                                          "type=\"fixed\"><parent link=\"forearm_link\"/>"
                                          "<child link=\"cover\"/></joint>\n");
  std::string message;
  CHECK(fieldOfError(description, &message) == "meshes");
  CHECK_THAT(message, Catch::Contains("package://cell/cover.stl"));

  description.meshes["package://cell/cover.stl"] = MeshResource{"stl", kTetrahedronStl};
  const RobotModel dut = loadRobotModel(description);
  bool found = false;
  for (const CollisionBody& body : dut.bodies)
    found = found || (body.link == "cover" && body.frame == 3);
  CHECK(found);

  description.meshes["package://cell/cover.stl"] = MeshResource{"stl", "not a mesh at all"};
  CHECK(fieldOfError(description) == "meshes");
}

TEST_CASE("a bad robot description says what is wrong") {
  std::string message;
  SECTION("a URDF that does not parse") {
    RobotDescription description = ur5Description();
    description.urdf = "<robot name=\"x\"><link name=";
    CHECK(fieldOfError(description, &message) == "urdf");
    CHECK_THAT(message, Catch::Contains("does not parse"));
  }
  SECTION("a '%' anywhere (found by fuzzing: urdfdom uses unparsable text as a printf format)") {
    RobotDescription description = ur5Description();
    description.urdf =
        replacedOnce(description.urdf, "xyz=\"0 0 0.043\"", "xyz=\"0 0 0.09%n%s%s\"");
    CHECK(fieldOfError(description, &message) == "urdf");
    CHECK_THAT(message, Catch::Contains("'%'"));
  }
  SECTION(
      "text that is not UTF-8 (found by fuzzing: TinyXML read past a sequence cut short at the "
      "end)") {
    RobotDescription description = ur5Description();
    description.urdf = description.urdf.substr(0, description.urdf.rfind("</robot>")) + "<l\xE9";
    CHECK(fieldOfError(description, &message) == "urdf");
    CHECK_THAT(message, Catch::Contains("UTF-8"));
    description = ur5Description();
    description.urdf =
        replacedOnce(description.urdf, "xyz=\"0 0 0.043\"", "xyz=\"0 0 0.043\" note=\"\xC0\xAF\"");
    CHECK(fieldOfError(description, &message) == "urdf");  // an overlong '/'
    description = ur5Description();
    description.urdf = replacedOnce(description.urdf, "xyz=\"0 0 0.043\"",
                                    "xyz=\"0 0 0.043\" note=\"\xC3\xA9\xE2\x82\xAC\"");
    CHECK_NOTHROW(loadRobotModel(description));  // well-formed UTF-8 is fine
  }
  SECTION("a DTD or an entity") {
    RobotDescription description = ur5Description();
    description.urdf = "<!DOCTYPE robot [<!ENTITY x \"y\">]>" + description.urdf;
    CHECK(fieldOfError(description, &message) == "urdf");
    CHECK_THAT(message, Catch::Contains("DTD"));
  }
  SECTION("a missing base link") {
    RobotDescription description = ur5Description();
    description.base_link = "pedestal";
    CHECK(fieldOfError(description, &message) == "base_link");
    CHECK_THAT(message, Catch::Contains("'pedestal'"));
  }
  SECTION("a missing tip link") {
    RobotDescription description = ur5Description();
    description.tip_link = "gripper";
    CHECK(fieldOfError(description, &message) == "tip_link");
  }
  SECTION("a tip that is not below the base") {
    RobotDescription description = ur5Description();
    description.base_link = "tcp";
    description.tip_link = "base_link";
    CHECK(fieldOfError(description, &message) == "tip_link");
    CHECK_THAT(message, Catch::Contains("not below"));
  }
  SECTION("a joint that makes a link its own parent (found by fuzzing: urdfdom leaked the model)") {
    RobotDescription description = ur5Description();
    description.urdf = replacedOnce(description.urdf, "<child link=\"wrist_2_link\"/>",
                                    "<child link=\"wrist_1_link\"/>");
    CHECK(fieldOfError(description, &message) == "urdf");
    CHECK_THAT(message, Catch::Contains("its own parent"));
  }
  SECTION(
      "links that form a cycle above the tip (found by fuzzing: the walk up grew without end)") {
    RobotDescription description = ur5Description();
    description.urdf =
        "<robot name=\"loop\"><link name=\"base_link\"/><link name=\"a\"/><link name=\"b\"/>"
        "<joint name=\"ab\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
        "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
        "<joint name=\"ba\" type=\"revolute\"><parent link=\"b\"/><child link=\"a\"/>"
        "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
        "velocity=\"1\"/></joint></robot>";
    description.tip_link = "b";
    const std::string field = fieldOfError(description, &message);
    // urdfdom may refuse it itself (no single root); either way a named error.
    CHECK((field == "urdf" || field == "tip_link"));
    CHECK_FALSE(message.empty());
  }
  SECTION("fixed links below the chain that form a cycle") {
    RobotDescription description = ur5Description();
    description.urdf = insertBeforeRobotEnd(
        description.urdf,
        "<link name=\"c1\"/><link name=\"c2\"/>"
        "<joint name=\"fc1\" type=\"fixed\"><parent link=\"forearm_link\"/><child "
        "link=\"c1\"/></joint>"
        "<joint name=\"c1c2\" type=\"fixed\"><parent link=\"c1\"/><child link=\"c2\"/></joint>"
        "<joint name=\"c2c1\" type=\"fixed\"><parent link=\"c2\"/><child link=\"c1\"/></joint>");
    CHECK(fieldOfError(description, &message) == "urdf");
    CHECK_FALSE(message.empty());
  }
  SECTION("a floating branch, which cannot be held still") {
    RobotDescription description = ur5Description();
    description.urdf = insertBeforeRobotEnd(
        description.urdf,
        "<link name=\"camera\"/><joint name=\"camera_mount\" type=\"floating\"><parent "
        "link=\"forearm_link\"/><child link=\"camera\"/></joint>\n");
    CHECK(fieldOfError(description, &message) == "urdf");
    CHECK_THAT(message, Catch::Contains("camera_mount"));
    CHECK_THAT(message, Catch::Contains("held still"));
  }
  SECTION("a home of the wrong size or outside the limits") {
    RobotDescription description = ur5Description();
    description.home = Eigen::VectorXd::Zero(5);
    CHECK(fieldOfError(description, &message) == "home");
    CHECK_THAT(message, Catch::Contains("6 moving joints"));
    description.home = Eigen::VectorXd::Zero(6);
    description.home[2] = 4.0;  // the elbow stops at pi
    CHECK(fieldOfError(description, &message) == "home");
    CHECK_THAT(message, Catch::Contains("elbow_joint"));
  }
}

}  // namespace
}  // namespace reachgraph
