#include "server/plan_result_cache.h"

#include <string>

#include "server/plan_runner.h"
#include "tests/support/example_file.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace reachgraph::server {
namespace {

using nlohmann::json;

TEST_CASE("kept results are found by their whole request, and the least recently used go first") {
  PlanResultCache dut(3 * 10);  // three entries of 4 + 6 bytes
  dut.keep("req1", "result");
  dut.keep("req2", "result");
  dut.keep("req3", "result");
  CHECK(dut.find("req1") == std::optional<std::string>("result"));  // req1 is the newest now
  dut.keep("req4", "result");                                       // req2 goes
  CHECK_FALSE(dut.find("req2"));
  CHECK(dut.find("req1"));
  CHECK(dut.find("req3"));
  CHECK(dut.find("req4"));
  CHECK_FALSE(dut.find("req"));  // a prefix is another request
  const PlanResultCache::Stats stats = dut.stats();
  CHECK(stats.entries == 3);
  CHECK(stats.bytes == 30);
  CHECK(stats.hits == 4);
  CHECK(stats.misses == 2);
  dut.keep("a request far larger than the whole budget", "x");
  CHECK(dut.stats().entries == 3);
}

JobRecord jobOf(const std::string& body) {
  JobRecord job;
  job.id = "0123456789abcdef0123456789abcdef";
  job.request_json = body;
  job.request_digest = requestDigest(body);
  return job;
}

TEST_CASE("a request planned before gets its plan again at once, told as kept") {
  const std::string body = testing::exampleFile("inline_cell.json");
  ServerCaches caches;  // its own: what other tests planned is not in it
  const JobOutcome first = planJob(jobOf(body), nullptr, caches);
  REQUIRE(first.status == JobStatus::kSucceeded);
  // The same request with other spacing and key order is the same request.
  const std::string respaced = json::parse(body).dump(2);
  const JobOutcome again = planJob(jobOf(respaced), nullptr, caches);
  REQUIRE(again.status == JobStatus::kSucceeded);
  json planned = json::parse(first.result_json), kept = json::parse(again.result_json);
  CHECK_FALSE(planned.at("stats").contains("from_cache"));
  CHECK(kept.at("stats").at("from_cache") == true);
  kept.at("stats").erase("from_cache");
  CHECK(kept == planned);
  CHECK(caches.results.stats().hits == 1);

  // Another seed is another request: planned, not found.
  json reseeded = json::parse(body);
  reseeded["options"]["seed"] = reseeded["options"].value("seed", 0) + 1;
  const JobOutcome other = planJob(jobOf(reseeded.dump()), nullptr, caches);
  REQUIRE(other.status == JobStatus::kSucceeded);
  CHECK_FALSE(json::parse(other.result_json).at("stats").contains("from_cache"));
  CHECK(caches.results.stats().hits == 1);
}

}  // namespace
}  // namespace reachgraph::server
