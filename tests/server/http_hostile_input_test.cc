// Hostile bytes against a real HttpService on a loopback port: framing,
// media types, query ranges, non-UTF-8 text in every place a request can
// carry it, and a mesh that hangs the importer. Each exchange is one raw
// connection with a bounded receive time, so no test can hang.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "api/base64.h"
#include "planning/geometry/mesh_loader.h"
#include "server/http_service.h"
#include "server/worker_pool.h"
#include "tests/server/test_server.h"
#include "tests/support/example_file.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace reachgraph::server {
namespace {

using nlohmann::json;

// Jobs are not planned here: these tests are about what reaches the routes.
JobOutcome succeedAtOnce(const JobRecord&, const std::atomic<bool>*) {
  return {JobStatus::kSucceeded, "{}", ""};
}

// Holds every job while `holding` (or until cancelled): a plan that runs long.
std::atomic<bool> holding{false};
JobOutcome succeedWhenLetGo(const JobRecord&, const std::atomic<bool>* cancel) {
  while (holding && !cancel->load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return {JobStatus::kSucceeded, "{}", ""};
}

// The fixture, with this file's runner unless a test gives its own.
struct LiveService : TestServer {
  explicit LiveService(HttpOptions options = {}, JobRunner runner = succeedAtOnce)
      : TestServer(std::move(options), std::move(runner)) {}
};

// A problem document: JSON that parses (so valid UTF-8) with its own status.
void requireProblem(const Reply& reply, int status) {
  INFO(reply.head << "\n" << reply.body);
  REQUIRE(reply.status == status);
  const json problem = json::parse(reply.body);
  CHECK(problem.at("status") == status);
  CHECK(problem.at("type").get<std::string>().rfind("urn:reachgraph:problem:", 0) == 0);
}

const std::string kJson = "Content-Type: application/json\r\n";

std::string exampleBody() {
  return testing::exampleFile("experiment1.json");
}

TEST_CASE("bytes that are not UTF-8 in a path, a query or a header never take the server down",
          "[server]") {
  HttpOptions options;
  const LiveService dut(options);
  const std::string id = "0123456789abcdef0123456789abcdef";
  const std::vector<std::string> targets = {"/%FF",
                                            "/v1/%C3%28",
                                            "/v1/plans/%FF%FE",
                                            "/v1/cells/%ED%A0%80",
                                            "/v1/plans?status=%FF",
                                            "/v1/plans?limit=%FF",
                                            "/v1/plans?cursor=%C0%AF",
                                            "/v1/plans/" + id + "?wait=%FF",
                                            "/v1/plans/" + id + "/graph?format=%FF",
                                            "/v1/plans/" + id + "/sequence?format=%FE",
                                            "/v1/plans/" + id + "/urscript?robot=%FF",
                                            "/v1/validate?x=%FF",
                                            "/healthz?%FF=%FF",
                                            "/\xFF\xFE"};
  for (const std::string& target : targets) {
    for (const std::string method : {"GET", "POST", "DELETE", "PUT", "PATCH"}) {
      for (const std::string header :
           {"", "X-Junk: \xFF\xFE\r\n", "Prefer: wait=\xC3\x28\r\n", "Idempotency-Key: \xFF\r\n",
            "Content-Type: \xFF/json\r\n"}) {
        const Reply reply =
            dut.request(method, target, header + (method == "POST" ? kJson : ""), "{}");
        INFO(method << " " << target << " " << header);
        REQUIRE(reply.status >= 200);
        REQUIRE(reply.status < 500);
        if (reply.status >= 400) requireProblem(reply, reply.status);
      }
    }
  }
  const Reply unknown = dut.request("GET", "/%FF");
  requireProblem(unknown, 404);
  CHECK_THAT(json::parse(unknown.body).at("detail").get<std::string>(),
             Catch::Contains("\xEF\xBF\xBD"));
  CHECK(dut.healthy());
}

TEST_CASE("a bad key's bytes are not UTF-8 either", "[server]") {
  HttpOptions options;
  options.api_key = "secret";
  const LiveService dut(options);
  requireProblem(dut.request("GET", "/v1/plans", "Authorization: Bearer \xFF\xFE\r\n"), 401);
  CHECK(dut.request("GET", "/v1/plans", "Authorization: Bearer secret\r\n").status == 200);
}

TEST_CASE("a message whose length is in doubt is refused before routing, and the connection closes",
          "[server]") {
  const LiveService dut;
  const std::string head = "POST /v1/validate HTTP/1.1\r\nHost: x\r\n" + kJson;
  for (const std::string lengths : {"Content-Length: +2\r\n", "Content-Length: 2, 2\r\n",
                                    "Content-Length: 2\r\nContent-Length: 3\r\n",
                                    "Content-Length: 0x2\r\n", "Content-Length: 2 2\r\n"}) {
    INFO(lengths);
    const Reply reply = dut.exchange(head + lengths + "\r\n{}");
    requireProblem(reply, 400);
    CHECK_THAT(reply.head, Catch::Contains("Connection: close"));
    CHECK(json::parse(reply.body).at("type") == "urn:reachgraph:problem:bad-content-length");
  }
  // The same length twice is one length (RFC 9112 §6.3).
  CHECK(dut.exchange(head + "Content-Length: 2\r\nContent-Length: 2\r\nConnection: close\r\n\r\n{}")
            .status == 422);
  CHECK(dut.healthy());
}

TEST_CASE("too many header fields or too many header bytes get 431", "[server]") {
  const LiveService dut;
  std::string many;
  for (int i = 0; i < 5000; ++i) many += "X-Field-" + std::to_string(i) + ": y\r\n";
  requireProblem(dut.request("GET", "/healthz", many), 431);
  std::string hundred;
  for (int i = 0; i < 97; ++i)
    hundred += "X-Field-" + std::to_string(i) + ": y\r\n";  // with Host, Connection
  CHECK(dut.request("GET", "/healthz", hundred).status == 200);
  std::string large;
  for (int i = 0; i < 20; ++i)
    large += "X-Large-" + std::to_string(i) + ": " + std::string(4000, 'a') + "\r\n";
  requireProblem(dut.request("GET", "/healthz", large), 431);
  CHECK(dut.healthy());
}

TEST_CASE("a POST body that is not declared JSON gets 415", "[server]") {
  const LiveService dut;
  for (const std::string route : {"/v1/plans", "/v1/validate"}) {
    for (const std::string type :
         {"", "Content-Type: text/plain\r\n", "Content-Type: multipart/form-data\r\n",
          "Content-Type: application/jsonx\r\n", "Content-Type: application/json-seq\r\n",
          "Content-Type: text/json\r\n"}) {
      INFO(route << " " << type);
      requireProblem(dut.request("POST", route, type, "{}"), 415);
    }
    for (const std::string type :
         {"Content-Type: application/json\r\n", "Content-Type: Application/JSON\r\n",
          "Content-Type: application/json; charset=utf-8\r\n",
          "Content-Type: application/vnd.cell+json\r\n"}) {
      INFO(route << " " << type);
      requireProblem(dut.request("POST", route, type, "{}"),
                     422);  // read as JSON, and found wanting
    }
  }
}

TEST_CASE("every query parameter is range-checked and named when wrong", "[server]") {
  const LiveService dut;
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"/v1/plans?limit=99999999999999999999", "limit"},
      {"/v1/plans?limit=5abc", "limit"},
      {"/v1/plans?limit=", "limit"},
      {"/v1/plans?limit=0", "limit"},
      {"/v1/plans?limit=101", "limit"},
      {"/v1/plans?limit=%2B5", "limit"},
      {"/v1/plans?limit=5&limit=6", "limit"},
      {"/v1/plans?cursor=-1", "cursor"},
      {"/v1/plans?cursor=1e3", "cursor"},
      {"/v1/plans?status=done", "status"},
      {"/v1/plans?wait=61", "wait"},
      {"/v1/plans?wait=0x10", "wait"},
      {"/v1/plans?wait=1e1", "wait"},
      {"/v1/plans?wait=inf", "wait"}};
  for (const auto& [target, name] : bad) {
    INFO(target);
    const Reply reply = target.find("wait") != std::string::npos
                            ? dut.request("POST", target, kJson, exampleBody())
                            : dut.request("GET", target);
    requireProblem(reply, 400);
    CHECK_THAT(json::parse(reply.body).at("detail").get<std::string>(), Catch::Contains(name));
  }
  CHECK(dut.request("GET", "/v1/plans?limit=100&cursor=0&status=queued").status == 200);
}

TEST_CASE(
    "a mesh that hangs the importer is a 422 at its pointer, and the server answers meanwhile",
    "[server]") {
  const LiveService dut;
  json body = json::parse(exampleBody());
  body["objects"][0]["shape"] = {
      {"type", "mesh"},
      {"format", "ply"},
      {"data_base64", api::encodeBase64("ply\nformat ascii 1.0\nelement vertex 3\n")}};
  Reply reply;  // Catch2 asserts on this thread only
  std::thread hostile(
      [&] { reply = dut.request("POST", "/v1/validate", kJson, body.dump(), 30.0); });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const bool healthy_meanwhile = dut.healthy();  // while the child spins
  hostile.join();
  CHECK(healthy_meanwhile);
  requireProblem(reply, 422);
  CHECK(json::parse(reply.body).at("errors").at(0).at("pointer") == "/objects/0/shape/data_base64");
  CHECK(dut.healthy());
}

TEST_CASE(
    "while meshes hold every importer, another mesh gets 503 with Retry-After, and the same "
    "bytes again cost nothing",
    "[server]") {
  const LiveService dut;
  json hanging = json::parse(exampleBody());
  hanging["objects"][0]["shape"] = {
      {"type", "mesh"},
      {"format", "ply"},
      {"data_base64", api::encodeBase64("ply\nformat ascii 1.0\nelement vertex 4\n")}};
  const MeshCacheStats at_start = meshCacheStats();
  std::vector<std::thread> spinning;
  std::vector<Reply> hung(kMeshImportSlots);  // Catch2 asserts on this thread only
  for (std::size_t i = 0; i < kMeshImportSlots; ++i) {
    spinning.emplace_back(
        [&, i] { hung[i] = dut.request("POST", "/v1/validate", kJson, hanging.dump(), 30.0); });
  }
  // Until both have taken an importer (a slot is taken before its child starts).
  for (int i = 0; i < 3000 && meshCacheStats().misses < at_start.misses + kMeshImportSlots; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  json other = json::parse(exampleBody());
  other["objects"][0]["shape"] = {
      {"type", "mesh"},
      {"format", "obj"},
      {"data_base64", api::encodeBase64("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")}};
  const Reply busy = dut.request("POST", "/v1/validate", kJson, other.dump());
  CHECK(dut.healthy());
  for (auto& thread : spinning) thread.join();
  std::vector<std::string> reasons;
  for (const Reply& reply : hung) {
    requireProblem(reply, 422);
    reasons.push_back(json::parse(reply.body).at("errors").at(0).at("message"));
  }
  // Where the importer spins (not under ASan, which can stop it at once on
  // these bytes) both children were busy for their seconds of CPU. The
  // bytes are this test's own: the outcome of others' is kept already.
  const bool spun = reasons[0].find("CPU time") != std::string::npos &&
                    reasons[1].find("CPU time") != std::string::npos;
  if (spun || busy.status == 503) {
    requireProblem(busy, 503);
    CHECK(json::parse(busy.body).at("type") == "urn:reachgraph:problem:busy");
    CHECK_THAT(busy.head, Catch::Contains("Retry-After: "));
  }

  CHECK(dut.request("POST", "/v1/validate", kJson, other.dump()).status == 200);
  // The outcome of the hanging bytes is kept: refused again without a child.
  // Unless the clock stopped both children first (a machine too loaded to
  // give them their CPU seconds): that says nothing of the bytes, and is
  // not kept.
  const bool judged = std::any_of(reasons.begin(), reasons.end(), [](const std::string& reason) {
    return reason.find("took longer than") == std::string::npos;
  });
  const MeshCacheStats before = meshCacheStats();
  requireProblem(dut.request("POST", "/v1/validate", kJson, hanging.dump()), 422);
  if (judged) {
    CHECK(meshCacheStats().hits == before.hits + 1);
    CHECK(meshCacheStats().misses == before.misses);
  }
  const Reply metrics = dut.request("GET", "/metrics");
  CHECK_THAT(metrics.body,
             Catch::Contains(spun ? "reachgraph_mesh_imports_total{outcome=\"busy\"} 1"
                                  : "reachgraph_mesh_imports_total{outcome=\"busy\"}"));
}

int countOf(const std::string& text, const std::string& part) {
  int count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
    ++count;
  return count;
}

TEST_CASE("clients that trickle a header or a body, or send nothing, take no thread and get 408",
          "[server]") {
  HttpOptions options;
  options.http_threads = 1;  // one slow client would have taken the only thread
  options.header_timeout_s = 1;
  options.request_timeout_s = 2;
  const LiveService dut(options);
  std::vector<std::unique_ptr<OpenConnection>> silent, trickling, short_body;
  for (int i = 0; i < 4; ++i) silent.push_back(std::make_unique<OpenConnection>(dut.port()));
  for (int i = 0; i < 3; ++i) {
    trickling.push_back(std::make_unique<OpenConnection>(dut.port()));
    trickling.back()->send("GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: ");
    short_body.push_back(std::make_unique<OpenConnection>(dut.port()));
    short_body.back()->send("POST /v1/validate HTTP/1.1\r\nHost: x\r\n" + kJson +
                            "Content-Length: 100\r\n\r\n{\"cell\"");
  }
  CHECK(dut.healthy());
  trickling[0]->send("a");  // bytes inside the deadline do not extend it
  CHECK(dut.healthy());

  const std::string header_late = trickling[0]->receive(5.0);
  INFO(header_late);
  CHECK(header_late.rfind("HTTP/1.1 408 ", 0) == 0);
  CHECK_THAT(header_late, Catch::Contains("urn:reachgraph:problem:request-timeout"));
  CHECK_THAT(header_late, Catch::Contains("header did not arrive"));
  CHECK(silent[0]->receive(5.0).rfind("HTTP/1.1 408 ", 0) == 0);
  const std::string body_late = short_body[0]->receive(5.0);
  CHECK(body_late.rfind("HTTP/1.1 408 ", 0) == 0);
  CHECK_THAT(body_late, Catch::Contains("body did not arrive"));

  const Reply metrics = dut.request("GET", "/metrics");
  CHECK_THAT(metrics.body,
             Catch::Contains("reachgraph_http_refused_total{reason=\"request-timeout\"}"));
  CHECK_THAT(metrics.body, Catch::Contains("reachgraph_http_connections_waiting"));
  CHECK(dut.healthy());
}

TEST_CASE("requests sent together on one kept-alive connection are each answered, in order",
          "[server]") {
  const LiveService dut;
  const OpenConnection connection(dut.port());
  const std::string validate =
      "POST /v1/validate HTTP/1.1\r\nHost: x\r\n" + kJson + "Content-Length: 2\r\n\r\n{}";
  connection.send("GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n" + validate +
                  "GET /nowhere HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  const std::string answers = connection.receive(10.0);
  INFO(answers);
  CHECK(countOf(answers, "HTTP/1.1 ") == 3);
  const auto ok = answers.find("HTTP/1.1 200"), invalid = answers.find("HTTP/1.1 422"),
             unknown = answers.find("HTTP/1.1 404");
  REQUIRE(ok != std::string::npos);
  REQUIRE(invalid != std::string::npos);
  REQUIRE(unknown != std::string::npos);
  CHECK(ok < invalid);
  CHECK(invalid < unknown);
  // A connection kept alive is held between requests, not a thread.
  const OpenConnection idle(dut.port());
  idle.send("GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n");
  CHECK(idle.receive(5.0, "\"ok\"").rfind("HTTP/1.1 200", 0) == 0);
  CHECK(dut.healthy());
}

TEST_CASE("connections over the limit get 503, and the server serves again when they go",
          "[server]") {
  HttpOptions options;
  options.max_connections = 2;
  const LiveService dut(options);
  {
    const OpenConnection first(dut.port()), second(dut.port());
    const Reply refused = dut.request("GET", "/healthz");
    requireProblem(refused, 503);
    CHECK(json::parse(refused.body).at("type") == "urn:reachgraph:problem:too-many-connections");
  }
  bool served = false;
  for (int attempt = 0; attempt < 50 && !served; ++attempt) {
    served = dut.healthy();
    if (!served) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  CHECK(served);
}

TEST_CASE(
    "a body over the limit is refused from its header, a bare LF at once, and doubtful framing "
    "closes",
    "[server]") {
  HttpOptions options;
  options.max_body_bytes = 1000;
  const LiveService dut(options);
  {  // 413 as soon as the header says so: the body is never waited for
    const OpenConnection connection(dut.port());
    connection.send("POST /v1/plans HTTP/1.1\r\nHost: x\r\n" + kJson +
                    "Content-Length: 999999999\r\n\r\n{");
    const std::string answer = connection.receive(5.0);
    CHECK(answer.rfind("HTTP/1.1 413 ", 0) == 0);
    CHECK_THAT(answer, Catch::Contains("urn:reachgraph:problem:too-large"));
  }
  {  // a header line ended by a bare LF
    const OpenConnection connection(dut.port());
    connection.send("GET /healthz HTTP/1.1\r\nX-Bare: a\n\n");
    const std::string answer = connection.receive(5.0);
    CHECK(answer.rfind("HTTP/1.1 400 ", 0) == 0);
    CHECK_THAT(answer, Catch::Contains("bad-line-ending"));
  }
  {  // after a Transfer-Encoding refusal nothing more is read as a request
    const OpenConnection connection(dut.port());
    connection.send("POST /v1/validate HTTP/1.1\r\nHost: x\r\n" + kJson +
                    "Transfer-Encoding: chunked\r\n\r\n2\r\n{}\r\n0\r\n\r\nGET /healthz "
                    "HTTP/1.1\r\nHost: x\r\n\r\n");
    const std::string answers = connection.receive(5.0);
    INFO(answers);
    CHECK(answers.rfind("HTTP/1.1 400 ", 0) == 0);
    CHECK(countOf(answers, "HTTP/1.1 ") == 1);
  }
  CHECK(dut.healthy());
}

TEST_CASE("long polls never take every HTTP thread: past half of them, a wait answers at once",
          "[server]") {
  HttpOptions options;
  options.http_threads = 2;  // one may wait
  holding = true;
  const LiveService dut(options, succeedWhenLetGo);
  const Reply submitted = dut.request("POST", "/v1/plans", kJson, exampleBody());
  REQUIRE(submitted.status == 202);
  const std::string id = json::parse(submitted.body).at("id");
  std::atomic<bool> first_answered{false};
  Reply first;  // Catch2 asserts on this thread only
  std::thread waiter([&] {
    first = dut.request("GET", "/v1/plans/" + id + "?wait=20", "", "", 30.0);
    first_answered = true;
  });
  // Until the first waits (its request reached a thread): it has no answer.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Reply second = dut.request("GET", "/v1/plans/" + id + "?wait=20");
  const bool second_before_first = !first_answered;
  const bool healthy_meanwhile = dut.healthy();
  holding = false;
  waiter.join();
  CHECK(second.status == 200);
  CHECK(second_before_first);  // it did not wait for the job: the other thread stayed free
  CHECK(healthy_meanwhile);
  CHECK(first.status == 200);
  CHECK(json::parse(first.body).at("status") == "succeeded");
}

TEST_CASE("a client that waits for 100 Continue gets it before it sends the body", "[server]") {
  const LiveService dut;
  const OpenConnection connection(dut.port());
  connection.send("POST /v1/validate HTTP/1.1\r\nHost: x\r\n" + kJson +
                  "Expect: 100-continue\r\nConnection: close\r\nContent-Length: 2\r\n\r\n");
  CHECK(connection.receive(5.0, "\r\n\r\n").rfind("HTTP/1.1 100 Continue\r\n\r\n", 0) == 0);
  connection.send("{}");
  const std::string answer = connection.receive(10.0);
  CHECK_THAT(answer, Catch::Contains("HTTP/1.1 422"));
}

}  // namespace
}  // namespace reachgraph::server
