// Where a warm plan's time goes, then throughput and latency of
// reachgraph-server.
// First, per scene (the examples, and random clutter of 20, 40 and 80
// cylinders), a warm plan split into its stages: parsing and validation,
// then solvePlan's own stages (StageTimes), writing the result, and what
// HTTP, the store and the worker add (a POST ?wait= timed to its answer,
// less the rest); with the motion queries' count and mean time.
// Then the experiment-1 request under 1, 2, 4 and 8 concurrent clients
// (each posting with ?wait= and timing until the finished result), against
// planning the same request directly.
//   build/bench/server_bench [examples_dir] [requests_per_client] [stages|throughput]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "api/json_text.h"
#include "api/request_reader.h"
#include "api/result_writer.h"
#include "planning/plan_solver.h"
#include "server/http_service.h"
#include "server/plan_runner.h"
#include "server/service_metrics.h"
#include "server/sqlite_job_store.h"
#include "server/worker_pool.h"

#include "bench/bench_scenes.h"
#include "bench/clutter_tables.h"

// Last: httplib.h includes <resolv.h>, whose macros break Eigen headers.
#include <httplib.h>

using namespace reachgraph;

namespace {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(p * values.size()))];
}

double median(std::vector<double> values) {
  return percentile(std::move(values), 0.5);
}

// The request with another seed: another request (a plan of its own, never
// one the service kept), as alike in cost as the same table can be.
std::string withSeed(const std::string& body, std::uint64_t seed) {
  nlohmann::json request = nlohmann::json::parse(body);
  request["options"]["seed"] = seed;
  return request.dump();
}

// Posts with ?wait=60; the seconds to the answer, and the plan's own time
// from its result (negative when it failed). A 202 (the server lets at most
// half its HTTP threads wait) is followed, as a client would, by GETs with
// ?wait=60 until the job is finished.
std::pair<double, double> postAndWait(httplib::Client& client, const std::string& body) {
  const auto sent = std::chrono::steady_clock::now();
  auto response = client.Post("/v1/plans?wait=60", body, "application/json");
  for (int polls = 0; response && response->status == 202 && polls < 6000; ++polls) {
    // A wait the server could not hold comes back at once: a short pause,
    // not a busy loop, before asking again.
    if (polls > 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const std::string id = nlohmann::json::parse(response->body).at("id").get<std::string>();
    response = client.Get("/v1/plans/" + id + "?wait=60");
    if (response && response->status == 200) {
      const std::string status =
          nlohmann::json::parse(response->body).at("status").get<std::string>();
      if (status == "queued" || status == "running") response->status = 202;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  if (!response || (response->status != 201 && response->status != 200)) return {seconds, -1.0};
  const nlohmann::json job = nlohmann::json::parse(response->body);
  if (!job.contains("result")) return {seconds, -1.0};
  return {seconds, job.at("result").at("stats").at("total_time_s").get<double>()};
}

template <class F>
double medianSeconds(int runs, F&& run) {
  std::vector<double> times;
  for (int i = 0; i < runs; ++i) {
    const auto started = std::chrono::steady_clock::now();
    run();
    times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  }
  return median(times);
}

// The scenes of the stage table: the examples, then clutter tables.
std::vector<std::pair<std::string, std::string>> stageScenes(const std::string& examples) {
  std::vector<std::pair<std::string, std::string>> scenes;
  for (const char* name : {"experiment1", "experiment2", "inline_cell", "clutter25"})
    scenes.emplace_back(name, bench::readFile(examples + "/" + name + ".json"));
  const bench::ClutterCell& cell = bench::kClutterCells[0];  // dual_ur5, from clutter25
  const nlohmann::json base =
      nlohmann::json::parse(bench::readFile(examples + "/" + cell.example + ".json"));
  for (int size : {20, 40, 80}) {
    for (std::uint64_t seed = 1000 * size;; ++seed) {  // the first seed that has two targets
      const auto table = bench::randomTable(base, size, seed, cell.x_min, cell.x_max, cell.y_half);
      if (!table) continue;
      scenes.emplace_back("clutter" + std::to_string(size), bench::tableJson(base, *table).dump());
      break;
    }
  }
  return scenes;
}

void stageTable(const std::string& examples, int port) {
  std::printf(
      "Where a warm plan's time goes (ms; medians of 3 runs after one to warm). http: a POST "
      "?wait=60\n"
      "of the request with a new seed, to its answer, less its plan's own time, parsing and "
      "writing (the\n"
      "store, the worker, parsing again there); total: that POST; again: the same request posted "
      "again:\n");
  std::printf(
      "%-12s %6s %6s %6s %6s %7s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %7s "
      "%6s | %5s %6s %6s\n",
      "scene", "parse", "setup", "goals", "sweep", "search", "grow", "dense", "a+lift", "q-oth",
      "graph", "sched", "segm", "timing", "coord", "check", "arm2", "ahead", "other", "write",
      "http", "total", "again", "qrys", "q med", "q p90");
  for (const auto& [name, body] : stageScenes(examples)) {
    const api::ReadRequest read = api::parsePlanRequest(body);
    const double parse = medianSeconds(3, [&] { api::parsePlanRequest(body); });
    PlanResult result = solvePlan(read.request, Termination());  // warms the roadmaps and caches
    std::vector<PlanResult> warm;
    for (int i = 0; i < 3; ++i) warm.push_back(solvePlan(read.request, Termination()));
    std::sort(warm.begin(), warm.end(), [](const PlanResult& a, const PlanResult& b) {
      return a.total_time_s < b.total_time_s;
    });
    result = warm[1];
    const double write =
        medianSeconds(3, [&] { api::jsonText(api::resultJson(read.request, result)); });
    std::vector<double> over_http, added, again;
    httplib::Client client("127.0.0.1", port);
    client.set_read_timeout(120, 0);
    const std::uint64_t seed = read.request.options.seed;
    for (std::uint64_t i = 1; i <= 3; ++i) {
      const std::string reseeded = withSeed(body, seed + 1000 * i);
      const auto [seconds, planning] = postAndWait(client, reseeded);
      if (planning < 0.0) std::printf("  (%s: the POST failed)\n", name.c_str());
      over_http.push_back(seconds);
      added.push_back(seconds - planning - parse - write);
      again.push_back(postAndWait(client, reseeded).first);
    }
    double staged = 0.0;
    for (double seconds : result.stages.seconds) staged += seconds;
    const double http = median(added);
    const std::vector<double>& query_times = result.tasks.query_time_s;
    const int queries = static_cast<int>(query_times.size());
    const auto ms = [](double seconds) { return 1e3 * seconds; };
    std::printf("%-12s %6.1f", name.c_str(), ms(parse));
    for (Stage stage :
         {Stage::kSetup, Stage::kGraspGoals, Stage::kLabelSweep, Stage::kLabelSearch,
          Stage::kGrowAndBridge, Stage::kDenseRecheck, Stage::kApproachLift, Stage::kQuestionOther,
          Stage::kTaskGraph, Stage::kSchedule, Stage::kSegments, Stage::kTiming,
          Stage::kCoordination, Stage::kCheck, Stage::kSecondArm, Stage::kWorkAhead})
      std::printf(" %*.1f", stage == Stage::kLabelSearch ? 7 : 6, ms(result.stages[stage]));
    std::printf(" %6.1f %6.1f %6.1f %7.1f %6.1f | %5d %6.2f %6.2f%s\n",
                ms(result.total_time_s - staged), ms(write), ms(http), ms(median(over_http)),
                ms(median(again)), queries, queries ? ms(median(query_times)) : 0.0,
                queries ? ms(percentile(query_times, 0.9)) : 0.0,
                result.solved() ? "" : "  (unsolved)");
    std::fflush(stdout);
  }
  std::printf(
      "(sweep: collision checks that label roadmap edges and vertices; search: the label search "
      "outside\n"
      " them; grow: roadmap growth and RRT-Connect bridges; dense: the path's dense recheck, "
      "shortcut and\n"
      " clearance proof; a+lift: approach and lift lines; q-oth: the rest of a motion question "
      "(its graph\n"
      " built and linked, labels derived, a first question's roadmap); graph: Algorithm 1 outside "
      "the motion\n"
      " queries; arm2: waiting for the second arm's questions, asked beside the first arm's on a "
      "thread\n"
      " of their own; ahead: work for questions to come, done in that wait; other: solvePlan "
      "outside\n"
      " every stage)\n\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string examples = argc > 1 ? argv[1] : "examples";
  const int per_client = argc > 2 ? std::atoi(argv[2]) : 10;
  const std::string only = argc > 3 ? argv[3] : "";
  const std::string body = bench::readFile(examples + "/experiment1.json");

  // Planning alone, warm (the roadmap cache is per process, as in the server).
  api::ReadRequest read = api::parsePlanRequest(body);
  solvePlan(read.request, Termination());
  std::vector<double> direct;
  for (int i = 0; i < 10; ++i) {
    const auto started = std::chrono::steady_clock::now();
    solvePlan(read.request, Termination());
    direct.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  }
  const double direct_median = percentile(direct, 0.5);

  char db_template[] = "/tmp/reachgraph-bench-XXXXXX";
  const int fd = mkstemp(db_template);
  close(fd);
  server::SqliteJobStore store(db_template);
  server::ServiceMetrics metrics;
  const int workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  server::WorkerPool pool(store, server::runPlanJob, workers, 256);
  server::HttpOptions options;
  options.port = 0;
  server::HttpService service(store, pool, metrics, options);
  const int port = service.bind();
  std::thread listener([&] { service.serve(); });

  if (only != "throughput") stageTable(examples, port);
  if (only == "stages") {
    service.stop();
    listener.join();
    pool.shutdown(1.0);
    for (const char* suffix : {"", "-wal", "-shm"})
      std::remove((std::string(db_template) + suffix).c_str());
    return 0;
  }
  std::printf(
      "reachgraph-server, experiment1, %d workers, %d requests per client; planning alone (warm): "
      "%.1f ms median\n",
      workers, per_client, 1e3 * direct_median);
  std::printf(
      "(each request with a seed of its own: planned, not the kept result of an earlier one)\n");
  std::printf("%8s %10s %12s %12s %16s\n", "clients", "plans/s", "median ms", "p99 ms",
              "overhead ms (med)");
  std::atomic<std::uint64_t> next_seed{100000};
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
          const auto [seconds, planning] = postAndWait(client, withSeed(body, next_seed++));
          if (planning < 0.0) ++failures;
          latencies[c].push_back(seconds);
        }
      });
    }
    for (auto& thread : threads) thread.join();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::vector<double> all;
    for (const auto& list : latencies) all.insert(all.end(), list.begin(), list.end());
    std::printf("%8d %10.2f %12.1f %12.1f %16.1f%s\n", clients, all.size() / seconds,
                1e3 * percentile(all, 0.5), 1e3 * percentile(all, 0.99),
                1e3 * (percentile(all, 0.5) - direct_median),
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
