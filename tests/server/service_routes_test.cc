// The service routes of ../../docs/api-v1.md (validation, cells, the API
// document, health, readiness, metrics), the 405 every route answers to
// another method, and the API key, through httplib's client against a real
// HttpService on a free loopback port. Each test case is named after its
// route.
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/server/route_client.h"  // last: it includes httplib.h

namespace reachgraph::server {
namespace {

using nlohmann::json;
using namespace routes;

TEST_CASE("POST /v1/validate: 200 valid with its warnings, 422 for what a submit refuses",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const Answer valid = client.post("/v1/validate", exampleBody());
  REQUIRE(valid.status == 200);
  CHECK(valid.type == "application/json");
  CHECK(valid.document() == json{{"valid", true}, {"warnings", json::array()}});

  // A quaternion that is not unit length is normalised, with a warning.
  json body = json::parse(exampleBody());
  body["objects"][0]["pose"]["orientation"] = {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 2}};
  const Answer warned = client.post("/v1/validate", body.dump());
  REQUIRE(warned.status == 200);
  const json answer = warned.document();
  CHECK(answer.at("valid") == true);
  REQUIRE(answer.at("warnings").size() == 1);
  CHECK(answer.at("warnings").at(0).at("pointer") == "/objects/0/pose/orientation");
  CHECK_THAT(answer.at("warnings").at(0).at("message").get<std::string>(),
             Catch::Contains("normalised"));

  CHECK(pointersOf(checkProblem(client.post("/v1/validate", "{}"), 422, "invalid-request")) ==
        std::set<std::string>{"/cell", "/objects", "/targets"});
  checkProblem(client.post("/v1/validate", "[1,"), 400, "invalid-json");
  // Nothing is planned.
  CHECK(client.get("/v1/plans").document().at("jobs").empty());
}

TEST_CASE("GET /v1/cells: the built-in cells, without their URDF", "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const Answer answer = client.get("/v1/cells");
  REQUIRE(answer.status == 200);
  CHECK(answer.type == "application/json");
  const json cells = answer.document().at("cells");
  REQUIRE(cells.size() == 1);
  CHECK(cells.at(0).at("name") == "dual_ur5");
  REQUIRE(cells.at(0).at("robots").size() == 2);
  for (const json& robot : cells.at(0).at("robots")) CHECK_FALSE(robot.contains("urdf"));
}

TEST_CASE("GET /v1/cells/{name}: a cell's robots with their URDF and hand, an unknown cell 404",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const Answer answer = client.get("/v1/cells/dual_ur5");
  REQUIRE(answer.status == 200);
  CHECK(answer.type == "application/json");
  const json cell = answer.document();
  CHECK(cell.at("name") == "dual_ur5");
  const json& robots = cell.at("robots");
  REQUIRE(robots.size() == 2);
  CHECK(robots.at(0).at("name") == "R1");
  CHECK(robots.at(1).at("name") == "R2");
  for (const json& robot : robots) {
    CHECK(robot.at("joint_names").size() == 6);
    CHECK(robot.at("home").size() == 6);
    CHECK(robot.at("acceleration_limit") == 1.4);
    CHECK_THAT(robot.at("urdf").get<std::string>(), Catch::Contains("<robot"));
    // The hand is not in the URDF: its shapes come beside it, in the tip
    // link's frame, as many as the robot's hand bodies.
    const json& hand = robot.at("hand");
    CHECK(hand.size() == robot.at("hand_bodies"));
    for (const json& body : hand) {
      CHECK(body.at("shape").at("type").is_string());
      CHECK(body.at("pose").at("position").is_object());
    }
  }
  CHECK(cell.at("fixed").is_array());
  checkDetailNames(checkProblem(client.get("/v1/cells/nope"), 404, "not-found"), "nope");
  checkProblem(client.get("/v1/cells/not%20a%20name"), 404, "not-found");
}

TEST_CASE("GET /, /docs and /assets/*: the web page, built in, open without the API key",
          "[server][routes]") {
  HttpOptions options;
  options.api_key = "sesame";
  TestServer dut(options);
  Client client(dut.port());
  const Answer page = client.get("/");
  REQUIRE(page.status == 200);
  CHECK_THAT(page.type, Catch::StartsWith("text/html"));
  CHECK_THAT(page.body, Catch::Contains("/assets/viewer.js"));
  CHECK(page.header("Cache-Control") == "no-cache");
  const Answer script = client.get("/assets/viewer.js");
  REQUIRE(script.status == 200);
  CHECK_THAT(script.type, Catch::StartsWith("text/javascript"));
  CHECK(script.body.size() > 100000);  // three.js and urdf-loader inside
  CHECK(client.get("/assets/viewer.css").status == 200);
  // The API reference: Redoc, built in too, over the served document.
  const Answer docs = client.get("/docs");
  REQUIRE(docs.status == 200);
  CHECK_THAT(docs.body, Catch::Contains("/v1/openapi.json"));
  CHECK(client.get("/assets/redoc.standalone.js").status == 200);
  CHECK(client.get("/v1/cells").status == 401);  // the API still asks for the key
}

TEST_CASE("GET /v1/openapi.json: the OpenAPI document, every route in its paths",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const Answer answer = client.get("/v1/openapi.json");
  REQUIRE(answer.status == 200);
  CHECK(answer.type == "application/json");
  const json document = answer.document();
  CHECK_THAT(document.at("openapi").get<std::string>(), Catch::StartsWith("3.1"));
  const json& paths = document.at("paths");
  for (const std::string path :
       {"/v1/plans", "/v1/plans/{id}", "/v1/plans/{id}/graph", "/v1/plans/{id}/request",
        "/v1/plans/{id}/sequence", "/v1/plans/{id}/urscript", "/v1/validate", "/v1/cells",
        "/v1/cells/{name}", "/healthz", "/readyz", "/metrics", "/v1/openapi.json"}) {
    INFO(path);
    CHECK(paths.contains(path));
  }
}

TEST_CASE("GET /healthz: ok", "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const Answer answer = client.get("/healthz");
  REQUIRE(answer.status == 200);
  CHECK(answer.type == "application/json");
  CHECK(answer.document() == json{{"status", "ok"}});
}

TEST_CASE("GET /readyz: ready, with the queue and the workers", "[server][routes]") {
  TestServer dut(HttpOptions{}, runPlanJob, 2);
  Client client(dut.port());
  const Answer answer = client.get("/readyz");
  REQUIRE(answer.status == 200);
  CHECK(answer.type == "application/json");
  CHECK(answer.document() == json{{"ready", true}, {"queue_depth", 0}, {"workers", 2}});
}

TEST_CASE("GET /metrics: Prometheus text with the jobs, the queue and the requests by route",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string id = finishedJob(client);
  REQUIRE(client.get("/v1/plans/" + id).status == 200);
  REQUIRE(client.get("/healthz").status == 200);
  // A request is counted just after its answer is written: ask again until
  // those made are all in (a bounded number of times, no sleep).
  const std::vector<std::string> counted = {
      R"(reachgraph_http_requests_total{route="/v1/plans",status="201"} 1)",
      R"(reachgraph_http_requests_total{route="/v1/plans/{id}",status="200"} 1)",
      R"(reachgraph_http_requests_total{route="/healthz",status="200"} 1)"};
  const auto allCounted = [&counted](const std::string& text) {
    for (const std::string& line : counted)
      if (text.find(line) == std::string::npos) return false;
    return true;
  };
  Answer answer;
  for (int attempt = 0; attempt < 200; ++attempt) {
    answer = client.get("/metrics");
    REQUIRE(answer.status == 200);
    if (allCounted(answer.body)) break;
  }
  CHECK_THAT(answer.type, Catch::StartsWith("text/plain"));
  const std::string& text = answer.body;
  CHECK_THAT(text, Catch::Contains("# TYPE reachgraph_jobs gauge"));
  CHECK_THAT(text, Catch::Contains(R"(reachgraph_jobs{status="succeeded"} 1)"));
  CHECK_THAT(text, Catch::Contains("# TYPE reachgraph_queue_depth gauge"));
  CHECK_THAT(text, Catch::Contains("reachgraph_queue_depth 0"));
  CHECK_THAT(text, Catch::Contains("# TYPE reachgraph_http_requests_total counter"));
  for (const std::string& line : counted) CHECK_THAT(text, Catch::Contains(line));
  CHECK_THAT(text, !Catch::Contains(id));  // never a job id as a label
}

// ---------------------------------------------------------- every route

TEST_CASE("every route, with a wrong method: 405 with Allow, and an unknown path 404",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string id = "/v1/plans/0123456789abcdef0123456789abcdef";
  const std::vector<std::tuple<std::string, std::string, std::string>> wrong = {
      {"PUT", "/v1/plans", "GET, POST"},
      {"DELETE", "/v1/plans", "GET, POST"},
      {"POST", id, "DELETE, GET"},
      {"PATCH", id, "DELETE, GET"},
      {"POST", id + "/graph", "GET"},
      {"DELETE", id + "/sequence", "GET"},
      {"PUT", id + "/urscript", "GET"},
      {"GET", "/v1/validate", "POST"},
      {"POST", "/v1/cells", "GET"},
      {"DELETE", "/v1/cells/dual_ur5", "GET"},
      {"POST", "/v1/openapi.json", "GET"},
      {"POST", "/healthz", "GET"},
      {"PUT", "/readyz", "GET"},
      {"DELETE", "/metrics", "GET"},
      {"POST", "/", "GET"},
      {"PUT", "/assets/viewer.js", "GET"},
      {"PUT", id + "/request", "GET"}};
  for (const auto& [method, target, allow] : wrong) {
    INFO(method << " " << target);
    const Answer answer = client.send(method, target, method == "GET" ? "" : "{}",
                                      {{"Content-Type", "application/json"}});
    checkDetailNames(checkProblem(answer, 405, "method-not-allowed"), method);
    CHECK(answer.header("Allow") == allow);
  }
  for (const std::string target :
       {"/v1/nowhere", "/index.html", "/assets/viewerXjs", "/v2/plans", "/v1/plans/0123/graph"}) {
    INFO(target);
    checkDetailNames(checkProblem(client.get(target), 404, "not-found"), target);
  }
}

TEST_CASE(
    "every /v1/ route, with an API key: 401 and WWW-Authenticate without the Bearer key, 200 "
    "with it, and the probes open",
    "[server][routes]") {
  HttpOptions options;
  options.api_key = "s3cret";
  TestServer dut(options);
  Client client(dut.port());
  const httplib::Headers right = {{"Authorization", "Bearer s3cret"}};
  for (const httplib::Headers& headers :
       {httplib::Headers{}, httplib::Headers{{"Authorization", "Bearer wrong"}},
        httplib::Headers{{"Authorization", "s3cret"}},
        httplib::Headers{{"Authorization", "Basic czNjcmV0"}}}) {
    INFO((headers.empty() ? "no Authorization" : headers.begin()->second));
    const Answer refused = client.get("/v1/cells", headers);
    checkProblem(refused, 401, "unauthorized");
    CHECK(refused.header("WWW-Authenticate") == "Bearer");
  }
  // Before any validation or lookup.
  checkProblem(client.post("/v1/plans", "{}"), 401, "unauthorized");
  checkProblem(client.get("/v1/plans/0123456789abcdef0123456789abcdef"), 401, "unauthorized");
  CHECK(client.get("/v1/plans").document().at("status") == 401);

  CHECK(client.get("/v1/cells", right).status == 200);
  CHECK(client.get("/v1/plans", right).status == 200);
  const Answer created = client.post("/v1/plans?wait=60", exampleBody(), right);
  REQUIRE(created.status == 201);
  const std::string id = created.document().at("id");
  CHECK(client.get("/v1/plans/" + id + "/sequence?format=csv", right).status == 200);
  for (const std::string probe : {"/healthz", "/readyz", "/metrics"}) {
    INFO(probe);
    CHECK(client.get(probe).status == 200);
  }
}

}  // namespace
}  // namespace reachgraph::server
