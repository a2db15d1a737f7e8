#pragma once

// Plan request bodies and the checks the request reader's tests share: a
// valid dual_ur5 request and an inline-cell one, edits at JSON pointers,
// and what a refused request names.

#include <string>
#include <vector>

#include "api/request_error.h"
#include "api/request_reader.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace reachgraph::api::request_bodies {

using Json = nlohmann::json;
using Pointer = Json::json_pointer;

// A valid request on dual_ur5: two cylinders on the table, O1 for R1.
inline Json validBody() {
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

inline Json withMember(Json body, const std::string& pointer, Json value) {
  body[Pointer(pointer)] = std::move(value);
  return body;
}

inline Json without(Json body, const std::string& pointer) {
  const Pointer where(pointer);
  body[where.parent_pointer()].erase(where.back());
  return body;
}

// The RequestError readPlanRequest throws; fails the test when it throws none.
inline RequestError refusal(const Json& body) {
  try {
    (void)readPlanRequest(body);
  } catch (const RequestError& e) {
    return e;
  }
  FAIL("accepted: " << body.dump());
  return RequestError(RequestError::Kind::kInvalid, "");
}

inline std::string listed(const std::vector<FieldError>& errors) {
  std::string out;
  for (const FieldError& e : errors) out += "\n  " + e.pointer + ": " + e.message;
  return out;
}

inline std::vector<std::string> pointersOf(const std::vector<FieldError>& errors) {
  std::vector<std::string> out;
  for (const FieldError& e : errors) out.push_back(e.pointer);
  return out;
}

inline bool hasField(const std::vector<FieldError>& fields, const std::string& pointer,
                     const std::string& substring) {
  return std::any_of(fields.begin(), fields.end(), [&](const FieldError& e) {
    return e.pointer == pointer && e.message.find(substring) != std::string::npos;
  });
}

// Checks that the body is refused with exactly one error, at `pointer`, saying `substring`.
inline void requireOnlyError(const Json& body, const std::string& pointer,
                             const std::string& substring) {
  const RequestError e = refusal(body);
  INFO("errors:" << listed(e.errors()));
  CHECK(e.kind() == RequestError::Kind::kInvalid);
  CHECK(e.errors().size() == 1);
  CHECK(hasField(e.errors(), pointer, substring));
}

// Checks that the body is refused with (at least) an error at `pointer` saying `substring`.
inline void requireError(const Json& body, const std::string& pointer,
                         const std::string& substring) {
  const RequestError e = refusal(body);
  INFO("errors:" << listed(e.errors()));
  CHECK(hasField(e.errors(), pointer, substring));
}

inline Json cylinderAt(const std::string& id, double x, double y) {
  return {{"id", id},
          {"shape", {{"type", "cylinder"}, {"radius", 0.03}, {"height", 0.12}}},
          {"pose", {{"position", {{"x", x}, {"y", y}, {"z", 0.06}}}}}};
}

inline Json positionPose(double x, double y, double z) {
  return {{"position", {{"x", x}, {"y", y}, {"z", z}}}};
}

inline Json ur5Robot(const std::string& name, double y) {
  return {{"name", name},
          {"urdf", ur5Urdf()},
          {"base_link", "base_link"},
          {"tip_link", "tcp"},
          {"base_pose", positionPose(0.0, y, 0.0)},
          {"home", {0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0}}};
}

inline Json inlineBody() {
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
inline const char* const kTetrahedronStl = R"(solid tetrahedron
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

}  // namespace reachgraph::api::request_bodies
