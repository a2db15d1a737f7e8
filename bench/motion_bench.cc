// Both motion planners on the example scenes and on clutter of 10-80
// cylinders: per-path time, validity checks, |SO|, roadmap build, against
// the paper's Table I. Prints a table; run from a Release build:
//   build/bench/motion_bench [examples_dir]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "api/request_reader.h"
#include "planning/motion/min_removal_planner.h"
#include "planning/motion/rrt_connect_planner.h"
#include "planning/robot/builtin_cells.h"
#include "planning/scene/grasps.h"

#include <fstream>
#include <sstream>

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

void runScene(const std::string& name, const PlanRequest& request) {
  const Cell& cell = *request.cell;
  const CollisionWorld world(cell, request.objects);
  for (PlannerKind kind : {PlannerKind::kMinRemoval, PlannerKind::kRrtConnect}) {
    Row row;
    std::unique_ptr<MotionPlanner> planner = makeMotionPlanner(kind, cell, world);
    double build_ms = 0;
    if (auto* mr = dynamic_cast<MinRemovalPlanner*>(planner.get())) {
      for (int r = 0; r < 2; ++r) {
        bool built = false;
        const auto started = std::chrono::steady_clock::now();
        auto map = mr->roadmap(r, &built);
        build_ms += 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      }
    }
    // Every object of the scene, grasped by each arm: the queries Algorithm 1 asks.
    for (std::size_t o = 0; o < request.objects.size(); ++o) {
      if (!request.objects[o].movable) continue;
      for (int r = 0; r < 2; ++r) {
        MotionRequest query;
        query.robot = r;
        query.start = cell.robots[r].home;
        query.object = static_cast<int>(o);
        query.grasps = graspsOf(request.objects[o]);
        query.seed = 1;
        const MotionResult result = planner->plan(query, Termination::after(30));
        if (result.status != MotionStatus::kFound) {
          ++row.missed;
          continue;
        }
        row.ms.push_back(1e3 * result.stats.time_s);
        row.checks.push_back(result.stats.validity_checks);
        row.so.push_back(result.obstacles.size());
      }
    }
    long checks = 0;
    for (long c : row.checks) checks += c;
    double so = 0;
    for (int s : row.so) so += s;
    std::printf("%-14s %-12s %6zu %8.2f %8.2f %10.0f %7.2f %7d %10.1f\n", name.c_str(), planner->name().c_str(),
                row.ms.size(), median(row.ms), p95(row.ms), row.checks.empty() ? 0.0 : double(checks) / row.checks.size(),
                row.so.empty() ? 0.0 : so / row.so.size(), row.missed, build_ms);
  }
}

std::vector<SceneObject> clutter(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(0.35, 0.85), y(-0.35, 0.35);
  std::vector<SceneObject> objects;
  for (int i = 0; i < count; ++i) {
    SceneObject object;
    object.id = "C" + std::to_string(i);
    object.shape = Cylinder{0.03, 0.12};
    object.X_WO = makePose(Eigen::Vector3d(x(rng), y(rng), 0.06));
    objects.push_back(object);
  }
  return objects;
}

std::string slurp(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream out;
  out << file.rdbuf();
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string examples = argc > 1 ? argv[1] : "examples";
  std::setvbuf(stdout, nullptr, _IONBF, 0);  // rows appear as they finish
  std::printf("motion planning per path (object x arm queries from home), dual_ur5\n");
  std::printf("paper (Table I, 2.3 GHz i7, RRT-Connect): 96-234 ms per path, 16-29 paths per arm per experiment\n");
  std::printf("%-14s %-12s %6s %8s %8s %10s %7s %7s %10s\n", "scene", "planner", "paths", "med ms", "p95 ms",
              "checks", "|SO|", "missed", "build ms");
  for (const char* scene : {"experiment1", "experiment2"}) {
    const auto read = api::parsePlanRequest(slurp(examples + "/" + scene + ".json"));
    runScene(scene, read.request);
  }
  for (int count : {10, 20, 40, 80}) {
    PlanRequest request;
    request.cell = builtinCell("dual_ur5");
    request.objects = clutter(count, 100 + count);
    runScene("clutter" + std::to_string(count), request);
  }
  return 0;
}
