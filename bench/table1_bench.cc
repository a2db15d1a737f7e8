// The stats of `reachgraph plan` on the paper-like examples, per arm,
// beside the paper's Table I (paths computed, total time, time per path).
//   build/bench/table1_bench [examples_dir]      (or bench/table1.sh)
#include <cstdio>
#include <string>

#include "api/request_reader.h"
#include "planning/plan_solver.h"

#include "bench/bench_scenes.h"

using namespace reachgraph;

namespace {

struct PaperRow {
  const char* experiment;
  int paths[2];
  double total_s[2];
};

// Table I, 2.3 GHz Core i7, RRT-Connect in Kautham.
constexpr PaperRow kPaper[] = {{"experiment1", {29, 18}, {2.785142, 3.407077}},
                               {"experiment2", {17, 16}, {3.742668, 2.028555}}};

}  // namespace

int main(int argc, char** argv) {
  const std::string examples = argc > 1 ? argv[1] : "examples";
  std::printf("%-12s %-12s %-4s %7s %10s %12s   %-28s %s\n", "scene", "planner", "arm", "paths",
              "total s", "s per path", "paper: paths, total s, s/path", "plan");
  for (const PaperRow& paper : kPaper) {
    for (PlannerKind kind : {PlannerKind::kMinRemoval, PlannerKind::kRrtConnect}) {
      api::ReadRequest read =
          api::parsePlanRequest(bench::readFile(examples + "/" + paper.experiment + ".json"));
      read.request.options.planner = kind;
      const PlanResult result =
          solvePlan(read.request, Termination::after(read.request.options.time_limit_s));
      for (int r = 0; r < 2; ++r) {
        const int paths = result.tasks.paths[r];
        const double total = result.tasks.planning_time_s[r];
        char plan[96];
        std::snprintf(plan, sizeof plan, "%s, %zu steps, %.3f s in all",
                      result.solved() ? "solved" : "UNSOLVED", result.sequence.steps.size(),
                      result.total_time_s);
        std::printf("%-12s %-12s %-4s %7d %10.4f %12.5f   %4d, %8.3f, %8.3f        %s\n",
                    paper.experiment, result.planner.c_str(),
                    read.request.cell->robots[r].name.c_str(), paths, total,
                    paths > 0 ? total / paths : 0.0, paper.paths[r], paper.total_s[r],
                    paper.total_s[r] / paper.paths[r], r == 0 ? plan : "");
      }
    }
  }
  std::printf(
      "(min_removal's first question per arm includes building its roadmap, cold, once per "
      "process)\n");
  return 0;
}
