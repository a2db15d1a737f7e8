// Per-configuration collision cost on the built-in dual_ur5 cell with 10, 40
// and 100 removable cylinders on the table: what every planner pays per
// validity check. Prints a table; run from a Release build:
//   build/bench/collision_bench [configurations]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/robot/builtin_cells.h"

#include "bench/bench_scenes.h"

using namespace reachgraph;

namespace {

// Configurations around the work region: uniform within +-pi of home on each
// joint, so most reach over the table rather than into the floor.
std::vector<Eigen::VectorXd> configurations(const RobotModel& robot, int count,
                                            std::mt19937_64& rng) {
  std::uniform_real_distribution<double> offset(-M_PI, M_PI);
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd q = robot.home;
    for (int j = 0; j < q.size(); ++j)
      q[j] = std::clamp(q[j] + offset(rng), robot.chain.joints()[j].lower,
                        robot.chain.joints()[j].upper);
    out.push_back(q);
  }
  return out;
}

// Results land here so the optimiser cannot drop the checks being timed.
volatile long g_sink = 0;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 200000;
  const auto cell = builtinCell("dual_ur5");
  std::printf("collision cost per configuration, dual_ur5, arm R1 (14 bodies), %d configurations\n",
              count);
  std::printf("%10s %14s %16s %14s %12s %16s\n", "cylinders", "us/check", "us/valid check",
              "valid share", "mean |SO|", "us/arm-vs-arm");
  for (int cylinders : {10, 40, 100}) {
    std::mt19937_64 rng(42);
    const CollisionWorld world(*cell, bench::randomClutter(cylinders, rng, 0.25, 0.95, 0.55));
    const auto qs = configurations(cell->robots[0], count, rng);
    const auto others = configurations(cell->robots[1], count, rng);

    auto start = std::chrono::steady_clock::now();
    long valid = 0, touched = 0;
    for (const auto& q : qs) {
      const RobotContacts contacts = world.checkRobot(0, q);
      if (contacts.valid()) {
        ++valid;
        touched += contacts.removable.size();
      }
    }
    const double all_seconds = secondsSince(start);

    // The same check restricted to configurations free of fixed geometry: the
    // full removable scan runs on every one of them.
    std::vector<Eigen::VectorXd> free_qs;
    for (const auto& q : qs)
      if (world.checkRobot(0, q).valid()) free_qs.push_back(q);
    start = std::chrono::steady_clock::now();
    for (const auto& q : free_qs) g_sink = g_sink + world.checkRobot(0, q).removable.size();
    const double valid_seconds = secondsSince(start);

    start = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i)
      g_sink = g_sink + (world.robotsCollide(qs[i], others[i]) ? 1 : 0);
    const double pair_seconds = secondsSince(start);

    std::printf("%10d %14.2f %16.2f %13.1f%% %12.2f %16.2f\n", cylinders, 1e6 * all_seconds / count,
                free_qs.empty() ? 0.0 : 1e6 * valid_seconds / free_qs.size(), 100.0 * valid / count,
                valid ? static_cast<double>(touched) / valid : 0.0, 1e6 * pair_seconds / count);
  }
  return 0;
}
