#pragma once

// What HttpService holds, shared by the files that implement it: the
// server's set-up (http_service.cc) and the plan routes (plan_routes.cc).

#include <algorithm>
#include <atomic>
#include <mutex>
#include <string>

#include "api/request_reader.h"
#include "server/http_service.h"
#include "server/job_store.h"
#include "server/service_metrics.h"
#include "server/worker_pool.h"

// Last: httplib.h includes <resolv.h>, whose macros break Eigen headers.
#include "server/gathering_http_server.h"
#include "server/route_table.h"

namespace reachgraph::server {

// A thread that reads requests for every client never waits for the mesh
// importer: when its children are all busy the request is answered 503.
inline api::ReadOptions readOptionsForHttp() {
  api::ReadOptions options;
  options.mesh.slot_wait_seconds = 0.0;
  return options;
}

constexpr std::size_t kMaxHeaderFields = 100;
constexpr std::size_t kMaxHeaderBytes = 64 * 1024;

struct HttpService::Impl {
  JobStore& store;
  WorkerPool& pool;
  ServiceMetrics& metrics;
  HttpOptions options;
  GatheringHttpServer http;
  std::atomic<bool> draining{false};
  // HTTP threads in a ?wait= now: at most half of them, so that long polls
  // can never take every thread; a wait past that answers at once.
  std::atomic<int> waiting{0};
  void waitFor(const std::string& id, double wait) {
    if (wait <= 0) return;
    if (waiting.fetch_add(1) < std::max(1, options.http_threads / 2)) pool.waitFor(id, wait);
    --waiting;
  }

  Impl(JobStore& s, WorkerPool& p, ServiceMetrics& m, HttpOptions o, const ServerCaches& c)
      : store(s), pool(p), metrics(m), options(std::move(o)), caches(c) {}
  const ServerCaches& caches;

  // The server's limits and handlers, then every route.
  void routes();
  // What every request must pass before its route: framing, size, auth.
  void guardRequests();
  // /v1/plans and what hangs off a job.
  void addPlanRoutes(RouteTable& table);
  // Validation, cells, the API document, health and metrics.
  void addServiceRoutes(RouteTable& table);
  std::string metricsText() const;
  void submit(const httplib::Request& request, httplib::Response& response);
  void getJob(const httplib::Request& request, httplib::Response& response);
  // The job the path's id names, or nullopt with the 404 already answered.
  std::optional<JobRecord> storedJob(const httplib::Request& request,
                                     httplib::Response& response) const;
};

}  // namespace reachgraph::server
