#pragma once

// Seeded random clutter tables for the benchmarks: standing cylinders 6 cm
// across, at least 2.5 cm apart, with two targets that both arms can grasp
// clear of fixed geometry. Benchmarks only.

#include <algorithm>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "api/request_reader.h"
#include "planning/collision/collision_world.h"
#include "planning/kinematics/arm_kinematics.h"
#include "planning/motion/grasp_goals.h"
#include "planning/planning_caches.h"
#include "planning/scene/grasps.h"

#include "bench/bench_scenes.h"
#include <nlohmann/json.hpp>

namespace reachgraph::bench {

inline constexpr double kClutterDiameter = 0.06;
inline constexpr double kClutterGap = 0.025;

/// A cell clutter tables are laid on: the example they start from and the
/// part of the table both arms reach there.
struct ClutterCell {
  const char* name;
  const char* example;
  double x_min, x_max, y_half;
};
inline constexpr ClutterCell kClutterCells[] = {{"dual_ur5", "clutter25", 0.30, 0.85, 0.45},
                                                {"inline", "inline_cell", 0.30, 0.80, 0.40}};

/// The seed of clutter_bench's table `index` of `count` cylinders.
inline std::uint64_t clutterTableSeed(int count, int index) {
  return static_cast<std::uint64_t>(1000 * count + index);
}

/// A table of `count` cylinders over the part of the table both arms reach,
/// with two targets both arms can grasp clear of fixed geometry.
inline std::optional<PlanRequest> randomTable(const nlohmann::json& base, int count,
                                              std::uint64_t seed, double x_min, double x_max,
                                              double y_half) {
  std::mt19937_64 rng(seed);
  api::ReadRequest read = api::parsePlanRequest(base.dump());
  PlanRequest request = read.request;
  request.objects.erase(std::remove_if(request.objects.begin(), request.objects.end(),
                                       [](const SceneObject& o) { return o.movable; }),
                        request.objects.end());
  const std::vector<SceneObject> cylinders =
      spacedClutter(count, rng, x_min, x_max, y_half, kClutterDiameter + kClutterGap);
  const std::size_t first = request.objects.size();
  request.objects.insert(request.objects.end(), cylinders.begin(), cylinders.end());
  CollisionWorldOptions world_options;
  world_options.park_other_robots = true;
  world_options.self_collision = &PlanningCaches::process().self_collision;
  const CollisionWorld world(*request.cell, request.objects, world_options);
  const ObjectSet nothing(world.objectCount());
  std::vector<int> order;
  for (std::size_t i = first; i < request.objects.size(); ++i) order.push_back(static_cast<int>(i));
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<ArmKinematics> kinematics;
  for (const RobotModel& model : request.cell->robots)
    kinematics.emplace_back(model.chain, IkOptions{}, &PlanningCaches::process().kinematics);
  request.targets.clear();
  for (int object : order) {
    bool both = true;
    for (std::size_t r = 0; r < request.cell->robots.size() && both; ++r) {
      const RobotModel& model = request.cell->robots[r];
      both = !computeGraspGoals(world, static_cast<int>(r), model, kinematics[r],
                                request.objects[object], object, graspsOf(request.objects[object]),
                                &nothing)
                  .goals.empty();
    }
    if (both) request.targets.push_back({request.objects[object].id, std::nullopt});
    if (request.targets.size() == 2) break;
  }
  if (request.targets.size() < 2) return std::nullopt;
  request.options.seed = seed;
  request.options.time_limit_s = 60;
  return request;
}

/// The same table as a request body: `base` (the example it was made from)
/// with its removable objects and targets replaced by the table's.
inline nlohmann::json tableJson(const nlohmann::json& base, const PlanRequest& table) {
  nlohmann::json body = base;
  nlohmann::json objects = nlohmann::json::array();
  for (const nlohmann::json& object : base.at("objects"))
    if (object.contains("movable") && !object.at("movable").get<bool>()) objects.push_back(object);
  for (const SceneObject& object : table.objects) {
    if (!object.movable) continue;
    const auto& cylinder = std::get<Cylinder>(object.shape);
    const Eigen::Vector3d at = object.X_WO.translation();
    objects.push_back(
        {{"id", object.id},
         {"movable", true},
         {"shape",
          {{"type", "cylinder"}, {"radius", cylinder.radius}, {"height", cylinder.height}}},
         {"pose", {{"position", {{"x", at.x()}, {"y", at.y()}, {"z", at.z()}}}}},
         {"grasps", "auto"}});
  }
  body["objects"] = std::move(objects);
  body["targets"] = nlohmann::json::array();
  for (const Target& target : table.targets) body["targets"].push_back({{"object", target.object}});
  body["options"]["seed"] = table.options.seed;
  body["options"]["time_limit_s"] = table.options.time_limit_s;
  return body;
}

}  // namespace reachgraph::bench
