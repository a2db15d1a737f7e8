// Dependability across the planner's own seed: each example, and the 80-
// cylinder tables of clutter_bench, planned again at other values of
// `options.seed` (the request's own + 1000·k). Sampling, and with it which
// grazes the plan checker sends back and which arm conflicts the
// executable stage meets, change with the seed; the scene does not, so a
// table solved at one seed and not at another shows a plan that hangs on
// luck. Prints, per scene, how many seeds end solved, the rounds (the
// checker's and the executable stage's) and the seconds, then totals.
//   build/bench/seed_bench [examples_dir] [seeds] [tables per cell]
// (defaults: examples, 8 seeds, 4 tables per cell).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "api/outcome_names.h"
#include "api/request_reader.h"
#include "planning/plan_solver.h"

#include "bench/bench_scenes.h"
#include "bench/clutter_tables.h"
#include <nlohmann/json.hpp>

using namespace reachgraph;

namespace {

struct Scene {
  std::string name;
  nlohmann::json request;
};

std::vector<Scene> scenes(const std::string& examples, int tables_per_cell) {
  std::vector<Scene> out;
  for (const char* name : {"experiment1", "experiment2", "inline_cell", "clutter25", "tray"})
    out.push_back({name, nlohmann::json::parse(bench::readFile(examples + "/" + name + ".json"))});
  // clutter_bench's tables of 80.
  for (const bench::ClutterCell& setup : bench::kClutterCells) {
    const nlohmann::json base =
        nlohmann::json::parse(bench::readFile(examples + "/" + setup.example + ".json"));
    for (int seed = 0; seed < tables_per_cell; ++seed) {
      const auto table = bench::randomTable(base, 80, bench::clutterTableSeed(80, seed),
                                            setup.x_min, setup.x_max, setup.y_half);
      if (!table) continue;
      out.push_back({std::string(setup.name) + "_80_" + std::to_string(seed),
                     bench::tableJson(base, *table)});
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string examples = argc > 1 ? argv[1] : "examples";
  const int seeds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 8;
  const int tables_per_cell = argc > 3 ? std::max(0, std::atoi(argv[3])) : 4;
  std::printf("%-14s %7s %7s %8s %8s  %s\n", "scene", "solved", "seeds", "rounds", "s max",
              "unsolved at seed + (reason of the first target)");
  int scenes_steady = 0, scenes_total = 0, plans_solved = 0, plans_total = 0;
  for (const Scene& scene : scenes(examples, tables_per_cell)) {
    int solved_here = 0, max_rounds = 0;
    double max_seconds = 0.0;
    std::string misses;
    std::vector<std::string> reasons;
    // A scene whose own seed does not solve it counts as steady when no
    // seed does: what is measured is whether the answer hangs on the seed.
    const std::uint64_t own =
        scene.request.value("options", nlohmann::json::object()).value("seed", std::uint64_t{0});
    for (int k = 0; k < seeds; ++k) {
      nlohmann::json request = scene.request;
      request["options"]["seed"] = own + 1000 * static_cast<std::uint64_t>(k);
      const PlanRequest read = api::parsePlanRequest(request.dump()).request;
      const PlanResult result = solvePlan(read, Termination::after(900));
      max_rounds = std::max(max_rounds, result.rounds);
      max_seconds = std::max(max_seconds, result.total_time_s);
      if (result.solved()) {
        ++solved_here;
        continue;
      }
      std::string reason = "?";
      for (const TargetOutcome& target : result.tasks.targets)
        if (!target.solved) {
          reason = api::reasonName(target.reason);
          break;
        }
      misses += " " + std::to_string(1000 * k) + " (" + reason + ")";
      reasons.push_back(reason);
    }
    ++scenes_total;
    plans_total += seeds;
    plans_solved += solved_here;
    if (solved_here == 0 || solved_here == seeds) ++scenes_steady;
    if (solved_here == 0 && std::all_of(reasons.begin(), reasons.end(),
                                        [&](const std::string& r) { return r == reasons.front(); }))
      misses = " every seed: " + reasons.front();
    std::printf("%-14s %7d %7d %8d %8.2f %s\n", scene.name.c_str(), solved_here, seeds, max_rounds,
                max_seconds, misses.c_str());
    std::fflush(stdout);
  }
  std::printf(
      "\n%d scenes, %d plans: %d solved; %d of %d scenes give the same answer at every seed\n",
      scenes_total, plans_total, plans_solved, scenes_steady, scenes_total);
  return 0;
}
