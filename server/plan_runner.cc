#include "server/plan_runner.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <thread>

#include "api/json_text.h"
#include "api/problem.h"
#include "api/request_error.h"
#include "api/request_reader.h"
#include "api/result_writer.h"
#include "api/strict_json.h"
#include "planning/detail/fnv1a.h"
#include "planning/plan_solver.h"

namespace reachgraph::server {

std::string requestDigest(const std::string& body) {
  detail::Fnv1a hash;
  hash.add(body);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash.value()));
  return hex;
}

namespace {

// The plans this process is solving now. A plan asks its two arms'
// questions at once only when it starts with a core to spare: with every
// core planning already, the helper thread only adds switches (experiment1
// with 2 workers on 2 cores: 8-12% fewer plans a second with it always on).
std::atomic<int> plans_running{0};

class PlanRunning {
 public:
  PlanRunning() : others_(plans_running.fetch_add(1)) {}
  ~PlanRunning() { plans_running.fetch_sub(1); }
  PlanRunning(const PlanRunning&) = delete;
  PlanRunning& operator=(const PlanRunning&) = delete;
  bool coreToSpare() const {
    return others_ + 1 < static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }

 private:
  int others_;
};

}  // namespace

JobOutcome runPlanJob(const JobRecord& job, const std::atomic<bool>* cancel) {
  return planJob(job, cancel, ServerCaches::process());
}

JobOutcome planJob(const JobRecord& job, const std::atomic<bool>* cancel, ServerCaches& caches) {
  // Requests were validated when accepted; a stored request that no longer
  // reads (a newer server with stricter rules) fails as invalid. A worker
  // waits for the mesh importer (MeshLimits' default wait); busy past that
  // is the machine's fault, not the request's.
  auto refused = [](const api::RequestError& error) {
    nlohmann::json problem = api::problemDocument(error);
    problem["status"] = error.kind() == api::RequestError::Kind::kBusy ? 503 : 422;
    return JobOutcome{JobStatus::kFailed, "", api::jsonText(problem)};
  };
  nlohmann::json body;
  try {
    body = api::parseStrictJson(job.request_json);
  } catch (const api::JsonSyntaxError& error) {
    return refused(api::RequestError(api::RequestError::Kind::kSyntax, error.what()));
  }
  // The same request planned before: the same plan, told as kept, before
  // the request is read again (an inline cell's robots, its meshes).
  const std::string canonical = body.dump();
  PlanResultCache& kept_results = caches.results;
  if (const auto kept = kept_results.find(canonical)) {
    nlohmann::json result = nlohmann::json::parse(*kept);
    result["stats"]["from_cache"] = true;
    return {JobStatus::kSucceeded, api::jsonText(result), ""};
  }
  api::ReadRequest read;
  try {
    read = api::readPlanRequest(body);
  } catch (const api::RequestError& error) {
    return refused(error);
  }
  const Termination termination =
      Termination::after(read.request.options.time_limit_s).withCancelFlag(cancel);
  const PlanRunning running;
  read.request.options.concurrent_arms = running.coreToSpare();
  const PlanResult result = solvePlan(read.request, termination, caches.planning);
  if (result.timed_out && !termination.cancelled()) {
    const nlohmann::json problem = api::problemDocument(
        "time-limit", "The time limit ran out", 500,
        "planning stopped after " + std::to_string(read.request.options.time_limit_s) +
            " s; seed " + std::to_string(read.request.options.seed) + ", request digest " +
            job.request_digest);
    return {JobStatus::kFailed, "", api::jsonText(problem)};
  }
  std::string text = api::jsonText(api::resultJson(read.request, result));
  // A plan cut short by a cancel or the clock is not the request's plan.
  if (!termination.cancelled() && !result.timed_out) kept_results.keep(canonical, text);
  return {JobStatus::kSucceeded, std::move(text), ""};
}

}  // namespace reachgraph::server
