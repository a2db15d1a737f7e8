// Inline cells in a plan request: robots from URDF text, hands, mesh
// resources, fixed objects and disposal poses, each problem at its pointer.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "api/base64.h"
#include "api/problem.h"
#include "api/request_reader.h"
#include "planning/robot/builtin_cells.h"
#include "planning/scene/grasps.h"
#include "tests/api/request_bodies.h"
#include "tests/support/example_file.h"

#include <catch2/catch.hpp>

namespace reachgraph::api {
namespace {

using namespace request_bodies;

TEST_CASE("an inline cell built from the UR5 URDF reads") {
  const ReadRequest dut = readPlanRequest(inlineBody());
  const PlanRequest& request = dut.request;
  REQUIRE(request.cell);
  CHECK(request.cell->name == "inline");
  REQUIRE(request.cell->robots.size() == 2);
  CHECK(request.cell->robots[0].name == "left");
  CHECK(request.cell->robots[1].name == "right");
  CHECK(request.cell->robots[0].chain.dof() == 6);
  CHECK(request.cell->robots[1].X_WB.translation().isApprox(Eigen::Vector3d(0, -0.35, 0)));
  REQUIRE(request.cell->fixed.size() == 1);
  CHECK(request.cell->fixed[0].id == "bench");
  CHECK_FALSE(request.cell->fixed[0].movable);
  CHECK(request.targets[0].robot == std::optional<std::string>("left"));
  // No disposal given: a warning per robot, at /options/disposal.
  REQUIRE(dut.warnings.size() == 2);
  CHECK(hasField(dut.warnings, "/options/disposal", "\"left\""));
  CHECK(hasField(dut.warnings, "/options/disposal", "\"right\""));
}

TEST_CASE("an inline cell takes its disposal poses from the options") {
  Json body = inlineBody();
  body["options"]["disposal"] = {{"left", positionPose(0.25, 0.8, 0.2)},
                                 {"right", positionPose(0.25, -0.8, 0.2)}};
  const ReadRequest dut = readPlanRequest(body);
  CHECK(dut.warnings.empty());
  CHECK(dut.request.cell->robots[0].X_W_disposal.translation().isApprox(
      Eigen::Vector3d(0.25, 0.8, 0.2)));
  CHECK(dut.request.options.disposal.count("right") == 1);
  requireOnlyError(withMember(body, "/options/disposal/R1", positionPose(0, 0, 0)),
                   "/options/disposal/R1", "its robots: left, right");
}

TEST_CASE("inline cell robots: URDF and link problems land on their members") {
  const Json body = inlineBody();
  SECTION("a URDF that does not parse") {
    requireOnlyError(withMember(body, "/cell/robots/0/urdf", "<robot"), "/cell/robots/0/urdf", "");
  }
  SECTION("a missing link") {
    const RequestError e = refusal(withMember(body, "/cell/robots/0/base_link", "no_such_link"));
    INFO("errors:" << listed(e.errors()));
    REQUIRE(e.errors().size() == 1);
    const std::string pointer = e.errors()[0].pointer;
    CHECK((pointer == "/cell/robots/0/base_link" || pointer == "/cell/robots/0/urdf"));
    CHECK_THAT(e.errors()[0].message, Catch::Contains("no_such_link"));
  }
  SECTION("a DTD or an entity, refused before parsing") {
    const std::string dtd =
        "<?xml version=\"1.0\"?><!DOCTYPE robot [<!ENTITY x \"y\">]>" + ur5Urdf();
    requireOnlyError(withMember(body, "/cell/robots/1/urdf", dtd), "/cell/robots/1/urdf", "DTD");
    requireOnlyError(withMember(body, "/cell/robots/1/urdf", "<!entity a 'b'>" + ur5Urdf()),
                     "/cell/robots/1/urdf", "entity");
  }
  SECTION("home of the wrong length or type") {
    requireError(withMember(body, "/cell/robots/0/home", {0.0, 0.0}), "/cell/robots/0/home", "");
    requireOnlyError(withMember(body, "/cell/robots/0/home/2", "x"), "/cell/robots/0/home/2",
                     "must be a number");
  }
}

TEST_CASE("inline cell fingers off the chain are held, each told in a warning at its pointer") {
  std::string urdf = ur5Urdf();
  urdf.insert(urdf.rfind("</robot>"),
              "<link name=\"finger_l\"/><link name=\"finger_r\"/>"
              "<joint name=\"finger_joint1\" type=\"prismatic\"><parent link=\"tool0\"/>"
              "<child link=\"finger_l\"/><axis xyz=\"1 0 0\"/>"
              "<limit lower=\"0\" upper=\"0.04\" effort=\"20\" velocity=\"0.2\"/></joint>"
              "<joint name=\"finger_joint2\" type=\"prismatic\"><parent link=\"tool0\"/>"
              "<child link=\"finger_r\"/><axis xyz=\"-1 0 0\"/>"
              "<limit lower=\"0\" upper=\"0.04\" effort=\"20\" velocity=\"0.2\"/>"
              "<mimic joint=\"finger_joint1\"/></joint>");
  Json body = withMember(inlineBody(), "/cell/robots/0/urdf", urdf);
  body = withMember(body, "/cell/robots/1/urdf", urdf);
  body = withMember(body, "/cell/robots/1/joint_positions", Json{{"finger_joint1", 0.02}});
  const ReadRequest dut = readPlanRequest(body);
  INFO("warnings:" << listed(dut.warnings));
  CHECK(hasField(dut.warnings, "/cell/robots/0/urdf",
                 "finger_joint1 is off the chain and held at 0.04"));
  CHECK(hasField(dut.warnings, "/cell/robots/0/urdf", "finger_joint2"));
  CHECK(hasField(dut.warnings, "/cell/robots/1/joint_positions/finger_joint1", "held at 0.02"));
  CHECK(hasField(dut.warnings, "/cell/robots/1/urdf", "finger_joint2"));
  REQUIRE(dut.request.cell);
  CHECK(dut.request.cell->robots[0].chain.dof() == 6);
  // A value the finger cannot take is the cell's error, at its pointer.
  requireOnlyError(withMember(body, "/cell/robots/1/joint_positions/finger_joint1", 1.0),
                   "/cell/robots/1/joint_positions", "outside its limits");
}

TEST_CASE("an inline robot's tcp_offset moves its grasp frame") {
  const Json body = inlineBody();
  const ReadRequest plain = readPlanRequest(body);
  const ReadRequest offset =
      readPlanRequest(withMember(body, "/cell/robots/0/tcp_offset",
                                 Json{{"position", {{"x", 0.0}, {"y", 0.0}, {"z", 0.05}}}}));
  REQUIRE(plain.request.cell);
  REQUIRE(offset.request.cell);
  const Pose moved = plain.request.cell->robots[0].chain.tipOffset() * makePose({0, 0, 0.05});
  CHECK(offset.request.cell->robots[0].chain.tipOffset().isApprox(moved, 1e-12));
  requireOnlyError(withMember(body, "/cell/robots/0/tcp_offset", "up"), "/cell/robots/0/tcp_offset",
                   "");
}

TEST_CASE("an inline robot's control period and acceleration: UR defaults, warned for other arms") {
  // The UR5: a UR, its controller's 8 ms and 1.4 rad/s² without a word.
  const ReadRequest ur = readPlanRequest(inlineBody());
  REQUIRE(ur.request.cell);
  CHECK(ur.request.cell->robots[0].universal_robot);
  CHECK(ur.request.cell->robots[0].control_period_s == 0.008);
  CHECK_FALSE(hasField(ur.warnings, "/cell/robots/0/control_period_s", ""));
  // A 7-joint arm that gives neither is told which defaults it takes.
  Json panda = Json::parse(testing::exampleFile("panda_cell.json"));
  const ReadRequest given = readPlanRequest(panda);
  REQUIRE(given.request.cell);
  CHECK_FALSE(given.request.cell->robots[0].universal_robot);
  CHECK(given.request.cell->robots[0].control_period_s == 0.001);
  CHECK(given.request.cell->robots[0].max_joint_acceleration == 2.0);
  CHECK_FALSE(hasField(given.warnings, "/cell/robots/0/control_period_s", ""));
  panda["cell"]["robots"][0].erase("control_period_s");
  panda["cell"]["robots"][0].erase("acceleration_limit");
  const ReadRequest defaulted = readPlanRequest(panda);
  INFO("warnings:" << listed(defaulted.warnings));
  CHECK(hasField(defaulted.warnings, "/cell/robots/0/control_period_s", "is not a UR arm"));
  CHECK(hasField(defaulted.warnings, "/cell/robots/0/acceleration_limit", "1.4 rad/s²"));
  CHECK_FALSE(hasField(defaulted.warnings, "/cell/robots/1/control_period_s", ""));
  REQUIRE(defaulted.request.cell);
  CHECK(defaulted.request.cell->robots[0].control_period_s == 0.008);
  // A cycle no controller has, or longer than the points' spacing, is refused.
  for (const double bad : {0.0, 0.00005, 0.05})
    requireOnlyError(withMember(inlineBody(), "/cell/robots/0/control_period_s", bad),
                     "/cell/robots/0/control_period_s", "");
  requireOnlyError(withMember(inlineBody(), "/cell/robots/0/control_period_s", "8ms"),
                   "/cell/robots/0/control_period_s", "");
}

TEST_CASE("inline cell structure: two uniquely named robots, fixed objects fixed") {
  const Json body = inlineBody();
  requireOnlyError(withMember(body, "/cell/robots", Json::array({ur5Robot("left", 0.35)})),
                   "/cell/robots", "exactly 2 robots");
  requireOnlyError(withMember(body, "/cell/robots/1/name", "left"), "/cell/robots/1/name",
                   "duplicate robot name");
  requireOnlyError(withMember(body, "/cell/robots/1/name", "right arm"), "/cell/robots/1/name",
                   "[A-Za-z0-9_.-]");
  requireOnlyError(withMember(body, "/cell/robots/0/colour", "blue"), "/cell/robots/0/colour",
                   "unknown member");
  requireOnlyError(withMember(body, "/cell/colour", "blue"), "/cell/colour", "unknown member");
  requireOnlyError(without(body, "/cell/robots/0/tip_link"), "/cell/robots/0/tip_link",
                   "is required");
  requireOnlyError(without(body, "/cell/robots"), "/cell/robots", "is required");
  requireOnlyError(withMember(body, "/cell/fixed/0/movable", true), "/cell/fixed/0/movable",
                   "must be false");
  requireOnlyError(withMember(body, "/objects/1/id", "bench"), "/objects/1/id",
                   "fixed object of the cell");
  requireOnlyError(withMember(body, "/targets/0/robot", "R1"), "/targets/0/robot",
                   "its robots: left, right");
  Json twice = body;
  twice["cell"]["fixed"].push_back(twice["cell"]["fixed"][0]);
  requireOnlyError(twice, "/cell/fixed/1/id", "duplicate id \"bench\" (also /cell/fixed/0)");
  CHECK(readPlanRequest(withMember(body, "/cell/fixed/0/movable", false)).request.cell);
}

TEST_CASE("inline cell hands and mesh resources") {
  Json body = inlineBody();
  const Json sphere_hand = {
      {{"shape", {{"type", "sphere"}, {"radius", 0.02}}}, {"pose", positionPose(0, 0, -0.05)}}};
  SECTION("hand shapes add collision bodies") {
    const std::size_t plain = readPlanRequest(body).request.cell->robots[0].bodies.size();
    const ReadRequest dut = readPlanRequest(withMember(body, "/cell/robots/0/hand", sphere_hand));
    CHECK(dut.request.cell->robots[0].bodies.size() == plain + 1);
  }
  SECTION("a bad hand shape is an error at its pointer") {
    Json bad = sphere_hand;
    bad[0]["shape"]["radius"] = 0;
    requireOnlyError(withMember(body, "/cell/robots/0/hand", bad),
                     "/cell/robots/0/hand/0/shape/radius", "> 0");
    requireOnlyError(withMember(body, "/cell/robots/0/hand",
                                Json::array({{{"shape", sphere_hand[0]["shape"]}}})),
                     "/cell/robots/0/hand/0/pose", "is required");
  }
  SECTION("mesh resources are checked like mesh shapes") {
    const Json meshes = {{"meshes/ur5/base.stl", {{"format", "stl"}, {"data_base64", "@@@@"}}}};
    requireOnlyError(withMember(body, "/cell/robots/0/meshes", meshes),
                     "/cell/robots/0/meshes/meshes~1ur5~1base.stl/data_base64", "base64");
    const Json unknown = {{"a.fbx", {{"format", "fbx"}, {"data_base64", "Zm9v"}}}};
    requireOnlyError(withMember(body, "/cell/robots/0/meshes", unknown),
                     "/cell/robots/0/meshes/a.fbx/format", "stl, obj, ply, dae");
    // Unused resources are harmless.
    const Json unused = {
        {"unused.stl", {{"format", "stl"}, {"data_base64", encodeBase64(kTetrahedronStl)}}}};
    CHECK_NOTHROW(readPlanRequest(withMember(body, "/cell/robots/0/meshes", unused)));
  }
}

TEST_CASE("a URDF mesh must come with its bytes: it is never opened as a file") {
  // One revolute joint whose base link's collision is a mesh named by a package:// URL.
  const std::string urdf = R"(<robot name="one">
    <link name="base_link"><collision><geometry>
      <mesh filename="package://one/meshes/base.stl"/></geometry></collision></link>
    <joint name="j1" type="revolute"><parent link="base_link"/><child link="tcp"/>
      <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
    <link name="tcp"/></robot>)";
  Json body = inlineBody();
  body["cell"]["robots"][0]["urdf"] = urdf;
  body["cell"]["robots"][0]["home"] = {0.0};
  const RequestError e = refusal(body);
  INFO("errors:" << listed(e.errors()));
  REQUIRE(e.errors().size() == 1);
  CHECK(e.errors()[0].pointer == "/cell/robots/0/meshes");
  CHECK_THAT(e.errors()[0].message, Catch::Contains("package://one/meshes/base.stl"));

  body["cell"]["robots"][0]["meshes"] = {
      {"package://one/meshes/base.stl",
       {{"format", "stl"}, {"data_base64", encodeBase64(kTetrahedronStl)}}}};
  const ReadRequest dut = readPlanRequest(body);
  CHECK(dut.request.cell->robots[0].chain.dof() == 1);
  const auto& bodies = dut.request.cell->robots[0].bodies;
  CHECK(std::any_of(bodies.begin(), bodies.end(),
                    [](const CollisionBody& b) { return std::holds_alternative<Mesh>(b.shape); }));
}

}  // namespace
}  // namespace reachgraph::api
