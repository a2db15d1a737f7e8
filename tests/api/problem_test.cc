// Problem documents of refused requests (api-v1 Errors): one writer,
// with the status each kind of refusal gets.
#include "api/problem.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "api/base64.h"
#include "api/request_reader.h"
#include "planning/robot/builtin_cells.h"
#include "planning/scene/grasps.h"
#include "tests/api/request_bodies.h"

#include <catch2/catch.hpp>

namespace reachgraph::api {
namespace {

using namespace request_bodies;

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

}  // namespace
}  // namespace reachgraph::api
