#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planning/geometry/pose.h"
#include "planning/robot/cell.h"
#include "planning/scene/scene_object.h"

namespace reachgraph {

/// An object to end up in a hand, or at a place; `robot` pins it to one arm.
struct Target {
  std::string object;
  std::optional<std::string> robot;
  /// Where it is put down (the object's pose), first free first: empty, it
  /// ends held in a hand.
  std::vector<Pose> places{};
};

enum class PlannerKind { kMinRemoval, kRrtConnect };

/// Options of a plan request, with the contract's defaults.
struct PlanOptions {
  std::uint64_t seed = 0;      ///< the same request and seed give the same result
  double time_limit_s = 30.0;  ///< the whole plan's time budget
  PlannerKind planner = PlannerKind::kMinRemoval;
  int grasps_per_object = 35;            ///< automatic grasps per object
  std::map<std::string, Pose> disposal;  ///< per robot name: where removed objects go
  /// Another way around a dead end (TaskQuery::alternatives); false: the
  /// paper's one way per arm and node.
  bool alternatives = true;
  /// Ask the two arms' motion questions of a node at once, on two threads
  /// (TaskQuery::concurrent_arms): the same plan either way, sooner.
  bool concurrent_arms = true;
};

/// A validated plan request: the cell, the objects on its table and the targets.
struct PlanRequest {
  std::shared_ptr<const Cell> cell;
  std::vector<SceneObject> objects;  ///< the request's objects (fixed and movable)
  std::vector<Target> targets;
  PlanOptions options;

  /// Where robot `robot` releases removed objects: the options' pose for it,
  /// else the cell's.
  Pose disposalPose(int robot) const {
    const RobotModel& model = cell->robots.at(static_cast<std::size_t>(robot));
    const auto option = options.disposal.find(model.name);
    return option != options.disposal.end() ? option->second : model.X_W_disposal;
  }

  /// The index of the object with this id in `objects`, or -1.
  int objectIndex(const std::string& id) const {
    for (std::size_t i = 0; i < objects.size(); ++i)
      if (objects[i].id == id) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace reachgraph
