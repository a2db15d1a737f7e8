// Where a plan's time goes once it must be executable, and how long the
// cell takes to run it: per scene, the whole planning time split into the
// task graph (Algorithm 1 and scheduling), segments (transport and retreat
// paths, disposal IK), timing and coordination; then the sequence's length
// in the cell, its steps (split ones apart) and the checker's verdict.
//   build/bench/execution_bench [examples_dir] [clutter_seeds]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "api/outcome_names.h"
#include "api/request_reader.h"
#include "planning/plan_solver.h"
#include "planning/robot/builtin_cells.h"
#include "planning/verify/plan_checker.h"

#include "bench/bench_scenes.h"

using namespace reachgraph;

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Row {
  std::string scene;
  bool solved = false, graph_solved = false, verified = false;
  std::string reason;
  double total = 0, segments = 0, timing = 0, coordination = 0, duration = 0, verify = 0;
  int steps = 0, split = 0, actions = 0, delayed = 0;
};

Row run(const std::string& scene, const PlanRequest& request) {
  Row row;
  row.scene = scene;
  const PlanResult result = solvePlan(request, Termination::after(request.options.time_limit_s));
  row.graph_solved = result.tasks.solved();
  row.solved = result.solved();
  row.reason = result.execution.reason == ExecutionFailure::kNone
                   ? ""
                   : api::reasonName(result.execution.reason);
  if (std::getenv("REACHGRAPH_BENCH_VERBOSE") && !result.execution.detail.empty())
    std::printf("  %s: %s\n", scene.c_str(), result.execution.detail.c_str());
  for (const TargetOutcome& target : result.tasks.targets)
    if (!target.solved)
      row.reason += request.objects[target.object].id + " " + api::reasonName(target.reason) + " ";
  row.total = result.total_time_s;
  row.segments = result.execution.stats.segments_s;
  row.timing = result.execution.stats.timing_s;
  row.coordination = result.execution.stats.coordination_s;
  row.duration = result.sequenceDuration();
  row.steps = static_cast<int>(result.execution.plan.steps.size());
  row.split = result.execution.stats.split_steps;
  for (const PlanStep& step : result.execution.plan.steps) {
    for (const auto& action : step.arms) {
      if (!action) continue;
      ++row.actions;
      if (action->startTime() > 0.0) ++row.delayed;
    }
  }
  if (row.solved) {
    const auto started = std::chrono::steady_clock::now();
    const PlanCheckReport report = checkPlan(request, result.execution.plan);
    row.verified = report.ok();
    row.verify = secondsSince(started);
    if (std::getenv("REACHGRAPH_BENCH_VERBOSE"))
      for (const PlanViolation& v : report.violations)
        std::printf("  violation: step %d %s t=%.3f %s: %s\n", v.step, v.robot.c_str(), v.t,
                    api::violationKindName(v.kind), v.message.c_str());
  }
  return row;
}

void print(const Row& r) {
  const double graph = r.total - r.segments - r.timing - r.coordination;
  auto share = [&](double part) { return r.total > 0 ? 100.0 * part / r.total : 0.0; };
  if (!r.graph_solved) {
    std::printf("%-22s  task graph unsolved: %s (%.3f s)\n", r.scene.c_str(), r.reason.c_str(),
                r.total);
    return;
  }
  std::printf(
      "%-22s %8.3f  %5.1f%% %6.1f%% %6.1f%% %6.1f%%  %8.2f %4d %4d %4d %5d  %-8s %7.3f %s\n",
      r.scene.c_str(), r.total, share(graph), share(r.segments), share(r.timing),
      share(r.coordination), r.duration, r.steps, r.split, r.actions, r.delayed,
      !r.solved    ? "-"
      : r.verified ? "ok"
                   : "FAILED",
      r.verify, r.solved ? "" : r.reason.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string examples = argc > 1 ? argv[1] : "examples";
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 10;
  std::printf("%-22s %8s  %6s %7s %7s %7s  %8s %4s %4s %4s %5s  %-8s %7s\n", "scene", "plan s",
              "graph", "segmnt", "timing", "coord", "cell s", "stps", "splt", "acts", "delay",
              "verify", "ver. s");
  for (const char* name :
       {"experiment1", "experiment2", "inline_cell", "panda_cell", "clutter25"}) {
    const api::ReadRequest read =
        api::parsePlanRequest(bench::readFile(examples + "/" + name + ".json"));
    print(run(name, read.request));
  }
  // 20 cylinders 10 cm apart or more over the middle of the table, two
  // targets either arm may take.
  std::vector<Row> clutter;
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    PlanRequest request;
    request.cell = builtinCell("dual_ur5");
    request.objects = bench::spacedClutter(20, rng, 0.35, 0.85, 0.35, 0.10);
    request.targets = {{"C0", std::nullopt}, {"C1", std::nullopt}};
    request.options.seed = static_cast<std::uint64_t>(seed);
    request.options.time_limit_s = 60;
    clutter.push_back(run("clutter20 seed " + std::to_string(seed), request));
    print(clutter.back());
  }
  std::vector<double> durations, shares;
  int solved = 0, verified = 0;
  for (const Row& r : clutter) {
    if (!r.solved) continue;
    ++solved;
    verified += r.verified;
    durations.push_back(r.duration);
    shares.push_back(100.0 * (r.segments + r.timing + r.coordination) / r.total);
  }
  std::sort(durations.begin(), durations.end());
  std::sort(shares.begin(), shares.end());
  if (solved > 0) {
    std::printf(
        "clutter20: %d of %d executable, %d verified; cell time median %.2f s; execution's share "
        "of "
        "planning median %.1f%%\n",
        solved, seeds, verified, durations[durations.size() / 2], shares[shares.size() / 2]);
  }
  std::printf(
      "(plan s: the whole solvePlan, cold roadmaps on the first scene; graph: Algorithm 1 and the\n"
      " scheduler; segmnt: transport and retreat paths; cell s: the sequence's length when run)\n");
  return 0;
}
