// Clutter: seeded random tables of standing cylinders (6 cm across, at
// least 2.5 cm between them) with two targets that both arms can grasp
// clear of fixed geometry, on dual_ur5 and on the inline example cell. Per
// table, side by side:
//   peel     the baseline: remove any object some arm takes away touching
//            nothing else on the table, repeat until every target can be
//            taken so; its own short code over the collision world, the
//            grasp goals and the free-motion planner;
//   default  solvePlan with the request's defaults (task graph, schedule,
//            executable plan, the checker in the loop), then checked again
//            by the plan checker as `reachgraph verify` does.
// Prints solved or not, removals, steps and seconds per plan, then totals.
//   build/bench/clutter_bench [examples_dir] [seeds per size] [sizes...]
// (defaults: examples, 3 seeds, sizes 10 25 40 80). REACHGRAPH_BENCH_DUMP=dir
// writes each table there as a plan request, to replay with `reachgraph plan`.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "api/outcome_names.h"
#include "api/request_reader.h"
#include "planning/collision/collision_world.h"
#include "planning/detail/seconds_since.h"
#include "planning/kinematics/arm_kinematics.h"
#include "planning/motion/free_motion.h"
#include "planning/motion/grasp_goals.h"
#include "planning/motion/path_checks.h"
#include "planning/plan_solver.h"
#include "planning/planning_caches.h"
#include "planning/scene/grasps.h"
#include "planning/verify/plan_checker.h"

#include "bench/bench_scenes.h"
#include "bench/clutter_tables.h"
#include <nlohmann/json.hpp>

using namespace reachgraph;

namespace {

using detail::secondsSince;

constexpr int kGoalsTried = 6;  // the baseline tries the goals nearest home

// Can `robot` take `object` away from home touching nothing on `table` but
// it: a grasp goal whose approach and lift touch nothing else, and a free
// motion from home to its pre-grasp.
bool takesClear(const CollisionWorld& world, const RobotModel& model, int robot,
                const ArmKinematics& kinematics, int object, const std::vector<Grasp>& grasps,
                const ObjectSet& table) {
  GraspGoalSet goals = computeGraspGoals(world, robot, model, kinematics, world.object(object),
                                         object, grasps, &table);
  std::stable_sort(goals.goals.begin(), goals.goals.end(),
                   [&](const GraspGoal& a, const GraspGoal& b) {
                     return (a.q_pre - model.home).norm() < (b.q_pre - model.home).norm();
                   });
  RobotCheckOptions options;
  options.present = &table;
  options.grasp_object = object;
  for (std::size_t g = 0; g < goals.goals.size() && g < static_cast<std::size_t>(kGoalsTried);
       ++g) {
    const GraspGoal& goal = goals.goals[g];
    const SegmentCheck approach = checkPath(world, robot, goal.approach, options,
                                            GraspObjectRule::kHandOnly, kDenseResolution);
    if (!approach.valid || approach.obstacles.intersects(table)) continue;
    long checks = 0;
    std::optional<ObjectSet> lifted = checkLift(world, robot, model, world.object(object), object,
                                                goal, kDenseResolution, &checks);
    if (!lifted) continue;
    lifted->erase(object);
    if (lifted->intersects(table)) continue;
    FreeMotionRequest free;
    free.robot = robot;
    free.start = model.home;
    free.goals = {goal.q_pre};
    free.present = &table;
    if (planFreeMotion(world, model, free, Termination::after(10), &checks)) return true;
  }
  return false;
}

struct Outcome {
  bool solved = false;
  bool verified = false;
  int removals = 0;
  int steps = 0;
  double seconds = 0.0;
  std::string note;
};

// The peeling baseline: one arm at a time, nearest the targets first.
Outcome peel(const PlanRequest& request) {
  const auto started = std::chrono::steady_clock::now();
  const Cell& cell = *request.cell;
  CollisionWorldOptions world_options;
  world_options.park_other_robots = true;
  world_options.self_collision = &PlanningCaches::process().self_collision;
  const CollisionWorld world(cell, request.objects, world_options);
  std::vector<ArmKinematics> kinematics;
  for (const RobotModel& model : cell.robots)
    kinematics.emplace_back(model.chain, IkOptions{}, &PlanningCaches::process().kinematics);
  std::vector<std::vector<Grasp>> grasps;
  AutoGraspOptions grasp_options;
  grasp_options.count = request.options.grasps_per_object;
  for (const SceneObject& object : request.objects)
    grasps.push_back(graspsOf(object, grasp_options));
  ObjectSet table(world.objectCount());
  for (int i = 0; i < world.objectCount(); ++i)
    if (world.object(i).movable) table.insert(i);
  std::vector<int> targets;
  for (const Target& target : request.targets)
    targets.push_back(request.objectIndex(target.object));
  auto takenByAnArm = [&](int object) {
    for (std::size_t r = 0; r < cell.robots.size(); ++r)
      if (takesClear(world, cell.robots[r], static_cast<int>(r), kinematics[r], object,
                     grasps[object], table))
        return true;
    return false;
  };
  auto distanceToTargets = [&](int object) {
    double nearest = 1e9;
    for (int t : targets)
      nearest = std::min(
          nearest,
          (world.object(object).X_WO.translation() - world.object(t).X_WO.translation()).norm());
    return nearest;
  };
  Outcome out;
  for (;;) {
    if (secondsSince(started) > request.options.time_limit_s) {
      out.note = "time limit";
      break;
    }
    if (std::all_of(targets.begin(), targets.end(), takenByAnArm)) {
      out.solved = true;
      out.steps = out.removals + 1;  // one arm removes at a time; both targets in the last step
      break;
    }
    std::vector<int> candidates;
    for (int object : table.elements())
      if (std::find(targets.begin(), targets.end(), object) == targets.end())
        candidates.push_back(object);
    std::stable_sort(candidates.begin(), candidates.end(),
                     [&](int a, int b) { return distanceToTargets(a) < distanceToTargets(b); });
    const auto next = std::find_if(candidates.begin(), candidates.end(), takenByAnArm);
    if (next == candidates.end()) {
      out.note = "stuck";
      break;
    }
    table.erase(*next);
    ++out.removals;
  }
  out.seconds = secondsSince(started);
  return out;
}

Outcome plan(const PlanRequest& request) {
  Outcome out;
  const PlanResult result = solvePlan(request, Termination::after(request.options.time_limit_s));
  out.seconds = result.total_time_s;
  out.solved = result.solved();
  for (const PlanStep& step : result.execution.plan.steps)
    for (const auto& action : step.arms)
      if (action && action->kind == ActionKind::kRemove) ++out.removals;
  out.steps = static_cast<int>(result.execution.plan.steps.size());
  if (out.solved) {
    out.verified = checkPlan(request, result.execution.plan).ok();
    if (result.rounds > 1) out.note = std::to_string(result.rounds) + " rounds";
  } else {
    for (const TargetOutcome& target : result.tasks.targets)
      if (!target.solved)
        out.note += request.objects[target.object].id + " " + api::reasonName(target.reason) + " ";
    if (result.execution.reason != ExecutionFailure::kNone)
      out.note += std::string(api::reasonName(result.execution.reason)) + " ";
    if (std::getenv("REACHGRAPH_BENCH_VERBOSE")) out.note += result.execution.detail + " ";
    if (result.checked && !result.check.ok()) out.note += "check_failed ";
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string examples = argc > 1 ? argv[1] : "examples";
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 3;
  std::vector<int> sizes;
  for (int i = 3; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {10, 25, 40, 80};
  std::printf("%-8s %4s %4s %-12s | %-6s %4s %4s %7s | %-6s %4s %4s %7s %-6s %s\n", "cell", "size",
              "seed", "targets", "peel", "rem", "stps", "s", "plan", "rem", "stps", "s", "verify",
              "note");
  int tables = 0, peel_solved = 0, plan_solved = 0, plan_not_worse = 0, plan_fewer = 0,
      unverified = 0, missed = 0;
  std::vector<double> plan_seconds;
  for (const bench::ClutterCell& setup : bench::kClutterCells) {
    const nlohmann::json base =
        nlohmann::json::parse(bench::readFile(examples + "/" + setup.example + ".json"));
    for (const int size : sizes) {
      for (int seed = 0; seed < seeds; ++seed) {
        const auto request = bench::randomTable(base, size, bench::clutterTableSeed(size, seed),
                                                setup.x_min, setup.x_max, setup.y_half);
        if (!request) continue;
        ++tables;
        if (const char* dump = std::getenv("REACHGRAPH_BENCH_DUMP")) {
          // Each table as a plan request, to replay with `reachgraph plan`.
          const std::string path = std::string(dump) + "/" + setup.name + "_" +
                                   std::to_string(size) + "_" + std::to_string(seed) + ".json";
          std::ofstream(path) << bench::tableJson(base, *request).dump(1) << "\n";
        }
        const Outcome baseline = peel(*request);
        const Outcome ours = plan(*request);
        const int placed =
            static_cast<int>(std::count_if(request->objects.begin(), request->objects.end(),
                                           [](const SceneObject& o) { return o.movable; }));
        std::printf(
            "%-8s %4d %4d %-12s | %-6s %4d %4d %7.2f | %-6s %4d %4d %7.2f %-6s %s\n", setup.name,
            placed, seed, (request->targets[0].object + "," + request->targets[1].object).c_str(),
            baseline.solved ? "solved" : "-", baseline.removals, baseline.steps, baseline.seconds,
            ours.solved ? "solved" : "-", ours.removals, ours.steps, ours.seconds,
            !ours.solved    ? ""
            : ours.verified ? "ok"
                            : "FAILED",
            ours.note.c_str());
        std::fflush(stdout);
        peel_solved += baseline.solved;
        plan_solved += ours.solved;
        unverified += ours.solved && !ours.verified;
        if (baseline.solved && !ours.solved) ++missed;
        if (baseline.solved && ours.solved && ours.removals <= baseline.removals) ++plan_not_worse;
        if (baseline.solved && ours.solved && ours.removals < baseline.removals) ++plan_fewer;
        if (ours.solved) plan_seconds.push_back(ours.seconds);
      }
    }
  }
  std::sort(plan_seconds.begin(), plan_seconds.end());
  std::printf("\n%d tables: peel solved %d, plan solved %d (verified clean: %d of them)\n", tables,
              peel_solved, plan_solved, plan_solved - unverified);
  std::printf(
      "of the %d peel solved: plan solved all but %d, with no more removals on %d, fewer on %d\n",
      peel_solved, missed, plan_not_worse, plan_fewer);
  if (!plan_seconds.empty())
    std::printf("plan seconds per solved table: median %.2f, max %.2f\n",
                plan_seconds[plan_seconds.size() / 2], plan_seconds.back());
  std::printf(
      "(size: cylinders placed, fewer than asked when the area is full; peel steps: one removal a\n"
      " step, then the grasps; plan: the whole solvePlan, cold roadmaps on the first table of a "
      "cell)\n");
  return 0;
}
