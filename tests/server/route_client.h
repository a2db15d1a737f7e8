#pragma once

// httplib's client and the checks the route tests share: what a route
// answered, problem documents, and jobs made through the routes or put in
// the store alone. Include it last: it brings in httplib.h, whose
// <resolv.h> macros break Eigen headers.

#include <regex>
#include <set>
#include <string>
#include <vector>

#include "server/job_store.h"
#include "tests/server/test_server.h"
#include "tests/support/example_file.h"

#include <catch2/catch.hpp>
#include <httplib.h>
#include <nlohmann/json.hpp>

namespace reachgraph::server::routes {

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
inline json checkProblem(const Answer& answer, int status, const std::string& type) {
  INFO(answer.body);
  REQUIRE(answer.status == status);
  CHECK(answer.type == "application/problem+json");
  const json problem = answer.document();
  CHECK(problem.at("status") == status);
  CHECK(problem.at("type") == "urn:reachgraph:problem:" + type);
  return problem;
}

// The problem's detail mentions `word` (a 400 names its query parameter).
inline void checkDetailNames(const json& problem, const std::string& word) {
  CHECK_THAT(problem.at("detail").get<std::string>(), Catch::Contains(word));
}

// The JSON pointers a 422 names.
inline std::set<std::string> pointersOf(const json& problem) {
  std::set<std::string> pointers;
  for (const json& error : problem.at("errors")) pointers.insert(error.at("pointer"));
  return pointers;
}

inline std::string exampleBody() {
  return testing::exampleFile("experiment1.json");
}

// Another request (another seed): planned apart from the example.
inline std::string otherBody() {
  json body = json::parse(exampleBody());
  body["options"]["seed"] = 2;
  return body.dump();
}

inline const std::regex kJobId("[0-9a-f]{32}");

// Submits the example and waits for it: the id of a succeeded job.
inline std::string finishedJob(Client& client, const std::string& body = exampleBody()) {
  const Answer answer = client.post("/v1/plans?wait=60", body);
  INFO(answer.body);
  REQUIRE(answer.status == 201);
  const json job = answer.document();
  REQUIRE(job.at("status") == "succeeded");
  return job.at("id");
}

// A job in the store that no worker will run: it stays queued, no result.
// The server's workers take no job after it.
inline std::string queuedJob(TestServer& dut) {
  dut.pool().holdClaims(true);
  return dut.store().insert(exampleBody(), "digest", 1, "");
}

// The ids of a list page, in its order.
inline std::vector<std::string> idsOf(const json& page) {
  std::vector<std::string> ids;
  for (const json& job : page.at("jobs")) ids.push_back(job.at("id"));
  return ids;
}

}  // namespace reachgraph::server::routes
