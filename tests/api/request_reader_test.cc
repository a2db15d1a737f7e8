#include "api/request_reader.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "api/base64.h"
#include "api/problem.h"
#include "planning/robot/builtin_cells.h"
#include "planning/scene/grasps.h"

#include <catch2/catch.hpp>

namespace reachgraph::api {
namespace {

using Json = nlohmann::json;
using Pointer = Json::json_pointer;

// A valid request on dual_ur5: two cylinders on the table, O1 for R1.
Json validBody() {
  return R"({
    "cell": "dual_ur5",
    "objects": [
      {"id": "O1", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
       "pose": {"position": {"x": 0.55, "y": 0.12, "z": 0.06}}},
      {"id": "O2", "movable": true, "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
       "pose": {"position": {"x": 0.45, "y": -0.1, "z": 0.06}}, "grasps": "auto"}
    ],
    "targets": [{"object": "O1", "robot": "R1"}]
  })"_json;
}

Json withMember(Json body, const std::string& pointer, Json value) {
  body[Pointer(pointer)] = std::move(value);
  return body;
}

Json without(Json body, const std::string& pointer) {
  const Pointer where(pointer);
  body[where.parent_pointer()].erase(where.back());
  return body;
}

// The RequestError readPlanRequest throws; fails the test when it throws none.
RequestError refusal(const Json& body) {
  try {
    (void)readPlanRequest(body);
  } catch (const RequestError& e) {
    return e;
  }
  FAIL("accepted: " << body.dump());
  return RequestError(RequestError::Kind::kInvalid, "");
}

std::string listed(const std::vector<FieldError>& errors) {
  std::string out;
  for (const FieldError& e : errors) out += "\n  " + e.pointer + ": " + e.message;
  return out;
}

std::vector<std::string> pointersOf(const std::vector<FieldError>& errors) {
  std::vector<std::string> out;
  for (const FieldError& e : errors) out.push_back(e.pointer);
  return out;
}

bool hasField(const std::vector<FieldError>& fields, const std::string& pointer,
              const std::string& substring) {
  return std::any_of(fields.begin(), fields.end(), [&](const FieldError& e) {
    return e.pointer == pointer && e.message.find(substring) != std::string::npos;
  });
}

// Checks that the body is refused with exactly one error, at `pointer`, saying `substring`.
void requireOnlyError(const Json& body, const std::string& pointer, const std::string& substring) {
  const RequestError e = refusal(body);
  INFO("errors:" << listed(e.errors()));
  CHECK(e.kind() == RequestError::Kind::kInvalid);
  CHECK(e.errors().size() == 1);
  CHECK(hasField(e.errors(), pointer, substring));
}

// Checks that the body is refused with (at least) an error at `pointer` saying `substring`.
void requireError(const Json& body, const std::string& pointer, const std::string& substring) {
  const RequestError e = refusal(body);
  INFO("errors:" << listed(e.errors()));
  CHECK(hasField(e.errors(), pointer, substring));
}

Json cylinderAt(const std::string& id, double x, double y) {
  return {{"id", id},
          {"shape", {{"type", "cylinder"}, {"radius", 0.03}, {"height", 0.12}}},
          {"pose", {{"position", {{"x", x}, {"y", y}, {"z", 0.06}}}}}};
}

Json positionPose(double x, double y, double z) {
  return {{"position", {{"x", x}, {"y", y}, {"z", z}}}};
}

Json ur5Robot(const std::string& name, double y) {
  return {{"name", name},
          {"urdf", ur5Urdf()},
          {"base_link", "base_link"},
          {"tip_link", "tcp"},
          {"base_pose", positionPose(0.0, y, 0.0)},
          {"home", {0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0}}};
}

Json inlineBody() {
  Json body = validBody();
  body["cell"] = {{"robots", {ur5Robot("left", 0.35), ur5Robot("right", -0.35)}},
                  {"fixed",
                   {{{"id", "bench"},
                     {"shape", {{"type", "box"}, {"size", {0.85, 1.2, 0.05}}}},
                     {"pose", positionPose(0.575, 0.0, -0.025)}}}}};
  body["targets"] = {{{"object", "O1"}, {"robot", "left"}}};
  return body;
}

// A tetrahedron, the smallest closed ASCII STL.
const char* const kTetrahedronStl = R"(solid tetrahedron
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 0.1 0
  vertex 0.1 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 0.1 0 0
  vertex 0 0 0.1
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 0.1
  vertex 0 0.1 0
 endloop
endfacet
facet normal 0.577 0.577 0.577
 outer loop
  vertex 0.1 0 0
  vertex 0 0.1 0
  vertex 0 0 0.1
 endloop
endfacet
endsolid tetrahedron
)";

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
  SECTION("count") {
    requireOnlyError(withMember(body, "/targets", Json::array()), "/targets", "1 or 2 targets");
    const Json three = R"([{"object": "O1"}, {"object": "O2"}, {"object": "O3"}])"_json;
    Json body3 = withMember(body, "/targets", three);
    body3["objects"].push_back(cylinderAt("O3", 0.6, 0.0));
    requireOnlyError(body3, "/targets", "1 or 2 targets");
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

TEST_CASE("problem bodies follow api-v1 Errors, without status") {
  const RequestError invalid(
      RequestError::Kind::kInvalid, "2 errors",
      {{"/objects/3/shape/radius", "must be > 0"}, {"/a~1b", "unknown member"}});
  const Json dut = problemJson(invalid);
  CHECK(dut["type"] == "urn:reachgraph:problem:invalid-request");
  CHECK(dut["title"].is_string());
  CHECK(dut["detail"] == "2 errors");
  CHECK_FALSE(dut.contains("status"));
  REQUIRE(dut["errors"].size() == 2);
  CHECK(dut["errors"][0] ==
        Json({{"pointer", "/objects/3/shape/radius"}, {"message", "must be > 0"}}));

  const Json syntax =
      problemJson(RequestError(RequestError::Kind::kSyntax, "invalid JSON at byte 0"));
  CHECK(syntax["type"] == "urn:reachgraph:problem:invalid-json");
  CHECK(syntax["errors"] == Json::array());

  // Never a body that cannot be serialised.
  const Json odd =
      problemJson(RequestError(RequestError::Kind::kInvalid, "x\xFF", {{"/\xC3", "y"}}));
  CHECK_NOTHROW(odd.dump());
  CHECK(escapePointerToken("a/b~c") == "a~1b~0c");
}

TEST_CASE("every problem document is written by one writer, with its status") {
  const Json plain = problemDocument("time-limit", "The time limit ran out", 500, "after 30 s\xFF");
  CHECK(plain["type"] == "urn:reachgraph:problem:time-limit");
  CHECK(plain["status"] == 500);
  CHECK(plain["errors"] == Json::array());
  CHECK(plain["detail"] == "after 30 s\xEF\xBF\xBD");
  CHECK(problemDocument(RequestError(RequestError::Kind::kSyntax, "x"))["status"] == 400);
  CHECK(problemDocument(RequestError(RequestError::Kind::kBusy, "x"))["status"] == 503);
  const Json invalid =
      problemDocument(RequestError(RequestError::Kind::kInvalid, "1 error", {{"/a", "b"}}));
  CHECK(invalid["status"] == 422);
  CHECK(invalid["errors"][0]["pointer"] == "/a");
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
