// Every route of ../../docs/api-v1.md through httplib's client, against a
// real HttpService on a free loopback port, planning with the service's own
// runner. Each test case is named after its route ("GET /v1/plans: ..."),
// so a route that breaks names itself. Jobs are waited for with ?wait=,
// never by sleeping; jobs that must stay queued are put in the store alone.
#include <cstddef>
#include <regex>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "server/job_store.h"
#include "tests/server/test_server.h"
#include "tests/support/example_file.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

// Last: httplib.h includes <resolv.h>, whose macros break Eigen headers.
#include <httplib.h>

namespace reachgraph::server {
namespace {

using nlohmann::json;

// What a route answered: its status, Content-Type, headers and body.
struct Answer {
  int status = 0;
  std::string type;
  httplib::Headers headers;
  std::string body;

  std::string header(const std::string& name) const {
    const auto found = headers.find(name);
    return found == headers.end() ? std::string() : found->second;
  }
  json document() const {
    INFO(body);
    REQUIRE(json::accept(body));
    return json::parse(body);
  }
};

// httplib's client on the test server's port, one connection per request.
class Client {
 public:
  explicit Client(int port) : http_("127.0.0.1", port) {
    http_.set_connection_timeout(10, 0);
    http_.set_read_timeout(90, 0);  // past the longest ?wait= (60 s)
    http_.set_write_timeout(10, 0);
  }

  Answer send(const std::string& method, const std::string& target, const std::string& body = "",
              const httplib::Headers& headers = {}) {
    httplib::Request request;
    request.method = method;
    request.path = target;
    request.headers = headers;
    request.body = body;
    const httplib::Result result = http_.send(request);
    INFO(method << " " << target << ": " << httplib::to_string(result.error()));
    REQUIRE(result);
    return {result->status, result->get_header_value("Content-Type"), result->headers,
            result->body};
  }
  Answer get(const std::string& target, const httplib::Headers& headers = {}) {
    return send("GET", target, "", headers);
  }
  Answer post(const std::string& target, const std::string& body, httplib::Headers headers = {}) {
    headers.emplace("Content-Type", "application/json");
    return send("POST", target, body, headers);
  }
  Answer remove(const std::string& target) { return send("DELETE", target); }

 private:
  httplib::Client http_;
};

// A problem document (RFC 9457) with this status and type.
json checkProblem(const Answer& answer, int status, const std::string& type) {
  INFO(answer.body);
  REQUIRE(answer.status == status);
  CHECK(answer.type == "application/problem+json");
  const json problem = answer.document();
  CHECK(problem.at("status") == status);
  CHECK(problem.at("type") == "urn:reachgraph:problem:" + type);
  return problem;
}

// The problem's detail mentions `word` (a 400 names its query parameter).
void checkDetailNames(const json& problem, const std::string& word) {
  CHECK_THAT(problem.at("detail").get<std::string>(), Catch::Contains(word));
}

// The JSON pointers a 422 names.
std::set<std::string> pointersOf(const json& problem) {
  std::set<std::string> pointers;
  for (const json& error : problem.at("errors")) pointers.insert(error.at("pointer"));
  return pointers;
}

std::string exampleBody() {
  return testing::exampleFile("experiment1.json");
}

// Another request (another seed): planned apart from the example.
std::string otherBody() {
  json body = json::parse(exampleBody());
  body["options"]["seed"] = 2;
  return body.dump();
}

const std::regex kJobId("[0-9a-f]{32}");

// Submits the example and waits for it: the id of a succeeded job.
std::string finishedJob(Client& client, const std::string& body = exampleBody()) {
  const Answer answer = client.post("/v1/plans?wait=60", body);
  INFO(answer.body);
  REQUIRE(answer.status == 201);
  const json job = answer.document();
  REQUIRE(job.at("status") == "succeeded");
  return job.at("id");
}

// A job in the store that no worker will run: it stays queued, no result.
std::string queuedJob(TestServer& dut) {
  return dut.store().insert(exampleBody(), "digest", 1, "");
}

// The ids of a list page, in its order.
std::vector<std::string> idsOf(const json& page) {
  std::vector<std::string> ids;
  for (const json& job : page.at("jobs")) ids.push_back(job.at("id"));
  return ids;
}

// ---------------------------------------------------------------- /v1/plans

TEST_CASE("POST /v1/plans: 202 Accepted with Location and the job", "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const Answer answer = client.post("/v1/plans", exampleBody());
  REQUIRE(answer.status == 202);
  CHECK(answer.type == "application/json");
  const json job = answer.document();
  const std::string id = job.at("id");
  CHECK(std::regex_match(id, kJobId));
  CHECK(answer.header("Location") == "/v1/plans/" + id);
  // Without ?wait= it is answered at once, whatever the job is by then.
  CHECK((job.at("status") == "queued" || job.at("status") == "running" ||
         job.at("status") == "succeeded"));
  CHECK(job.at("submitted_at").is_string());
  // It runs to its end: GET it with ?wait=.
  const Answer finished = client.get("/v1/plans/" + id + "?wait=60");
  REQUIRE(finished.status == 200);
  CHECK(finished.document().at("status") == "succeeded");
}

TEST_CASE("POST /v1/plans?wait=60: 201 Created with the finished job and its result",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const Answer answer = client.post("/v1/plans?wait=60", exampleBody());
  INFO(answer.body);
  REQUIRE(answer.status == 201);
  CHECK(answer.type == "application/json");
  const json job = answer.document();
  const std::string id = job.at("id");
  CHECK(answer.header("Location") == "/v1/plans/" + id);
  CHECK(job.at("status") == "succeeded");
  CHECK(job.at("finished_at").is_string());
  const json& result = job.at("result");
  CHECK(result.at("solved") == true);
  CHECK_FALSE(result.at("graph").at("nodes").empty());
  CHECK_FALSE(result.at("sequence").empty());
  // Prefer: wait=S does the same, and says it was applied.
  const Answer preferred = client.post("/v1/plans", exampleBody(), {{"Prefer", "wait=60"}});
  REQUIRE(preferred.status == 201);
  CHECK(preferred.header("Preference-Applied") == "wait=60");
  CHECK(preferred.document().at("status") == "succeeded");
}

TEST_CASE(
    "POST /v1/plans with an Idempotency-Key: the same body is the same job (200), another "
    "body 422",
    "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const Answer first = client.post("/v1/plans", exampleBody(), {{"Idempotency-Key", "routes-1"}});
  REQUIRE(first.status == 202);
  const std::string id = first.document().at("id");
  const Answer again =
      client.post("/v1/plans?wait=60", exampleBody(), {{"Idempotency-Key", "routes-1"}});
  REQUIRE(again.status == 200);
  CHECK(again.document().at("id") == id);
  CHECK(again.header("Location") == "/v1/plans/" + id);
  const json reused =
      checkProblem(client.post("/v1/plans", otherBody(), {{"Idempotency-Key", "routes-1"}}), 422,
                   "idempotency-key-reused");
  checkDetailNames(reused, "different body");
  // One job in all.
  const Answer list = client.get("/v1/plans");
  REQUIRE(list.status == 200);
  CHECK(idsOf(list.document()) == std::vector<std::string>{id});
}

TEST_CASE("POST /v1/plans with an invalid body: 422 naming each JSON pointer, 400 for bad JSON",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  json body = json::parse(exampleBody());
  body["objects"][0]["shape"]["radius"] = -1;
  body["options"]["optoins"] = 1;
  const json invalid = checkProblem(client.post("/v1/plans", body.dump()), 422, "invalid-request");
  const std::set<std::string> pointers = pointersOf(invalid);
  CHECK(pointers.count("/objects/0/shape/radius") == 1);
  CHECK(pointers.count("/options/optoins") == 1);
  // A missing member is named where it belongs.
  const std::set<std::string> missing =
      pointersOf(checkProblem(client.post("/v1/plans", "{}"), 422, "invalid-request"));
  CHECK(missing == std::set<std::string>{"/cell", "/objects", "/targets"});
  checkProblem(client.post("/v1/plans", R"({"cell": "dual_ur5",)"), 400, "invalid-json");
  // No job was made of any.
  CHECK(client.get("/v1/plans").document().at("jobs").empty());
}

TEST_CASE("POST /v1/plans with a bad ?wait: 400 naming wait, and no job", "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  for (const std::string wait : {"61", "-1", "1e1", "abc", "5&wait=6"}) {
    INFO("wait=" << wait);
    checkDetailNames(
        checkProblem(client.post("/v1/plans?wait=" + wait, exampleBody()), 400, "bad-query"),
        "wait");
  }
  CHECK(client.get("/v1/plans").document().at("jobs").empty());
}

TEST_CASE("GET /v1/plans: the jobs newest first, without their results, filtered by ?status=",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string a = finishedJob(client);
  const std::string b = finishedJob(client);
  const std::string queued = queuedJob(dut);

  const Answer all = client.get("/v1/plans");
  REQUIRE(all.status == 200);
  CHECK(all.type == "application/json");
  const json page = all.document();
  CHECK(idsOf(page) == std::vector<std::string>{queued, b, a});
  CHECK_FALSE(page.contains("next_cursor"));  // fewer than the default limit (20)
  for (const json& job : page.at("jobs")) {
    CHECK(job.contains("status"));
    CHECK(job.contains("submitted_at"));
    CHECK_FALSE(job.contains("result"));
  }
  CHECK(idsOf(client.get("/v1/plans?status=succeeded").document()) ==
        std::vector<std::string>{b, a});
  CHECK(idsOf(client.get("/v1/plans?status=queued").document()) ==
        std::vector<std::string>{queued});
  CHECK(client.get("/v1/plans?status=cancelled").document().at("jobs").empty());
}

TEST_CASE("GET /v1/plans?limit=&cursor=: pages joined by next_cursor", "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  std::vector<std::string> newest_first;
  for (int i = 0; i < 5; ++i) newest_first.insert(newest_first.begin(), queuedJob(dut));

  std::vector<std::string> seen;
  std::string target = "/v1/plans?limit=2";
  int pages = 0;
  for (; pages < 10; ++pages) {
    const Answer answer = client.get(target);
    INFO(target << "\n" << answer.body);
    REQUIRE(answer.status == 200);
    const json page = answer.document();
    const std::vector<std::string> ids = idsOf(page);
    CHECK(ids.size() <= 2);
    seen.insert(seen.end(), ids.begin(), ids.end());
    if (!page.contains("next_cursor")) break;
    REQUIRE(page.at("next_cursor").is_string());
    target = "/v1/plans?limit=2&cursor=" + page.at("next_cursor").get<std::string>();
  }
  CHECK(pages == 2);  // 2 + 2 + 1
  CHECK(seen == newest_first);
  // A full last page still carries a next_cursor; the page it leads to is empty.
  const json full = client.get("/v1/plans?limit=5").document();
  CHECK(idsOf(full) == newest_first);
  REQUIRE(full.contains("next_cursor"));
  const json after =
      client.get("/v1/plans?limit=5&cursor=" + full.at("next_cursor").get<std::string>())
          .document();
  CHECK(after.at("jobs").empty());
  CHECK_FALSE(after.contains("next_cursor"));
}

TEST_CASE("GET /v1/plans with a bad ?status, ?limit or ?cursor: 400 naming it",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"status=done", "status"}, {"status=queued&status=running", "status"},
      {"limit=0", "limit"},      {"limit=101", "limit"},
      {"limit=abc", "limit"},    {"limit=5&limit=6", "limit"},
      {"cursor=-1", "cursor"},   {"cursor=abc", "cursor"}};
  for (const auto& [query, name] : bad) {
    INFO(query);
    checkDetailNames(checkProblem(client.get("/v1/plans?" + query), 400, "bad-query"), name);
  }
}

// ------------------------------------------------------------ /v1/plans/{id}

TEST_CASE("GET /v1/plans/{id}: the job with its result", "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string id = finishedJob(client);
  const Answer answer = client.get("/v1/plans/" + id);
  REQUIRE(answer.status == 200);
  CHECK(answer.type == "application/json");
  const json job = answer.document();
  CHECK(job.at("id") == id);
  CHECK(job.at("status") == "succeeded");
  CHECK(job.at("submitted_at").is_string());
  CHECK(job.at("started_at").is_string());
  CHECK(job.at("finished_at").is_string());
  CHECK(job.at("attempts") == 1);
  CHECK(job.at("result").at("solved") == true);
  CHECK_FALSE(job.contains("error"));
  // ?wait= on a finished job answers it at once; Prefer: wait= says so.
  CHECK(client.get("/v1/plans/" + id + "?wait=60").document().at("id") == id);
  const Answer preferred = client.get("/v1/plans/" + id, {{"Prefer", "wait=30"}});
  REQUIRE(preferred.status == 200);
  CHECK(preferred.header("Preference-Applied") == "wait=30");
}

TEST_CASE("GET /v1/plans/{id}: a queued job has no result yet", "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string id = queuedJob(dut);
  const Answer answer = client.get("/v1/plans/" + id + "?wait=0");
  REQUIRE(answer.status == 200);
  const json job = answer.document();
  CHECK(job.at("status") == "queued");
  CHECK(job.at("started_at").is_null());
  CHECK(job.at("finished_at").is_null());
  CHECK(job.at("attempts") == 0);
  CHECK_FALSE(job.contains("result"));
}

TEST_CASE("GET /v1/plans/{id}: an unknown or malformed id is 404, a bad ?wait 400",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string unknown = "0123456789abcdef0123456789abcdef";
  checkDetailNames(checkProblem(client.get("/v1/plans/" + unknown), 404, "not-found"), unknown);
  checkProblem(client.get("/v1/plans/not-an-id"), 404, "not-found");
  checkProblem(client.get("/v1/plans/0123456789ABCDEF0123456789ABCDEF"), 404, "not-found");
  const std::string id = queuedJob(dut);
  checkDetailNames(checkProblem(client.get("/v1/plans/" + id + "?wait=99"), 400, "bad-query"),
                   "wait");
}

TEST_CASE("DELETE /v1/plans/{id}: a finished job is 409 and stays as it was, an unknown one 404",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string id = finishedJob(client);
  const json finished = checkProblem(client.remove("/v1/plans/" + id), 409, "finished");
  checkDetailNames(finished, "succeeded");
  CHECK(client.get("/v1/plans/" + id).document().at("status") == "succeeded");
  checkProblem(client.remove("/v1/plans/0123456789abcdef0123456789abcdef"), 404, "not-found");
  checkProblem(client.remove("/v1/plans/not-an-id"), 404, "not-found");
}

// ------------------------------------------------------ a job's result parts

TEST_CASE("GET /v1/plans/{id}/graph?format=json|dot|svg: the task graph", "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string id = finishedJob(client);
  const json graph = client.get("/v1/plans/" + id).document().at("result").at("graph");

  for (const std::string target : {"/graph", "/graph?format=json"}) {
    INFO(target);
    const Answer answer = client.get("/v1/plans/" + id + target);
    REQUIRE(answer.status == 200);
    CHECK(answer.type == "application/json");
    CHECK(answer.document() == graph);
  }
  const Answer dot = client.get("/v1/plans/" + id + "/graph?format=dot");
  REQUIRE(dot.status == 200);
  CHECK(dot.type == "text/vnd.graphviz");
  CHECK_THAT(dot.body, Catch::StartsWith("digraph task_graph"));
  for (const json& node : graph.at("nodes"))
    CHECK_THAT(dot.body, Catch::Contains(node.at("object").get<std::string>()));

  // SVG needs Graphviz's dot on the machine: 200 with it, 501 without.
  const Answer svg = client.get("/v1/plans/" + id + "/graph?format=svg");
  INFO("svg: " << svg.status << " " << svg.type);
  if (svg.status == 200) {
    CHECK(svg.type == "image/svg+xml");
    CHECK_THAT(svg.body, Catch::Contains("<svg"));
  } else {
    checkProblem(svg, 501, "no-graphviz");
  }
}

TEST_CASE("GET /v1/plans/{id}/graph: a bad format 400, no result 409, an unknown job 404",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string queued = queuedJob(dut);
  for (const std::string format : {"png", "", "json&format=dot"}) {
    INFO("format=" << format);
    checkDetailNames(checkProblem(client.get("/v1/plans/" + queued + "/graph?format=" + format),
                                  400, "bad-query"),
                     "format");
  }
  checkDetailNames(checkProblem(client.get("/v1/plans/" + queued + "/graph"), 409, "no-result"),
                   "queued");
  checkProblem(client.get("/v1/plans/0123456789abcdef0123456789abcdef/graph"), 404, "not-found");
}

TEST_CASE("GET /v1/plans/{id}/sequence?format=json|csv: one row per arm action",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string id = finishedJob(client);
  const Answer rows_answer = client.get("/v1/plans/" + id + "/sequence");
  REQUIRE(rows_answer.status == 200);
  CHECK(rows_answer.type == "application/json");
  const json rows = rows_answer.document().at("rows");
  REQUIRE_FALSE(rows.empty());
  for (const json& row : rows) {
    CHECK(row.contains("step"));
    CHECK((row.at("robot") == "R1" || row.at("robot") == "R2"));
    CHECK((row.at("action") == "remove" || row.at("action") == "grasp"));
    CHECK(row.at("object").is_string());
  }
  CHECK(client.get("/v1/plans/" + id + "/sequence?format=json").document().at("rows") == rows);

  const Answer csv = client.get("/v1/plans/" + id + "/sequence?format=csv");
  REQUIRE(csv.status == 200);
  CHECK(csv.type == "text/csv");
  CHECK_THAT(csv.body, Catch::StartsWith("step,robot,action,object,grasp,duration_s,points\r\n"));
  std::size_t lines = 0;
  for (std::size_t at = csv.body.find("\r\n"); at != std::string::npos;
       at = csv.body.find("\r\n", at + 2))
    ++lines;
  CHECK(lines == rows.size() + 1);

  checkDetailNames(
      checkProblem(client.get("/v1/plans/" + id + "/sequence?format=xml"), 400, "bad-query"),
      "format");
  checkProblem(client.get("/v1/plans/" + queuedJob(dut) + "/sequence"), 409, "no-result");
}

TEST_CASE(
    "GET /v1/plans/{id}/urscript?robot=R1: the arm's program, 400 without a robot or for an "
    "unknown one",
    "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string id = finishedJob(client);
  for (const std::string robot : {"R1", "R2"}) {
    INFO(robot);
    const Answer program = client.get("/v1/plans/" + id + "/urscript?robot=" + robot);
    REQUIRE(program.status == 200);
    CHECK(program.type == "text/plain; charset=utf-8");
    CHECK_THAT(program.body, Catch::Contains("def reachgraph_" + robot + "():"));
    CHECK_THAT(program.body, Catch::Contains("servoj("));
  }
  checkDetailNames(checkProblem(client.get("/v1/plans/" + id + "/urscript"), 400, "bad-query"),
                   "robot");
  checkDetailNames(
      checkProblem(client.get("/v1/plans/" + id + "/urscript?robot=R1&robot=R2"), 400, "bad-query"),
      "robot");
  checkDetailNames(
      checkProblem(client.get("/v1/plans/" + id + "/urscript?robot=R9"), 400, "bad-query"), "R9");
  checkProblem(client.get("/v1/plans/" + queuedJob(dut) + "/urscript?robot=R1"), 409, "no-result");
}

// ------------------------------------------------------------- the service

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

TEST_CASE("GET /v1/cells/{name}: a cell's robots with their URDF, an unknown cell 404",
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
  }
  CHECK(cell.at("fixed").is_array());
  checkDetailNames(checkProblem(client.get("/v1/cells/nope"), 404, "not-found"), "nope");
  checkProblem(client.get("/v1/cells/not%20a%20name"), 404, "not-found");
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
       {"/v1/plans", "/v1/plans/{id}", "/v1/plans/{id}/graph", "/v1/plans/{id}/sequence",
        "/v1/plans/{id}/urscript", "/v1/validate", "/v1/cells", "/v1/cells/{name}", "/healthz",
        "/readyz", "/metrics", "/v1/openapi.json"}) {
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
      {"PUT", "/v1/plans", "GET, POST"},   {"DELETE", "/v1/plans", "GET, POST"},
      {"POST", id, "DELETE, GET"},         {"PATCH", id, "DELETE, GET"},
      {"POST", id + "/graph", "GET"},      {"DELETE", id + "/sequence", "GET"},
      {"PUT", id + "/urscript", "GET"},    {"GET", "/v1/validate", "POST"},
      {"POST", "/v1/cells", "GET"},        {"DELETE", "/v1/cells/dual_ur5", "GET"},
      {"POST", "/v1/openapi.json", "GET"}, {"POST", "/healthz", "GET"},
      {"PUT", "/readyz", "GET"},           {"DELETE", "/metrics", "GET"}};
  for (const auto& [method, target, allow] : wrong) {
    INFO(method << " " << target);
    const Answer answer = client.send(method, target, method == "GET" ? "" : "{}",
                                      {{"Content-Type", "application/json"}});
    checkDetailNames(checkProblem(answer, 405, "method-not-allowed"), method);
    CHECK(answer.header("Allow") == allow);
  }
  for (const std::string target : {"/v1/nowhere", "/", "/v2/plans", "/v1/plans/0123/graph"}) {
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
