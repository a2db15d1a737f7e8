#include <cmath>
#include <memory>
#include <string>

#include "api/cell_writer.h"
#include "api/reachability_writer.h"
#include "api/request_reader.h"
#include "api/scene_json.h"
#include "planning/robot/builtin_cells.h"
#include "planning/scene/grasps.h"
#include "tests/support/test_scenes.h"

#include <catch2/catch.hpp>

namespace reachgraph::api {
namespace {

using Json = nlohmann::json;

TEST_CASE("numberJson writes null for what JSON cannot hold") {
  CHECK(numberJson(1.5) == 1.5);
  CHECK(numberJson(std::nan("")).is_null());
  CHECK(numberJson(INFINITY).is_null());
  CHECK(numberJson(-0.0).dump() == "0.0");
  CHECK(vectorJson(Eigen::Vector3d(1, NAN, 3)).dump() == "[1.0,null,3.0]");
}

TEST_CASE("poseJson writes position and a unit quaternion with w >= 0") {
  CHECK(poseJson(Pose::Identity()) ==
        R"({"position": {"x": 0.0, "y": 0.0, "z": 0.0},
            "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}})"_json);
  // A half turn about z written either way comes out the same.
  const Pose X_a = makePose(Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond(0, 0, 0, 1));
  const Pose X_b = makePose(Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond(-1e-17, 0, 0, -1));
  const Json dut = poseJson(X_a);
  CHECK(dut["position"]["y"] == 2.0);
  CHECK(dut["orientation"]["z"].get<double>() == Approx(1.0));
  CHECK(dut["orientation"]["w"].get<double>() >= 0.0);
  CHECK(dut["orientation"]["z"].get<double>() ==
        Approx(poseJson(X_b)["orientation"]["z"].get<double>()));
  const Pose X_r = makePose(Eigen::Vector3d::Zero(),
                            Eigen::Quaterniond(Eigen::AngleAxisd(-2.0, Eigen::Vector3d::UnitX())));
  CHECK(poseJson(X_r)["orientation"]["w"].get<double>() > 0.0);
  CHECK(poseJson(X_r)["orientation"]["x"].get<double>() == Approx(-std::sin(1.0)));
}

TEST_CASE("shapeJson writes each shape as a request gives it, meshes as counts") {
  CHECK(shapeJson(Cylinder{0.03, 0.12}) ==
        R"({"type": "cylinder", "radius": 0.03, "height": 0.12})"_json);
  CHECK(shapeJson(Box{Eigen::Vector3d(0.1, 0.2, 0.3)}) ==
        R"({"type": "box", "size": [0.1, 0.2, 0.3]})"_json);
  CHECK(shapeJson(Sphere{0.5}) == R"({"type": "sphere", "radius": 0.5})"_json);
  auto triangles = std::make_shared<TriangleMesh>();
  triangles->vertices = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                         Eigen::Vector3d(0, 1, 0)};
  triangles->triangles = {{0, 1, 2}};
  CHECK(shapeJson(Mesh{triangles}) ==
        R"({"type": "mesh", "vertex_count": 3, "triangle_count": 1})"_json);
  CHECK(shapeJson(Mesh{}) == R"({"type": "mesh", "vertex_count": 0, "triangle_count": 0})"_json);
}

TEST_CASE("objectJson writes what readPlanRequest reads back") {
  SceneObject object = testing::standingCylinder("O7", 0.5, -0.1);
  Json dut = objectJson(object);
  CHECK(dut["id"] == "O7");
  CHECK(dut["movable"] == true);
  CHECK(dut["shape"]["type"] == "cylinder");
  CHECK(dut["grasps"] == "auto");
  CHECK(dut["pose"]["position"]["x"] == 0.5);

  object.grasps =
      std::vector<Grasp>{graspWithPreGrasp(makePose(Eigen::Vector3d(0, 0, 0.01)), 0.08)};
  dut = objectJson(object);
  REQUIRE(dut["grasps"].size() == 1);
  CHECK(dut["grasps"][0]["pose"]["position"]["z"] == 0.01);
  CHECK(dut["grasps"][0].size() == 1);

  const Json body = {{"cell", "dual_ur5"}, {"objects", {dut}}, {"targets", {{{"object", "O7"}}}}};
  const ReadRequest read = readPlanRequest(body);
  REQUIRE(read.request.objects.size() == 1);
  CHECK(objectJson(read.request.objects[0]) == dut);
}

TEST_CASE("cellJson describes a cell's robots, joints and fixed objects") {
  const auto cell = builtinCell("dual_ur5");
  REQUIRE(cell);
  const Json dut = cellJson(*cell, false);
  CHECK(dut["name"] == "dual_ur5");
  REQUIRE(dut["robots"].size() == 2);
  const Json& r1 = dut["robots"][0];
  CHECK(r1["name"] == "R1");
  CHECK(r1["base_link"] == "base_link");
  CHECK(r1["tip_link"] == "tcp");
  REQUIRE(r1["joint_names"].size() == 6);
  REQUIRE(r1["joints"].size() == 6);
  const Json& joint = r1["joints"][0];
  CHECK(joint["name"] == r1["joint_names"][0]);
  CHECK(joint["type"] == "revolute");
  CHECK(joint["lower"].get<double>() < joint["upper"].get<double>());
  CHECK(joint["velocity"].get<double>() > 0);
  CHECK(r1["home"].size() == 6);
  CHECK(r1["base_pose"]["position"]["y"].get<double>() == Approx(0.35));
  CHECK(r1["disposal_pose"].contains("orientation"));
  CHECK(r1["collision_bodies"].get<int>() > r1["hand_bodies"].get<int>());
  CHECK(r1["hand_bodies"].get<int>() > 0);
  CHECK_FALSE(r1.contains("urdf"));
  CHECK(dut["fixed"].size() == cell->fixed.size());
  CHECK(dut["fixed"][0]["movable"] == false);

  const Json with_urdf = cellJson(*cell, true);
  CHECK(with_urdf["robots"][1]["urdf"] == cell->robots[1].urdf);
  CHECK(with_urdf["robots"][1]["urdf"].get<std::string>().find("<robot") != std::string::npos);
}

TEST_CASE("cellsJson lists every built-in cell without URDFs") {
  const Json dut = cellsJson();
  REQUIRE(dut["cells"].size() == builtinCellNames().size());
  CHECK(dut["cells"][0]["name"] == "dual_ur5");
  CHECK_FALSE(dut["cells"][0]["robots"][0].contains("urdf"));
  CHECK(dut.dump() == cellsJson().dump());
}

TEST_CASE("reachabilityJson writes every target, grasp and solution, null for non-finite") {
  ReachabilityReport report;
  TargetArmReport entry;
  entry.object = "O1";
  entry.robot = "R1";
  entry.assigned = false;
  entry.ik_solver = "ur_analytic";
  entry.grasps = 2;
  entry.reachable = 1;
  entry.free_of_fixed = 1;
  entry.free = 0;
  GraspReport grasp;
  grasp.index = 1;
  grasp.X_WG = makePose(Eigen::Vector3d(0.5, 0.1, 0.06));
  IkSolutionReport solution;
  solution.q = (Eigen::VectorXd(3) << 0.1, NAN, -0.3).finished();
  solution.fixed_collision = true;
  solution.fixed_objects = {"table"};
  solution.removable = {"O2", "O3"};
  solution.touches_target = true;
  grasp.solutions.push_back(solution);
  entry.grasp_reports.push_back(grasp);
  entry.grasp_reports.push_back(GraspReport{});
  report.entries.push_back(entry);

  const Json dut = reachabilityJson(report);
  REQUIRE(dut["targets"].size() == 1);
  const Json& target = dut["targets"][0];
  CHECK(target["object"] == "O1");
  CHECK(target["robot"] == "R1");
  CHECK(target["assigned"] == false);
  CHECK(target["ik_solver"] == "ur_analytic");
  CHECK(target["grasps"] == 2);
  CHECK(target["reachable"] == 1);
  CHECK(target["free_of_fixed"] == 1);
  CHECK(target["free"] == 0);
  REQUIRE(target["grasp_reports"].size() == 2);
  const Json& g = target["grasp_reports"][0];
  CHECK(g["grasp"] == 1);
  CHECK(g["pose"]["position"]["x"] == 0.5);
  REQUIRE(g["solutions"].size() == 1);
  const Json& s = g["solutions"][0];
  CHECK(s["q"].dump() == "[0.1,null,-0.3]");
  CHECK(s["fixed_collision"] == true);
  CHECK(s["self_collision"] == false);
  CHECK(s["fixed_objects"] == Json::array({"table"}));
  CHECK(s["removable"] == Json::array({"O2", "O3"}));
  CHECK(s["touches_target"] == true);
  CHECK(target["grasp_reports"][1]["solutions"] == Json::array());
  CHECK_NOTHROW(dut.dump());
}

TEST_CASE("reachabilityJson of a real check on dual_ur5") {
  const PlanRequest request = testing::dualUr5Request({testing::standingCylinder("O1", 0.55, 0.15)},
                                                      {Target{"O1", std::string("R1")}});
  const Json dut = reachabilityJson(checkReachability(request));
  REQUIRE(dut["targets"].size() >= 1);
  CHECK(dut["targets"][0]["object"] == "O1");
  CHECK(dut["targets"][0]["grasps"].get<int>() > 0);
  CHECK(dut.dump() == reachabilityJson(checkReachability(request)).dump());
}

}  // namespace
}  // namespace reachgraph::api
