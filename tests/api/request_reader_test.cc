#include "api/request_reader.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "api/base64.h"
#include "api/problem.h"
#include "planning/robot/builtin_cells.h"
#include "planning/scene/grasps.h"
#include "tests/api/request_bodies.h"

#include <catch2/catch.hpp>

namespace reachgraph::api {
namespace {

using namespace request_bodies;

TEST_CASE("an empty object names each missing member where it belongs") {
  const RequestError e = refusal(Json::object());
  INFO("errors:" << listed(e.errors()));
  CHECK(e.kind() == RequestError::Kind::kInvalid);
  CHECK(pointersOf(e.errors()) == std::vector<std::string>{"/cell", "/objects", "/targets"});
  for (const FieldError& field : e.errors()) CHECK(field.message == "is required");
  CHECK_THAT(e.what(), Catch::Contains("3 errors"));
}

TEST_CASE("a body that is not an object is refused at the root") {
  requireOnlyError(Json::array(), "", "must be an object");
  requireOnlyError("dual_ur5", "", "must be an object");
}

TEST_CASE("a valid dual_ur5 request reads with the contract's defaults") {
  const ReadRequest dut = readPlanRequest(validBody());
  const PlanRequest& request = dut.request;
  CHECK(dut.warnings.empty());
  REQUIRE(request.cell);
  CHECK(request.cell == builtinCell("dual_ur5"));
  REQUIRE(request.objects.size() == 2);
  const SceneObject& o1 = request.objects[0];
  CHECK(o1.id == "O1");
  CHECK(o1.movable);
  REQUIRE(std::holds_alternative<Cylinder>(o1.shape));
  CHECK(std::get<Cylinder>(o1.shape).radius == 0.03);
  CHECK(std::get<Cylinder>(o1.shape).height == 0.12);
  CHECK(o1.X_WO.translation().isApprox(Eigen::Vector3d(0.55, 0.12, 0.06)));
  CHECK(o1.X_WO.linear().isApprox(Eigen::Matrix3d::Identity()));
  CHECK_FALSE(o1.grasps.has_value());
  CHECK_FALSE(request.objects[1].grasps.has_value());
  REQUIRE(request.targets.size() == 1);
  CHECK(request.targets[0].object == "O1");
  CHECK(request.targets[0].robot == std::optional<std::string>("R1"));
  CHECK(request.options.seed == 0);
  CHECK(request.options.time_limit_s == 30.0);
  CHECK(request.options.planner == PlannerKind::kMinRemoval);
  CHECK(request.options.grasps_per_object == 35);
  CHECK(request.options.disposal.empty());
}

TEST_CASE("options read into PlanOptions") {
  Json body = validBody();
  body["options"] = R"({"seed": 9223372036854775807, "time_limit_s": 300, "planner": "rrt_connect",
                        "grasps_per_object": 1000,
                        "disposal": {"R2": {"position": {"x": 0.2, "y": -0.8, "z": 0.3}}}})"_json;
  const PlanOptions dut = readPlanRequest(body).request.options;
  CHECK(dut.seed == 9223372036854775807u);
  CHECK(dut.time_limit_s == 300.0);
  CHECK(dut.planner == PlannerKind::kRrtConnect);
  CHECK(dut.grasps_per_object == 1000);
  REQUIRE(dut.disposal.count("R2") == 1);
  CHECK(dut.disposal.at("R2").translation().isApprox(Eigen::Vector3d(0.2, -0.8, 0.3)));

  body["options"] = R"({"seed": 7.0, "time_limit_s": 0.5, "grasps_per_object": 1,
                        "planner": "min_removal"})"_json;
  const PlanOptions whole = readPlanRequest(body).request.options;
  CHECK(whole.seed == 7);
  CHECK(whole.time_limit_s == 0.5);
  CHECK(whole.grasps_per_object == 1);
}

TEST_CASE("option values outside the contract are errors at their pointers") {
  const Json body = validBody();
  SECTION("seed") {
    requireOnlyError(withMember(body, "/options/seed", -1), "/options/seed", ">= 0");
    requireOnlyError(withMember(body, "/options/seed", 1.5), "/options/seed", "integer");
    requireOnlyError(withMember(body, "/options/seed", "7"), "/options/seed", "integer");
    requireOnlyError(withMember(body, "/options/seed", 9223372036854775808u), "/options/seed",
                     "below 2^63");
    requireOnlyError(withMember(body, "/options/seed", 1e300), "/options/seed", "below 2^63");
    requireOnlyError(withMember(body, "/options/seed", true), "/options/seed", "integer");
  }
  SECTION("time_limit_s") {
    requireOnlyError(withMember(body, "/options/time_limit_s", 0), "/options/time_limit_s", "> 0");
    requireOnlyError(withMember(body, "/options/time_limit_s", -3), "/options/time_limit_s", "> 0");
    requireOnlyError(withMember(body, "/options/time_limit_s", 300.5), "/options/time_limit_s",
                     "<= 300");
    requireOnlyError(withMember(body, "/options/time_limit_s", "20"), "/options/time_limit_s",
                     "must be a number");
  }
  SECTION("planner") {
    requireOnlyError(withMember(body, "/options/planner", "astar"), "/options/planner",
                     "\"min_removal\" or \"rrt_connect\"");
    requireOnlyError(withMember(body, "/options/planner", 1), "/options/planner", "min_removal");
  }
  SECTION("grasps_per_object") {
    requireOnlyError(withMember(body, "/options/grasps_per_object", 0),
                     "/options/grasps_per_object", "1 to 1000");
    requireOnlyError(withMember(body, "/options/grasps_per_object", 1001),
                     "/options/grasps_per_object", "1 to 1000");
    requireOnlyError(withMember(body, "/options/grasps_per_object", 2.5),
                     "/options/grasps_per_object", "integer");
  }
  SECTION("disposal") {
    requireOnlyError(withMember(body, "/options/disposal/R3", positionPose(0, 0, 0)),
                     "/options/disposal/R3", "no robot named \"R3\"");
    requireOnlyError(withMember(body, "/options/disposal/R1", Json::object()),
                     "/options/disposal/R1/position", "is required");
    requireOnlyError(withMember(body, "/options/disposal", Json::array()), "/options/disposal",
                     "must be an object");
  }
  SECTION("options itself") {
    requireOnlyError(withMember(body, "/options", 5), "/options", "must be an object");
  }
}

TEST_CASE("unknown members are errors at their own pointers everywhere") {
  const Json body = validBody();
  requireOnlyError(withMember(body, "/cel", "dual_ur5"), "/cel", "unknown member");
  requireOnlyError(withMember(body, "/options/seeed", 7), "/options/seeed",
                   "unknown member; expected one of: seed, time_limit_s");
  requireOnlyError(withMember(body, "/objects/0/colour", "red"), "/objects/0/colour",
                   "unknown member");
  requireOnlyError(withMember(body, "/objects/0/shape/size", 1), "/objects/0/shape/size",
                   "unknown member");
  requireOnlyError(withMember(body, "/objects/0/pose/rotation", 1), "/objects/0/pose/rotation",
                   "unknown member");
  requireOnlyError(withMember(body, "/objects/0/pose/position/w", 1), "/objects/0/pose/position/w",
                   "unknown member");
  requireOnlyError(withMember(body, "/objects/0/pose/orientation",
                              R"({"x": 0, "y": 0, "z": 0, "w": 1, "v": 0})"_json),
                   "/objects/0/pose/orientation/v", "unknown member");
  requireOnlyError(withMember(body, "/objects/0/grasps",
                              Json::array({{{"pose", positionPose(0, 0, 0)}, {"approach", 1}}})),
                   "/objects/0/grasps/0/approach", "unknown member");
  requireOnlyError(withMember(body, "/targets/0/arm", "R1"), "/targets/0/arm", "unknown member");
  // Member names are escaped per RFC 6901 in the pointer.
  requireOnlyError(withMember(body, "/options/a~1b~0c", 1), "/options/a~1b~0c", "unknown member");
}

TEST_CASE("missing members are named where they belong") {
  const Json body = validBody();
  requireOnlyError(without(body, "/objects/0/id"), "/objects/0/id", "is required");
  requireOnlyError(without(body, "/objects/0/pose/position/z"), "/objects/0/pose/position/z",
                   "is required");
  requireOnlyError(without(body, "/objects/0/shape/height"), "/objects/0/shape/height",
                   "is required");
  requireOnlyError(without(body, "/objects/0/shape/type"), "/objects/0/shape/type", "is required");
  requireOnlyError(without(body, "/targets/0/object"), "/targets/0/object", "is required");
  requireOnlyError(
      withMember(body, "/objects/0/pose/orientation", R"({"x": 0, "y": 0, "z": 0})"_json),
      "/objects/0/pose/orientation/w", "is required");
  // An object with nothing: every required member at once.
  const RequestError e = refusal(withMember(body, "/objects/1", Json::object()));
  CHECK(pointersOf(e.errors()) ==
        std::vector<std::string>{"/objects/1/id", "/objects/1/pose", "/objects/1/shape"});
}

TEST_CASE("a member of the wrong type is one error, its children unjudged") {
  const Json body = validBody();
  // The target names O1, which cannot be checked once /objects is unreadable: no second error.
  requireOnlyError(withMember(body, "/objects", "O1"), "/objects", "must be an array");
  requireOnlyError(withMember(body, "/objects/0/pose", "here"), "/objects/0/pose",
                   "must be an object");
  requireOnlyError(withMember(body, "/objects/0/shape", Json::array()), "/objects/0/shape",
                   "must be an object");
  requireOnlyError(withMember(body, "/objects/0/shape/type", 3), "/objects/0/shape/type",
                   "cylinder, box, sphere, mesh");
  requireOnlyError(withMember(body, "/objects/0/shape/type", "cone"), "/objects/0/shape/type",
                   "must be one of");
  requireOnlyError(withMember(body, "/cell", 5), "/cell", "built-in cell's name or an inline cell");
  requireOnlyError(withMember(body, "/targets", Json::object()), "/targets", "must be an array");
  requireOnlyError(withMember(body, "/targets/0", "O1"), "/targets/0", "must be an object");
  requireOnlyError(withMember(body, "/objects/0/pose/position/x", "0.5"),
                   "/objects/0/pose/position/x", "must be a number");
  requireOnlyError(withMember(body, "/targets/0/robot", 1), "/targets/0/robot", "must be a string");
}

TEST_CASE("numbers are finite and sizes positive") {
  const Json body = validBody();
  requireOnlyError(withMember(body, "/objects/0/shape/radius", 0), "/objects/0/shape/radius",
                   "must be > 0");
  requireOnlyError(withMember(body, "/objects/0/shape/height", -0.1), "/objects/0/shape/height",
                   "must be > 0");
  requireOnlyError(withMember(body, "/objects/0/shape/radius", NAN), "/objects/0/shape/radius",
                   "finite");
  requireOnlyError(withMember(body, "/objects/0/pose/position/y", INFINITY),
                   "/objects/0/pose/position/y", "finite");
  const Json sphere = R"({"type": "sphere", "radius": -1})"_json;
  requireOnlyError(withMember(body, "/objects/0/shape", sphere), "/objects/0/shape/radius", "> 0");
}

TEST_CASE("a box's size is exactly 3 positive numbers") {
  const Json body = validBody();
  const auto box = [&](Json size) {
    return withMember(body, "/objects/0/shape", {{"type", "box"}, {"size", std::move(size)}});
  };
  const ReadRequest dut = readPlanRequest(box({0.1, 0.2, 0.3}));
  REQUIRE(std::holds_alternative<Box>(dut.request.objects[0].shape));
  CHECK(std::get<Box>(dut.request.objects[0].shape).size.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  requireOnlyError(box({0.1, 0.2}), "/objects/0/shape/size", "exactly 3");
  requireOnlyError(box({0.1, 0.2, 0.3, 0.4}), "/objects/0/shape/size", "exactly 3");
  requireOnlyError(box(0.1), "/objects/0/shape/size", "exactly 3");
  const RequestError e = refusal(box({0.1, 0, -1}));
  CHECK(pointersOf(e.errors()) ==
        std::vector<std::string>{"/objects/0/shape/size/1", "/objects/0/shape/size/2"});
  requireOnlyError(box({0.1, "a", 0.3}), "/objects/0/shape/size/1", "must be a number");
  requireOnlyError(without(box({1, 1, 1}), "/objects/0/shape/size"), "/objects/0/shape/size",
                   "is required");
}

TEST_CASE("mesh shapes: format, strict base64, scale, and bytes that are a mesh") {
  const Json body = validBody();
  const auto mesh = [&](const std::string& format, const std::string& data, Json scale = nullptr) {
    Json shape = {{"type", "mesh"}, {"format", format}, {"data_base64", data}};
    if (!scale.is_null()) shape["scale"] = std::move(scale);
    return withMember(body, "/objects/0/shape", shape);
  };
  const std::string stl = encodeBase64(kTetrahedronStl);

  SECTION("a small ASCII STL reads") {
    const ReadRequest dut = readPlanRequest(mesh("stl", stl, 2.0));
    REQUIRE(std::holds_alternative<Mesh>(dut.request.objects[0].shape));
    const Mesh& read = std::get<Mesh>(dut.request.objects[0].shape);
    REQUIRE(read.triangles);
    CHECK(read.triangles->triangles.size() == 4);
    CHECK_FALSE(read.triangles->vertices.empty());
    double extent = 0;
    for (const auto& v : read.triangles->vertices) extent = std::max(extent, v.maxCoeff());
    CHECK(extent == Approx(0.2));  // scaled by 2
  }
  SECTION("bytes that are not a mesh") {
    requireOnlyError(mesh("stl", encodeBase64("hello, not a mesh")), "/objects/0/shape/data_base64",
                     "");
    requireOnlyError(mesh("obj", encodeBase64("# nothing here\n")), "/objects/0/shape/data_base64",
                     "");
  }
  SECTION("bad base64") {
    requireOnlyError(mesh("stl", "not base64!"), "/objects/0/shape/data_base64", "base64");
    requireOnlyError(mesh("stl", stl.substr(0, stl.size() - 1)), "/objects/0/shape/data_base64",
                     "base64");
    requireOnlyError(mesh("stl", "Zm9v\nYmFy"), "/objects/0/shape/data_base64", "base64");
    requireOnlyError(mesh("stl", ""), "/objects/0/shape/data_base64", "must not be empty");
  }
  SECTION("format and scale") {
    requireOnlyError(mesh("fbx", stl), "/objects/0/shape/format", "stl, obj, ply, dae");
    requireOnlyError(mesh("stl", stl, 0), "/objects/0/shape/scale", "> 0");
    requireOnlyError(mesh("stl", stl, "big"), "/objects/0/shape/scale", "must be a number");
    requireOnlyError(withMember(mesh("stl", stl), "/objects/0/shape/path", "/etc/passwd"),
                     "/objects/0/shape/path", "unknown member");
  }
}

TEST_CASE("strict base64") {
  CHECK(decodeBase64("Zm9vYmFy") == std::optional<std::string>("foobar"));
  CHECK(decodeBase64("Zm9vYg==") == std::optional<std::string>("foob"));
  CHECK(decodeBase64("Zm9vYmE=") == std::optional<std::string>("fooba"));
  CHECK(decodeBase64("") == std::optional<std::string>(""));
  CHECK(encodeBase64("fooba") == "Zm9vYmE=");
  for (const char* bad :
       {"Zm9vYg", "Zm9vYg=", "Zm9v Ymc=", "Zm9vYh==", "Zm9=Ymc=", "Zm-_", "===="}) {
    INFO(bad);
    CHECK_FALSE(decodeBase64(bad).has_value());
  }
  std::string all;
  for (int i = 0; i < 256; ++i) all.push_back(static_cast<char>(i));
  CHECK(decodeBase64(encodeBase64(all)) == std::optional<std::string>(all));
}

TEST_CASE("orientations are normalised with a warning, and a zero quaternion is refused") {
  const Json body = validBody();
  const std::string pointer = "/objects/0/pose/orientation";
  SECTION("unit") {
    const Json q = {{"x", 0}, {"y", 0}, {"z", std::sin(0.25)}, {"w", std::cos(0.25)}};
    const ReadRequest dut = readPlanRequest(withMember(body, pointer, q));
    CHECK(dut.warnings.empty());
    const Eigen::AngleAxisd rotation(dut.request.objects[0].X_WO.linear());
    CHECK(rotation.angle() == Approx(0.5));
  }
  SECTION("not unit: normalised") {
    const ReadRequest dut =
        readPlanRequest(withMember(body, pointer, R"({"x": 0, "y": 0, "z": 0, "w": 2})"_json));
    REQUIRE(dut.warnings.size() == 1);
    CHECK(dut.warnings[0].pointer == pointer);
    CHECK_THAT(dut.warnings[0].message, Catch::Contains("normalised"));
    CHECK(dut.request.objects[0].X_WO.linear().isApprox(Eigen::Matrix3d::Identity()));
  }
  SECTION("within 1e-6 of unit: no warning") {
    const ReadRequest dut = readPlanRequest(
        withMember(body, pointer, R"({"x": 0, "y": 0, "z": 0, "w": 1.0000001})"_json));
    CHECK(dut.warnings.empty());
  }
  SECTION("too short") {
    requireOnlyError(withMember(body, pointer, R"({"x": 0, "y": 0, "z": 0, "w": 0})"_json), pointer,
                     "below 1e-9");
    requireOnlyError(withMember(body, pointer, R"({"x": 1e-10, "y": 0, "z": 0, "w": 0})"_json),
                     pointer, "below 1e-9");
  }
}

TEST_CASE("object ids are unique identifiers that no fixed object of the cell uses") {
  const Json body = validBody();
  requireOnlyError(withMember(body, "/objects/1/id", ""), "/objects/1/id", "1 to 64 characters");
  requireOnlyError(withMember(body, "/objects/1/id", std::string(65, 'a')), "/objects/1/id",
                   "1 to 64");
  requireOnlyError(withMember(body, "/objects/1/id", "O 2"), "/objects/1/id", "[A-Za-z0-9_.-]");
  requireOnlyError(withMember(body, "/objects/1/id", "O\xC3\xA9"), "/objects/1/id", "1 to 64");
  requireOnlyError(withMember(body, "/objects/1/id", 2), "/objects/1/id", "must be a string");
  requireOnlyError(withMember(body, "/objects/1/id", "O1"), "/objects/1/id",
                   "duplicate id \"O1\" (also /objects/0)");
  requireOnlyError(withMember(body, "/objects/1/id", "table"), "/objects/1/id",
                   "fixed object of the cell");
  CHECK_NOTHROW(readPlanRequest(withMember(body, "/objects/1/id", std::string(64, 'a'))));
  CHECK_NOTHROW(readPlanRequest(withMember(body, "/objects/1/id", "a-b_c.9")));
}

TEST_CASE("movable defaults to true, and a fixed request object is an obstacle, never a target") {
  Json body = validBody();
  body["objects"][1]["movable"] = false;
  const ReadRequest dut = readPlanRequest(body);
  CHECK(dut.request.objects[0].movable);
  CHECK_FALSE(dut.request.objects[1].movable);
  requireOnlyError(withMember(body, "/targets/0/object", "O2"), "/targets/0/object", "movable");
  requireOnlyError(withMember(body, "/objects/1/movable", "no"), "/objects/1/movable",
                   "true or false");
}

TEST_CASE("grasps are \"auto\" or a non-empty list of tip poses") {
  const Json body = validBody();
  const std::string pointer = "/objects/0/grasps";
  SECTION("a list") {
    const Json grasps = R"([{"pose": {"position": {"x": 0, "y": 0, "z": 0.01},
                                       "orientation": {"x": 0, "y": 0.7071067811865476, "z": 0,
                                                       "w": 0.7071067811865476}}},
                            {"pose": {"position": {"x": 0, "y": 0, "z": -0.01}}}])"_json;
    const ReadRequest dut = readPlanRequest(withMember(body, pointer, grasps));
    const auto& read = dut.request.objects[0].grasps;
    REQUIRE(read.has_value());
    REQUIRE(read->size() == 2);
    const Grasp& g = (*read)[0];
    CHECK(g.X_OG.translation().isApprox(Eigen::Vector3d(0, 0, 0.01)));
    // The pre-grasp backs off 8 cm against the approach (the tip's z, here the object's x).
    const Eigen::Vector3d back_off = g.X_OPre.translation() - g.X_OG.translation();
    CHECK(back_off.isApprox(Eigen::Vector3d(-reachgraph::AutoGraspOptions{}.pre_grasp_offset, 0, 0),
                            1e-9));
  }
  SECTION("wrong forms") {
    requireOnlyError(withMember(body, pointer, "some"), pointer, "\"auto\" or an array");
    requireOnlyError(withMember(body, pointer, Json::array()), pointer, "1 to 1000");
    Json many = Json::array();
    for (int i = 0; i < 1001; ++i) many.push_back({{"pose", positionPose(0, 0, 0)}});
    requireOnlyError(withMember(body, pointer, many), pointer, "1 to 1000");
    many.erase(many.size() - 1);
    CHECK(readPlanRequest(withMember(body, pointer, many)).request.objects[0].grasps->size() ==
          1000);
  }
  SECTION("each bad element reported") {
    const Json grasps = R"([{"pose": {"position": {"x": 0, "y": 0}}}, {"pose": 3},
                            {}, {"pose": {"position": {"x": 0, "y": 0, "z": 0}}}])"_json;
    const RequestError e = refusal(withMember(body, pointer, grasps));
    CHECK(pointersOf(e.errors()) == std::vector<std::string>{"/objects/0/grasps/0/pose/position/z",
                                                             "/objects/0/grasps/1/pose",
                                                             "/objects/0/grasps/2/pose"});
  }
}

TEST_CASE("targets: one or two, each a movable object, robots distinct and of the cell") {
  Json body = validBody();
  SECTION("two targets read") {
    body["targets"] = R"([{"object": "O1", "robot": "R1"}, {"object": "O2"}])"_json;
    const ReadRequest dut = readPlanRequest(body);
    REQUIRE(dut.request.targets.size() == 2);
    CHECK(dut.request.targets[1].object == "O2");
    CHECK_FALSE(dut.request.targets[1].robot.has_value());
  }
  SECTION("count: at most two stay in hands, any number go to places") {
    requireOnlyError(withMember(body, "/targets", Json::array()), "/targets", "1 to 1000 targets");
    const Json three = R"([{"object": "O1"}, {"object": "O2"}, {"object": "O3"}])"_json;
    Json body3 = withMember(body, "/targets", three);
    body3["objects"].push_back(cylinderAt("O3", 0.6, 0.0));
    requireOnlyError(body3, "/targets", "3 targets without a place, at most 2");
    // With a place, the third goes there; two may even name the same arm.
    const Json place = R"({"position": {"x": 0.7, "y": 0.3, "z": 0.06}})"_json;
    body3["targets"][2]["place"] = place;
    body3["targets"][2]["robot"] = "R1";
    body3["targets"][0]["robot"] = "R1";
    const ReadRequest three_read = readPlanRequest(body3);
    REQUIRE(three_read.request.targets.size() == 3);
    CHECK(three_read.request.targets[2].places.size() == 1);
    CHECK(three_read.request.targets[2].places[0].translation().x() == Approx(0.7));
    CHECK(three_read.request.targets[0].places.empty());
    // A list of places, in order; each one a pose, named at its pointer.
    body3["targets"][2]["place"] = Json::array({place, place});
    CHECK(readPlanRequest(body3).request.targets[2].places.size() == 2);
    requireOnlyError(withMember(body3, "/targets/2/place", Json::array()), "/targets/2/place",
                     "a list of 1 to 64 poses");
    requireOnlyError(withMember(body3, "/targets/2/place/1", "tray"), "/targets/2/place/1", "");
    requireOnlyError(withMember(body3, "/targets/2/place", 3), "/targets/2/place", "");
  }
  SECTION("references") {
    requireOnlyError(withMember(body, "/targets/0/object", "O9"), "/targets/0/object",
                     "no object with id \"O9\"");
    requireOnlyError(withMember(body, "/targets/0/object", "table"), "/targets/0/object",
                     "fixed object of the cell");
    requireOnlyError(withMember(body, "/targets/0/robot", "R3"), "/targets/0/robot",
                     "no robot named \"R3\" in the cell (its robots: R1, R2)");
  }
  SECTION("duplicates") {
    requireOnlyError(withMember(body, "/targets", R"([{"object": "O1"}, {"object": "O1"}])"_json),
                     "/targets/1/object", "already the target /targets/0");
    requireOnlyError(
        withMember(body, "/targets",
                   R"([{"object": "O1", "robot": "R2"}, {"object": "O2", "robot": "R2"}])"_json),
        "/targets/1/robot", "at most one");
  }
  SECTION("a target whose object is broken is not reported twice") {
    Json broken = withMember(body, "/objects/0/shape/radius", -1);
    requireOnlyError(broken, "/objects/0/shape/radius", "> 0");
    requireOnlyError(withMember(body, "/objects/0/id", 5), "/objects/0/id", "must be a string");
  }
}

TEST_CASE("cells: a built-in name, or an unknown one listing the known names") {
  const Json body = validBody();
  requireOnlyError(withMember(body, "/cell", "dual_ur6"), "/cell",
                   "no built-in cell named \"dual_ur6\" (the built-in cells: dual_ur5)");
  requireOnlyError(withMember(body, "/cell", ""), "/cell", "dual_ur5");
}

TEST_CASE("at most 1000 objects") {
  Json body = validBody();
  for (int i = 0; i < 999; ++i)
    body["objects"].push_back(cylinderAt("X" + std::to_string(i), 0.5, 0));
  requireOnlyError(body, "/objects", "at most 1000");
  body["objects"].erase(body["objects"].size() - 1);
  CHECK(readPlanRequest(body).request.objects.size() == 1000);
}

TEST_CASE("every error comes at once, in document order") {
  Json body = validBody();
  body["objects"][0]["shape"]["radius"] = 0;
  body["objects"][1]["pose"]["position"]["x"] = "far";
  body["objects"][1]["grasp"] = "auto";
  body["targets"][0]["robot"] = "R7";
  body["options"] = R"({"seed": -4, "planer": "rrt_connect"})"_json;
  const RequestError e = refusal(body);
  CHECK(pointersOf(e.errors()) ==
        std::vector<std::string>{"/objects/0/shape/radius", "/objects/1/grasp",
                                 "/objects/1/pose/position/x", "/options/planer", "/options/seed",
                                 "/targets/0/robot"});
  CHECK_THAT(e.what(), Catch::Contains("6 errors") && Catch::Contains("/objects/0/shape/radius"));
}

TEST_CASE("array indices order numerically, and a flood of errors is capped") {
  Json body = validBody();
  for (int i = 0; i < 11; ++i) body["objects"].push_back({{"id", "bad id"}});
  const RequestError few = refusal(body);
  REQUIRE(few.errors().size() == 33);
  CHECK(few.errors()[0].pointer == "/objects/2/id");
  CHECK(few.errors().back().pointer == "/objects/12/shape");

  Json flood = validBody();
  for (int i = 0; i < 900; ++i) flood["objects"].push_back(Json::object());
  const RequestError capped = refusal(flood);
  CHECK(capped.errors().size() == 200);
  CHECK_THAT(capped.what(), Catch::Contains("2700 errors") && Catch::Contains("200 listed"));
}

TEST_CASE("parsePlanRequest: bad JSON is a syntax error, bad content an invalid request") {
  const ReadRequest dut = parsePlanRequest(validBody().dump());
  CHECK(dut.request.objects.size() == 2);
  try {
    (void)parsePlanRequest(R"({"cell": "dual_ur5", "cell": "dual_ur5"})");
    FAIL("accepted a duplicate member");
  } catch (const RequestError& e) {
    CHECK(e.kind() == RequestError::Kind::kSyntax);
    CHECK(e.errors().empty());
    CHECK_THAT(e.what(),
               Catch::Contains("duplicate member name \"cell\"") && Catch::Contains("byte 21"));
  }
  try {
    (void)parsePlanRequest("{}");
    FAIL("accepted {}");
  } catch (const RequestError& e) {
    CHECK(e.kind() == RequestError::Kind::kInvalid);
    CHECK(e.errors().size() == 3);
  }
}

TEST_CASE("the errors of a real request name the pointer escaped per RFC 6901") {
  Json body = validBody();
  body["objects"][0]["a/b"] = 1;
  body["objects"][0]["~"] = 1;
  const RequestError e = refusal(body);
  CHECK(pointersOf(e.errors()) == std::vector<std::string>{"/objects/0/a~1b", "/objects/0/~0"});
  CHECK(problemJson(e)["errors"][0]["pointer"] == "/objects/0/a~1b");
}

}  // namespace
}  // namespace reachgraph::api
