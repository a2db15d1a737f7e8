// reachgraph-server: the HTTP service over the job store and the workers.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <thread>

#include "planning/planning_caches.h"
#include "server/http_service.h"
#include "server/job_store.h"
#include "server/plan_runner.h"
#include "server/service_metrics.h"
#include "server/worker_pool.h"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

namespace {

// A flag's value from REACHGRAPH_<NAME> when the flag itself is absent.
template <class T>
void fromEnvironment(CLI::Option* option, const char* name) {
  option->envname(std::string("REACHGRAPH_") + name);
}

}  // namespace

// CLI11 throws while options are declared only when one is declared wrong:
// a bug of this file, not an input; what a run can throw is caught below.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  using namespace reachgraph::server;
  HttpOptions http;
  std::string db = "reachgraph.db";
  int workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::size_t queue_size = 64;
  double shutdown_grace_s = 10.0;
  long retention = 10000;

  CLI::App app{"reachgraph-server: the plan service of ../docs/api-v1.md"};
  fromEnvironment<int>(app.add_option("--port", http.port, "TCP port; 0 picks a free one"), "PORT");
  fromEnvironment<std::string>(app.add_option("--bind", http.bind, "address to listen on"), "BIND");
  fromEnvironment<std::string>(
      app.add_option("--db", db,
                     "job store: a SQLite file, or postgresql://user@host:port/dbname shared by "
                     "replicas"),
      "DB");
  WorkerOptions leases;
  fromEnvironment<std::string>(
      app.add_option("--replica-id", leases.owner,
                     "this replica's name in job leases (default: host, pid, random)"),
      "REPLICA_ID");
  double lease_s = 15.0;
  fromEnvironment<double>(app.add_option("--lease-seconds", lease_s,
                                         "how long a running job's lease holds unrenewed: a "
                                         "replica that dies costs its jobs this long")
                              ->check(CLI::Range(0.3, 3600.0)),
                          "LEASE_SECONDS");
  std::string roadmap_dir;
  fromEnvironment<std::string>(
      app.add_option("--roadmap-dir", roadmap_dir,
                     "where roadmaps are kept between runs (default: DB.roadmaps; off)"),
      "ROADMAP_DIR");
  fromEnvironment<int>(
      app.add_option("--workers", workers, "planning threads")->check(CLI::Range(1, 256)),
      "WORKERS");
  fromEnvironment<std::size_t>(app.add_option("--queue-size", queue_size, "jobs waiting before 429")
                                   ->check(CLI::Range(1, 100000)),
                               "QUEUE_SIZE");
  fromEnvironment<std::string>(
      app.add_option("--api-key", http.api_key, "require Authorization: Bearer KEY"), "API_KEY");
  fromEnvironment<std::size_t>(
      app.add_option("--max-body-bytes", http.max_body_bytes, "request body limit"),
      "MAX_BODY_BYTES");
  fromEnvironment<int>(app.add_option("--http-threads", http.http_threads, "HTTP threads")
                           ->check(CLI::Range(1, 256)),
                       "HTTP_THREADS");
  fromEnvironment<int>(app.add_option("--max-connections", http.max_connections,
                                      "connections held while their requests arrive; more get 503")
                           ->check(CLI::Range(1, 900)),
                       "MAX_CONNECTIONS");
  fromEnvironment<int>(app.add_option("--header-timeout", http.header_timeout_s,
                                      "seconds a client has to send a request's header (then 408)")
                           ->check(CLI::Range(1, 3600)),
                       "HEADER_TIMEOUT");
  fromEnvironment<int>(
      app.add_option("--request-timeout", http.request_timeout_s,
                     "seconds a client has to send a whole request, and to read its answer")
          ->check(CLI::Range(1, 3600)),
      "REQUEST_TIMEOUT");
  fromEnvironment<double>(
      app.add_option("--shutdown-grace", shutdown_grace_s, "seconds running jobs get at SIGTERM"),
      "SHUTDOWN_GRACE");
  fromEnvironment<long>(app.add_option("--retention", retention, "finished jobs kept"),
                        "RETENTION");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }

  // Signals go to one thread, which shuts down in order.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  // Replicas on one database keep their roadmaps where they run.
  if (roadmap_dir.empty() && db != ":memory:")
    roadmap_dir = isPostgresUrl(db) ? "reachgraph.roadmaps" : db + ".roadmaps";
  // What planning keeps between requests, for the server's life.
  reachgraph::server::ServerCaches caches;
  if (roadmap_dir != "off") caches.planning.roadmaps.setDirectory(roadmap_dir);
  try {
    const std::unique_ptr<JobStore> opened = openJobStore(db);
    JobStore& store = *opened;
    store.purgeFinished(retention);
    const std::vector<std::string> recovered = store.recover(leases.max_attempts);
    ServiceMetrics metrics;
    std::atomic<long> finished_jobs{0};
    // Each job's log lines carry its id, seed and request digest: enough to
    // reproduce a failure with `reachgraph plan --seed`.
    const JobRunner runner = [&metrics, &store, &finished_jobs, &caches, retention](
                                 const JobRecord& job, const std::atomic<bool>* cancel) {
      // The retention limit holds while running, not only at start.
      if (++finished_jobs % 100 == 0) store.purgeFinished(retention);
      spdlog::info("job {} started: seed={} digest={} attempt={}", job.id, job.seed,
                   job.request_digest, job.attempts);
      const auto started = std::chrono::steady_clock::now();
      JobOutcome outcome;
      try {
        outcome = planJob(job, cancel, caches);
      } catch (const std::exception& error) {
        spdlog::error("job {} failed: seed={} digest={}: {}", job.id, job.seed, job.request_digest,
                      error.what());
        throw;
      }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      metrics.observePlanning(seconds);
      spdlog::info("job {} {}: seed={} digest={} {:.3f} s", job.id, jobStatusName(outcome.status),
                   job.seed, job.request_digest, seconds);
      return outcome;
    };
    leases.lease = std::chrono::milliseconds(static_cast<long>(lease_s * 1000));
    // Whether a result went in, or was fenced off because another replica
    // took the job over after this one's lease lapsed.
    leases.on_result = [](const JobRecord& job, JobStatus status, bool stored) {
      if (stored)
        spdlog::info("job {} {} stored: lease token {}", job.id, jobStatusName(status),
                     job.lease_token);
      else
        spdlog::warn("job {} outcome dropped: lease token {} no longer holds it", job.id,
                     job.lease_token);
    };
    WorkerPool pool(store, runner, workers, queue_size, leases);
    HttpService service(store, pool, metrics, http, caches);
    const int port = service.bind();
    spdlog::info("reachgraph-server: roadmaps kept in {}", roadmap_dir);
    spdlog::info(
        "reachgraph-server: db={} replica={} workers={} queue_size={} http_threads={} "
        "max_body_bytes={} api_key={} queued_jobs={}",
        redactedDatabase(db), pool.owner(), workers, queue_size, http.http_threads,
        http.max_body_bytes, http.api_key.empty() ? "off" : "on", recovered.size());
    std::cout << "listening on http://" << http.bind << ":" << port << std::endl;
    std::thread stopper([&] {
      int signal = 0;
      sigwait(&signals, &signal);
      spdlog::info("signal {}: draining (grace {} s)", signal, shutdown_grace_s);
      service.stop();
      pool.shutdown(shutdown_grace_s);
    });
    service.serve();
    stopper.join();
    spdlog::info("stopped; unfinished jobs stay queued in {}", redactedDatabase(db));
  } catch (const std::exception& error) {
    std::cerr << "reachgraph-server: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
