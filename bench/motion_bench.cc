// Both motion planners on the example scenes and on clutter of 10-80
// cylinders: per-path time, validity checks, |SO|, roadmap build, against
// the paper's Table I. Prints a table; run from a Release build:
//   build/bench/motion_bench [examples_dir [--clutter-seeds 100,300,...] [scene ...]]
// With scene names (experiment1, two-ways, clutter80, ...) only those run.
// Clutter of n cylinders is drawn with seed base + n, base 100 unless
// --clutter-seeds names others: each base makes its own scenes (labelled
// clutter80/s300), and the tally at the end covers them all.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "api/outcome_names.h"
#include "api/request_reader.h"
#include "planning/motion/min_removal_planner.h"
#include "planning/motion/path_checks.h"
#include "planning/motion/rrt_connect_planner.h"
#include "planning/robot/builtin_cells.h"
#include "planning/scene/grasps.h"

#include "bench/bench_scenes.h"

using namespace reachgraph;

namespace {

struct Row {
  std::vector<double> ms;
  std::vector<long> checks;
  std::vector<int> so;
  int missed = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double p95(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * v.size()))];
}

void printRow(const std::string& scene, const char* planner, const Row& row, double build_ms,
              double warm_ms) {
  long checks = 0;
  for (long c : row.checks) checks += c;
  double so = 0;
  for (int s : row.so) so += s;
  std::printf("%-15s %-12s %5zu %8.2f %8.2f %8.2f %9.0f %6.2f %6d %9.1f\n", scene.c_str(), planner,
              row.ms.size(), median(row.ms), p95(row.ms), warm_ms,
              row.checks.empty() ? 0.0 : double(checks) / row.checks.size(),
              row.so.empty() ? 0.0 : so / row.so.size(), row.missed, build_ms);
}

// What a found path really passes through, checked the same way for both
// planners and four times as finely as the search; -1 when the path is not
// valid at this resolution.
int recheckedObstacles(const CollisionWorld& world, const Cell& cell, const MotionRequest& query,
                       const MotionResult& result) {
  constexpr double kRecheck = 0.005;
  const std::optional<ObjectSet> touched = recheckMotion(world, cell, query, result, kRecheck);
  return touched ? touched->size() : -1;
}

// Every movable object of the scene grasped by each arm from home — the
// queries Algorithm 1 asks first — by both planners on the same queries.
struct Tally {
  int compared = 0, larger = 0, smaller = 0;
  int larger_rechecked = 0;           // larger when both paths are checked at 0.005 rad
  int invalid_rechecked[2] = {0, 0};  // paths of each planner a 0.005 rad check rejects
};

void runScene(const std::string& name, const PlanRequest& request, Tally* tally) {
  const Cell& cell = *request.cell;
  const CollisionWorld world(cell, request.objects);
  MinRemovalPlanner min_removal(cell, world);
  RrtConnectPlanner rrt_connect(cell, world);
  double build_ms = 0;
  for (int r = 0; r < 2; ++r) {
    bool built = false;
    const auto started = std::chrono::steady_clock::now();
    const auto map = min_removal.roadmap(r, &built);
    if (built) {
      build_ms +=
          1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      std::printf("  (cold roadmap %s: %d vertices, %d edges, %.2f MiB)\n",
                  cell.robots[r].name.c_str(), map->vertexCount(), map->edgeCount(),
                  map->memoryBytes() / 1048576.0);
    }
  }
  Row fast, baseline;
  std::vector<MotionRequest> queries;
  for (std::size_t o = 0; o < request.objects.size(); ++o) {
    if (!request.objects[o].movable) continue;
    for (int r = 0; r < 2; ++r) {
      MotionRequest query;
      query.robot = r;
      query.start = cell.robots[r].home;
      query.object = static_cast<int>(o);
      query.grasps = graspsOf(request.objects[o]);
      query.seed = 1;
      queries.push_back(query);
    }
  }
  for (const MotionRequest& query : queries) {
    const MotionResult a = min_removal.plan(query, Termination::after(30));
    const MotionResult b = rrt_connect.plan(query, Termination::after(30));
    for (auto [result, row] : {std::pair<const MotionResult*, Row*>{&a, &fast}, {&b, &baseline}}) {
      if (result->status != MotionStatus::kFound) {
        ++row->missed;
        if (std::getenv("REACHGRAPH_BENCH_VERBOSE")) {
          std::printf("  miss: %s %s %s: %s (%d goals)\n", name.c_str(),
                      request.objects[query.object].id.c_str(),
                      cell.robots[query.robot].name.c_str(), motionStatusName(result->status),
                      result->stats.goals);
        }
        continue;
      }
      row->ms.push_back(1e3 * result->stats.time_s);
      row->checks.push_back(result->stats.validity_checks);
      row->so.push_back(result->obstacles.size());
    }
    if (a.status == MotionStatus::kFound && b.status == MotionStatus::kFound) {
      ++tally->compared;
      const int a_checked = recheckedObstacles(world, cell, query, a);
      const int b_checked = recheckedObstacles(world, cell, query, b);
      if (a_checked != a.obstacles.size() || b_checked != b.obstacles.size())
        std::printf("  recheck: %s %s %s: min_removal %d -> %d, rrt_connect %d -> %d\n",
                    name.c_str(), request.objects[query.object].id.c_str(),
                    cell.robots[query.robot].name.c_str(), a.obstacles.size(), a_checked,
                    b.obstacles.size(), b_checked);
      if (a_checked < 0) ++tally->invalid_rechecked[0];
      if (b_checked < 0) ++tally->invalid_rechecked[1];
      if (a_checked >= 0 && b_checked >= 0 && a_checked > b_checked) ++tally->larger_rechecked;
      if (a.obstacles.size() > b.obstacles.size()) {
        ++tally->larger;
        std::printf("  larger: %s %s %s: min_removal %d (%s%s, %d searches) vs rrt_connect %d\n",
                    name.c_str(), request.objects[query.object].id.c_str(),
                    cell.robots[query.robot].name.c_str(), a.obstacles.size(),
                    api::searchModeName(a.mode), a.optimal ? ", optimal" : "", a.stats.searches,
                    b.obstacles.size());
      }
      if (a.obstacles.size() < b.obstacles.size()) ++tally->smaller;
    }
  }
  // Warm: the same queries again on the same planner (roadmap, goals and
  // the roadmap's fixed-geometry verdicts cached).
  std::vector<double> warm;
  for (const MotionRequest& query : queries) {
    const MotionResult again = min_removal.plan(query, Termination::after(30));
    if (again.status == MotionStatus::kFound) warm.push_back(1e3 * again.stats.time_s);
  }
  printRow(name, "min_removal", fast, build_ms, median(warm));
  printRow(name, "rrt_connect", baseline, 0.0, 0.0);
  if (!fast.ms.empty() && median(fast.ms) > 0)
    std::printf("  %s: min_removal %.1fx faster per path cold (medians), %.0fx warm\n",
                name.c_str(), median(baseline.ms) / median(fast.ms),
                median(warm) > 0 ? median(baseline.ms) / median(warm) : 0.0);
}

// Both planners once, R1 from home to the request's first object: |SO| and time.
void compareOnFirstObject(const char* scene, const PlanRequest& request) {
  const CollisionWorld world(*request.cell, request.objects);
  MinRemovalPlanner min_removal(*request.cell, world);
  RrtConnectPlanner rrt_connect(*request.cell, world);
  MotionRequest query;
  query.robot = 0;
  query.start = request.cell->robots[0].home;
  query.object = 0;
  query.grasps = graspsOf(request.objects[0]);  // the object's own grasps when it has them
  query.seed = 1;
  // The walls are fixed geometry of this scene alone: its roadmap is built
  // here, and timed apart from the query.
  const auto started = std::chrono::steady_clock::now();
  min_removal.roadmap(0);
  const double build_ms =
      1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const MotionResult a = min_removal.plan(query, Termination::after(30));
  const MotionResult b = rrt_connect.plan(query, Termination::after(30));
  std::printf(
      "%s (%s for R1): min_removal |SO| %d in %.2f ms (its roadmap built before, %.0f ms), "
      "rrt_connect |SO| %d in %.2f ms\n",
      scene, request.objects[0].id.c_str(), a.obstacles.size(), 1e3 * a.stats.time_s, build_ms,
      b.obstacles.size(), 1e3 * b.stats.time_s);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string examples = argc > 1 ? argv[1] : "examples";
  std::vector<std::string> only;
  std::vector<int> seed_bases;
  for (int i = 2; i < argc; ++i) {
    if (std::string(argv[i]) == "--clutter-seeds") {
      if (i + 1 == argc) {
        std::fprintf(stderr, "--clutter-seeds needs a list of seed bases, such as 100,300,500\n");
        return 2;
      }
      std::stringstream list(argv[++i]);
      for (std::string base; std::getline(list, base, ',');) {
        char* end = nullptr;
        const long value = std::strtol(base.c_str(), &end, 10);
        if (base.empty() || *end != '\0' || value < 0 || value > 1000000) {
          std::fprintf(stderr,
                       "--clutter-seeds: \"%s\" is not a seed base (a whole number, 0-1000000)\n",
                       base.c_str());
          return 2;
        }
        seed_bases.push_back(static_cast<int>(value));
      }
    } else {
      only.push_back(argv[i]);
    }
  }
  if (seed_bases.empty()) seed_bases = {100};
  auto wanted = [&](const std::string& scene) {
    return only.empty() || std::find(only.begin(), only.end(), scene) != only.end();
  };
  std::setvbuf(stdout, nullptr, _IONBF, 0);  // rows appear as they finish
  std::printf("motion planning per path (object x arm queries from home), dual_ur5\n");
  std::printf(
      "paper (Table I, 2.3 GHz i7, RRT-Connect): 96-234 ms per path, 16-29 paths per arm per "
      "experiment\n");
  std::printf("%-15s %-12s %5s %8s %8s %8s %9s %6s %6s %9s\n", "scene", "planner", "paths",
              "med ms", "p95 ms", "warm ms", "checks", "|SO|", "missed", "build ms");
  Tally tally;
  for (const char* scene : {"experiment1", "experiment2"}) {
    if (!wanted(scene)) continue;
    const auto read = api::parsePlanRequest(bench::readFile(examples + "/" + scene + ".json"));
    runScene(scene, read.request, &tally);
  }
  if (wanted("two-ways")) {
    // The two-ways scene of the motion tests: one cylinder on R1's side,
    // three across the front, tall walls elsewhere.
    PlanRequest request;
    request.cell = builtinCell("dual_ur5");
    const auto cylinder = bench::standingCylinder;
    auto wall = [](const char* id, Eigen::Vector3d centre, Eigen::Vector3d size) {
      SceneObject object;
      object.id = id;
      object.movable = false;
      object.shape = Box{size};
      object.X_WO = makePose(centre);
      return object;
    };
    request.objects = {cylinder("T", 0.55, 0.0),
                       cylinder("F1", 0.45, -0.065),
                       cylinder("F2", 0.45, 0.0),
                       cylinder("F3", 0.45, 0.065),
                       cylinder("S", 0.56, 0.10),
                       wall("wall_right", {0.55, -0.12, 0.225}, {0.26, 0.02, 0.45}),
                       wall("wall_back", {0.68, 0.0, 0.225}, {0.02, 0.26, 0.45})};
    compareOnFirstObject("two-ways", request);
  }
  if (wanted("two-ways-one-grasp")) {
    // Two ways to one grasp (the motion tests' scene): the IK solution
    // nearest home approaches over three cylinders, the other over one.
    PlanRequest request;
    request.cell = builtinCell("dual_ur5");
    const auto cylinder = bench::standingCylinder;
    SceneObject target = cylinder("T", 0.55, 0.35);
    Eigen::Matrix3d R_OG;
    R_OG.col(2) = Eigen::Vector3d::UnitX();
    R_OG.col(1) = Eigen::Vector3d::UnitZ();
    R_OG.col(0) = R_OG.col(1).cross(R_OG.col(2));
    target.grasps = std::vector<Grasp>{
        graspWithPreGrasp(makePose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(R_OG)), 0.10)};
    request.objects = {target, cylinder("F1", 0.20, 0.20), cylinder("F2", 0.30, 0.20),
                       cylinder("F3", 0.35, 0.27), cylinder("S", 0.30, 0.50)};
    compareOnFirstObject("two ways, one grasp", request);
  }
  for (int base : seed_bases) {
    for (int count : {10, 20, 40, 80}) {
      const std::string scene = "clutter" + std::to_string(count);
      if (!wanted(scene)) continue;
      PlanRequest request;
      request.cell = builtinCell("dual_ur5");
      std::mt19937_64 rng(base + count);
      request.objects = bench::randomClutter(count, rng, 0.35, 0.85, 0.35);
      runScene(base == 100 ? scene : scene + "/s" + std::to_string(base), request, &tally);
    }
  }
  std::printf("|SO| min_removal vs rrt_connect on %d queries both solved: larger %d, smaller %d\n",
              tally.compared, tally.larger, tally.smaller);
  std::printf(
      "rechecked at 0.005 rad: larger %d; paths that fail it: min_removal %d, rrt_connect %d\n",
      tally.larger_rechecked, tally.invalid_rechecked[0], tally.invalid_rechecked[1]);
  std::printf(
      "(build ms: cold roadmaps of both arms, 1500 vertices each; warm ms: median of the same "
      "queries again)\n");
  return 0;
}
