// The plan routes of ../../docs/api-v1.md through httplib's client, against
// a real HttpService on a free loopback port, planning with the service's
// own runner. Each test case is named after its route ("GET /v1/plans:
// ..."), so a route that breaks names itself. Jobs are waited for with
// ?wait=, never by sleeping; jobs that must stay queued are put in the
// store alone.
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "api/urscript_writer.h"
#include "tests/server/route_client.h"  // last: it includes httplib.h

namespace reachgraph::server {
namespace {

using nlohmann::json;
using namespace routes;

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

TEST_CASE("GET /v1/plans/{id}/request: the request as accepted, queued or finished",
          "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string body = exampleBody();
  const std::string finished = finishedJob(client, body);
  const Answer answer = client.get("/v1/plans/" + finished + "/request");
  REQUIRE(answer.status == 200);
  CHECK(answer.type == "application/json");
  CHECK(answer.body == body);
  const std::string queued = queuedJob(dut);
  CHECK(client.get("/v1/plans/" + queued + "/request").status == 200);
  const Answer unknown = client.get("/v1/plans/0123456789abcdef0123456789abcdef/request");
  CHECK(unknown.status == 404);
  CHECK(unknown.document().at("type").get<std::string>().find("not-found") != std::string::npos);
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
    "unknown one, 422 for an arm that is not a UR",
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
  // An arm that is not a UR runs no URScript: 422, naming it.
  const std::string panda = finishedJob(client, testing::exampleFile("panda_cell.json"));
  const Answer refused = client.get("/v1/plans/" + panda + "/urscript?robot=left");
  CHECK(refused.status == 422);
  CHECK(refused.document().at("type").get<std::string>().find("not-a-universal-robot") !=
        std::string::npos);
  CHECK_THAT(refused.document().at("detail").get<std::string>(), Catch::Contains("'left'"));
  checkProblem(client.get("/v1/plans/" + queuedJob(dut) + "/urscript?robot=R1"), 409, "no-result");
}

TEST_CASE(
    "GET /v1/plans/{id}/urscript?sync=: the step handshake by default, sync=none the open-loop "
    "program, 400 for a bad sync or line",
    "[server][routes]") {
  TestServer dut;
  Client client(dut.port());
  const std::string id = finishedJob(client);
  const json result = client.get("/v1/plans/" + id).document().at("result");
  const std::string urscript = "/v1/plans/" + id + "/urscript?robot=R1";
  const Answer synced = client.get(urscript);
  REQUIRE(synced.status == 200);
  CHECK_THAT(synced.body, Catch::Contains("  reachgraph_handshake(0, 1)  # wait for R2's program"));
  CHECK_THAT(synced.body, Catch::Contains("set_standard_digital_out(0, True)"));
  CHECK_THAT(synced.body, Catch::Contains("get_standard_digital_in(1)"));
  CHECK(synced.body == api::urscriptProgram(result, "R1").value());
  CHECK(client.get(urscript + "&sync=io").body == synced.body);

  const Answer open = client.get(urscript + "&sync=none");
  REQUIRE(open.status == 200);
  CHECK(open.type == "text/plain; charset=utf-8");
  api::UrscriptOptions open_loop;
  open_loop.sync = api::UrscriptSync::kNone;
  CHECK(open.body == api::urscriptProgram(result, "R1", open_loop).value());
  CHECK_THAT(open.body, !Catch::Contains("reachgraph_handshake"));
  CHECK_THAT(open.body, !Catch::Contains("standard_digital"));
  // The lines are ignored without a handshake, but must still be good.
  CHECK(client.get(urscript + "&sync=none&sync_output=4").body == open.body);

  const Answer moved = client.get(urscript + "&sync_output=3&sync_input=6");
  REQUIRE(moved.status == 200);
  CHECK_THAT(moved.body, Catch::Contains("set_standard_digital_out(4, True)"));
  CHECK_THAT(moved.body, Catch::Contains("get_standard_digital_in(7)"));
  CHECK_THAT(moved.body, !Catch::Contains("set_standard_digital_out(0,"));

  for (const std::string query : {"&sync=serial", "&sync=", "&sync=io&sync=none", "&sync=IO"}) {
    INFO(query);
    checkDetailNames(checkProblem(client.get(urscript + query), 400, "bad-query"), "sync");
  }
  for (const std::string name : {"sync_output", "sync_input"}) {
    for (const std::string& value :
         std::vector<std::string>{"7", "-1", "1e0", "", "x", "0&" + name + "=1"}) {
      INFO(name << "=" << value);
      checkDetailNames(
          checkProblem(client.get(urscript + "&" + name + "=" + value), 400, "bad-query"), name);
    }
  }
  checkProblem(client.get(urscript + "&sync=none&sync_input=9"), 400, "bad-query");
  // The query is checked before the job is looked at.
  checkDetailNames(
      checkProblem(client.get("/v1/plans/" + queuedJob(dut) + "/urscript?robot=R1&sync=open"), 400,
                   "bad-query"),
      "sync");
}

// ------------------------------------------------------------- the service

}  // namespace
}  // namespace reachgraph::server
