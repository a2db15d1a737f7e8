// Throughput and latency of reachgraph-server on the experiment-1 request
// under 1, 2, 4 and 8 concurrent clients (each posting with ?wait= and
// timing until the finished result), against planning the same request
// directly: the overhead of HTTP and the store.
//   build/bench/server_bench [examples_dir] [requests_per_client]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "api/request_reader.h"
#include "bench/bench_scenes.h"
#include "planning/plan_solver.h"
#include "server/http_service.h"
#include "server/job_store.h"
#include "server/plan_runner.h"
#include "server/service_metrics.h"
#include "server/worker_pool.h"

// Last: httplib.h includes <resolv.h>, whose macros break Eigen headers.
#include <httplib.h>

using namespace reachgraph;

namespace {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(p * values.size()))];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string examples = argc > 1 ? argv[1] : "examples";
  const int per_client = argc > 2 ? std::atoi(argv[2]) : 10;
  const std::string body = bench::readFile(examples + "/experiment1.json");

  // Planning alone, warm (the roadmap cache is per process, as in the server).
  api::ReadRequest read = api::parsePlanRequest(body);
  solvePlan(read.request, Termination());
  std::vector<double> direct;
  for (int i = 0; i < 10; ++i) {
    const auto started = std::chrono::steady_clock::now();
    solvePlan(read.request, Termination());
    direct.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  }
  const double direct_median = percentile(direct, 0.5);

  char db_template[] = "/tmp/reachgraph-bench-XXXXXX";
  const int fd = mkstemp(db_template);
  close(fd);
  server::JobStore store(db_template);
  server::ServiceMetrics metrics;
  const int workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  server::WorkerPool pool(store, server::runPlanJob, workers, 256);
  server::HttpOptions options;
  options.port = 0;
  server::HttpService service(store, pool, metrics, options);
  const int port = service.bind();
  std::thread listener([&] { service.serve(); });

  std::printf("reachgraph-server, experiment1, %d workers, %d requests per client; planning alone (warm): %.1f ms median\n",
              workers, per_client, 1e3 * direct_median);
  std::printf("%8s %10s %12s %12s %16s\n", "clients", "req/s", "median ms", "p99 ms", "overhead ms (med)");
  for (int clients : {1, 2, 4, 8}) {
    std::vector<std::vector<double>> latencies(clients);
    std::atomic<int> failures{0};
    const auto started = std::chrono::steady_clock::now();
    std::vector<std::thread> threads;
    for (int c = 0; c < clients; ++c) {
      threads.emplace_back([&, c] {
        httplib::Client client("127.0.0.1", port);
        client.set_read_timeout(120, 0);
        client.set_tcp_nodelay(true);
        for (int i = 0; i < per_client; ++i) {
          const auto sent = std::chrono::steady_clock::now();
          auto response = client.Post("/v1/plans?wait=60", body, "application/json");
          if (!response || response->status != 201) ++failures;
          latencies[c].push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count());
        }
      });
    }
    for (auto& thread : threads) thread.join();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::vector<double> all;
    for (const auto& list : latencies) all.insert(all.end(), list.begin(), list.end());
    std::printf("%8d %10.2f %12.1f %12.1f %16.1f%s\n", clients, all.size() / seconds, 1e3 * percentile(all, 0.5),
                1e3 * percentile(all, 0.99), 1e3 * (percentile(all, 0.5) - direct_median),
                failures ? "  (some requests failed)" : "");
  }
  service.stop();
  listener.join();
  pool.shutdown(1.0);
  std::remove(db_template);
  std::remove((std::string(db_template) + "-wal").c_str());
  std::remove((std::string(db_template) + "-shm").c_str());
  return 0;
}
