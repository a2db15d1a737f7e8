#include "api/detail/scene_reader.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

#include "planning/scene/grasps.h"

namespace reachgraph::api::detail {

namespace {

// A given grasp backs off as far as an automatic one before its approach.
const double kPreGraspOffset = AutoGraspOptions{}.pre_grasp_offset;
constexpr double kMaxTimeLimitS = 300.0;
constexpr std::int64_t kMaxGraspsPerObject = 1000;
// Targets that end in a hand: one per arm.
constexpr std::size_t kMaxHeldTargets = 2;
// Places one target may choose among.
constexpr std::size_t kMaxPlaces = 64;

}  // namespace

// ---- Objects ------------------------------------------------------------------------------

bool SceneReader::grasps(const Json& value, const std::string& pointer,
                         std::optional<std::vector<Grasp>>* grasps) {
  if (value.is_string() && value.get_ref<const std::string&>() == "auto") {
    grasps->reset();
    return true;
  }
  if (!value.is_array()) {
    context_.error(pointer, "must be \"auto\" or an array of grasps {\"pose\"}");
    return false;
  }
  if (value.empty() || value.size() > kMaxGrasps) {
    context_.error(pointer,
                   "must hold 1 to " + std::to_string(kMaxGrasps) + " grasps (or be \"auto\")");
    return false;
  }
  const std::size_t before = context_.errorCount();
  std::vector<Grasp> list;
  list.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string grasp_pointer = element(pointer, i);
    if (!context_.expectObject(value[i], grasp_pointer)) continue;
    context_.onlyMembers(value[i], grasp_pointer, {"pose"});
    if (const auto X_OG = geometry_.requiredPose(value[i], grasp_pointer, "pose")) {
      list.push_back(graspWithPreGrasp(*X_OG, kPreGraspOffset));
    }
  }
  if (context_.errorCount() != before) return false;
  *grasps = std::move(list);
  return true;
}

ObjectRead SceneReader::object(const Json& value, const std::string& pointer, bool of_cell) {
  ObjectRead out;
  if (!context_.expectObject(value, pointer)) return out;
  const std::size_t before = context_.errorCount();
  context_.onlyMembers(value, pointer, {"id", "movable", "shape", "pose", "grasps"});
  if (const Json* id = context_.required(value, pointer, "id"))
    out.id = context_.identifier(*id, member(pointer, "id"));
  out.movable = !of_cell;
  if (const Json* movable = context_.optional(value, "movable")) {
    const std::string movable_pointer = member(pointer, "movable");
    if (!movable->is_boolean()) {
      context_.error(movable_pointer, "must be true or false");
      out.movable.reset();
    } else if (of_cell && movable->get<bool>()) {
      context_.error(movable_pointer, "must be false (or absent): a cell's objects are fixed");
    } else {
      out.movable = movable->get<bool>();
    }
  }
  std::optional<Shape> read_shape;
  if (const Json* s = context_.required(value, pointer, "shape"))
    read_shape = geometry_.shape(*s, member(pointer, "shape"));
  const auto X_WO = geometry_.requiredPose(value, pointer, "pose");
  std::optional<std::vector<Grasp>> read_grasps;
  if (const Json* g = context_.optional(value, "grasps"))
    grasps(*g, member(pointer, "grasps"), &read_grasps);
  if (context_.errorCount() == before) {
    SceneObject object;
    object.id = *out.id;
    object.movable = *out.movable;
    object.shape = *read_shape;
    object.X_WO = *X_WO;
    object.grasps = std::move(read_grasps);
    out.object = std::move(object);
  }
  return out;
}

bool SceneReader::readObjects(const Json& value, const std::string& pointer,
                              const std::set<std::string>& fixed_ids, ObjectIds* ids,
                              std::vector<SceneObject>* objects) {
  if (!context_.expectArray(value, pointer, "objects")) return false;
  if (value.size() > kMaxObjects) {
    context_.error(pointer, "must hold at most " + std::to_string(kMaxObjects) + " objects");
    return false;
  }
  bool all_ids_known = true;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string object_pointer = element(pointer, i);
    ObjectRead read = object(value[i], object_pointer, /*of_cell=*/false);
    if (!read.id) {
      all_ids_known = false;
    } else if (fixed_ids.count(*read.id) > 0) {
      context_.error(member(object_pointer, "id"),
                     inQuotes(*read.id) + " is the id of a fixed object of the cell");
    } else if (const auto it = ids->find(*read.id); it != ids->end()) {
      context_.error(member(object_pointer, "id"), "duplicate id " + inQuotes(*read.id) +
                                                       " (also " +
                                                       element(pointer, it->second.first) + ")");
    } else {
      ids->emplace(*read.id, std::make_pair(i, read.movable));
    }
    if (read.object) objects->push_back(std::move(*read.object));
  }
  return all_ids_known;
}

// ---- Targets ------------------------------------------------------------------------------

void SceneReader::readTargets(const Json& value, const std::string& pointer,
                              const std::set<std::string>& fixed_ids,
                              const std::optional<std::vector<std::string>>& robot_names,
                              const ObjectIds& ids, bool all_ids_known,
                              std::vector<Target>* targets) {
  if (!context_.expectArray(value, pointer, "targets")) return;
  if (value.empty() || value.size() > kMaxObjects) {
    context_.error(pointer, "must hold 1 to " + std::to_string(kMaxObjects) + " targets, not " +
                                std::to_string(value.size()));
    return;
  }
  std::size_t held = 0;  // targets without a place: each ends in a hand
  for (const Json& item : value)
    if (!item.is_object() || !item.contains("place")) ++held;
  if (held > kMaxHeldTargets) {
    context_.error(pointer, "holds " + std::to_string(held) + " targets without a place, at most " +
                                std::to_string(kMaxHeldTargets) +
                                ": each stays in a hand, and each arm holds one; give the others "
                                "a place to be put down");
  }
  std::map<std::string, std::size_t> target_of_object;
  std::map<std::string, std::size_t> target_of_robot;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string target_pointer = element(pointer, i);
    const Json& item = value[i];
    if (!context_.expectObject(item, target_pointer)) continue;
    const std::size_t before = context_.errorCount();
    context_.onlyMembers(item, target_pointer, {"object", "robot", "place"});
    Target target;
    if (const Json* place = context_.optional(item, "place")) {
      const std::string place_pointer = member(target_pointer, "place");
      if (!place->is_array()) {
        if (const auto X_WO = geometry_.pose(*place, place_pointer)) target.places.push_back(*X_WO);
      } else if (place->empty() || place->size() > kMaxPlaces) {
        context_.error(place_pointer,
                       "must be a pose or a list of 1 to " + std::to_string(kMaxPlaces) + " poses");
      } else {
        for (std::size_t p = 0; p < place->size(); ++p)
          if (const auto X_WO = geometry_.pose((*place)[p], element(place_pointer, p)))
            target.places.push_back(*X_WO);
      }
    }
    const std::string object_pointer = member(target_pointer, "object");
    if (const auto id = context_.requiredString(item, target_pointer, "object")) {
      target.object = *id;
      const auto it = ids.find(*id);
      if (fixed_ids.count(*id) > 0) {
        context_.error(object_pointer,
                       inQuotes(*id) + " is a fixed object of the cell, not a movable object");
      } else if (it == ids.end()) {
        if (all_ids_known)
          context_.error(object_pointer, "no object with id " + inQuotes(*id) + " in /objects");
      } else if (it->second.second.has_value() && !*it->second.second) {
        context_.error(object_pointer,
                       inQuotes(*id) + " is fixed (movable: false); a target must be movable");
      }
      if (const auto seen = target_of_object.find(*id); seen != target_of_object.end()) {
        context_.error(object_pointer,
                       inQuotes(*id) + " is already the target " + element(pointer, seen->second));
      } else {
        target_of_object.emplace(*id, i);
      }
    }
    if (const Json* robot = context_.optional(item, "robot")) {
      const std::string robot_pointer = member(target_pointer, "robot");
      if (const auto name = context_.string(*robot, robot_pointer)) {
        target.robot = *name;
        if (robot_names &&
            std::find(robot_names->begin(), robot_names->end(), *name) == robot_names->end()) {
          context_.error(robot_pointer, "no robot named " + inQuotes(*name) +
                                            " in the cell (its robots: " + joined(*robot_names) +
                                            ")");
        } else if (const auto seen = target_of_robot.find(*name);
                   !item.contains("place") && seen != target_of_robot.end()) {
          context_.error(robot_pointer, element(pointer, seen->second) + " names robot " +
                                            inQuotes(*name) +
                                            " too: each arm ends holding at most one object");
        } else if (!item.contains("place")) {
          target_of_robot.emplace(*name, i);
        }
      }
    }
    if (context_.errorCount() == before) targets->push_back(std::move(target));
  }
}

// ---- Options ------------------------------------------------------------------------------

void SceneReader::readOptions(const Json& value, const std::string& pointer,
                              const std::optional<std::vector<std::string>>& robot_names,
                              PlanOptions* options, std::set<std::string>* disposal_keys) {
  if (!context_.expectObject(value, pointer)) return;
  context_.onlyMembers(
      value, pointer,
      {"seed", "time_limit_s", "planner", "grasps_per_object", "disposal", "alternatives"});
  if (const Json* alternatives = context_.optional(value, "alternatives")) {
    if (alternatives->is_boolean()) {
      options->alternatives = alternatives->get<bool>();
    } else {
      context_.error(member(pointer, "alternatives"), "must be true or false");
    }
  }
  if (const Json* seed = context_.optional(value, "seed")) {
    if (const auto read = context_.integer(*seed, member(pointer, "seed"), 0,
                                           std::numeric_limits<std::int64_t>::max(),
                                           "must be an integer >= 0 and below 2^63")) {
      options->seed = static_cast<std::uint64_t>(*read);
    }
  }
  if (const Json* limit = context_.optional(value, "time_limit_s")) {
    const std::string limit_pointer = member(pointer, "time_limit_s");
    if (const auto read = context_.number(*limit, limit_pointer)) {
      if (*read > 0 && *read <= kMaxTimeLimitS) {
        options->time_limit_s = *read;
      } else {
        context_.error(limit_pointer, "must be > 0 and <= 300");
      }
    }
  }
  if (const Json* planner = context_.optional(value, "planner")) {
    const std::string planner_pointer = member(pointer, "planner");
    const std::string name = planner->is_string() ? planner->get<std::string>() : std::string();
    if (name == "min_removal") {
      options->planner = PlannerKind::kMinRemoval;
    } else if (name == "rrt_connect") {
      options->planner = PlannerKind::kRrtConnect;
    } else {
      context_.error(planner_pointer, "must be \"min_removal\" or \"rrt_connect\"");
    }
  }
  if (const Json* count = context_.optional(value, "grasps_per_object")) {
    if (const auto read =
            context_.integer(*count, member(pointer, "grasps_per_object"), 1, kMaxGraspsPerObject,
                             "must be an integer from 1 to 1000")) {
      options->grasps_per_object = static_cast<int>(*read);
    }
  }
  if (const Json* disposal = context_.optional(value, "disposal")) {
    const std::string disposal_pointer = member(pointer, "disposal");
    if (!context_.expectObject(*disposal, disposal_pointer)) return;
    for (const auto& item : disposal->items()) {
      const std::string robot_pointer = member(disposal_pointer, item.key());
      disposal_keys->insert(item.key());
      if (robot_names &&
          std::find(robot_names->begin(), robot_names->end(), item.key()) == robot_names->end()) {
        context_.error(robot_pointer, "no robot named " + inQuotes(item.key()) +
                                          " in the cell (its robots: " + joined(*robot_names) +
                                          ")");
        continue;
      }
      if (const auto X_W_disposal = geometry_.pose(item.value(), robot_pointer)) {
        options->disposal[item.key()] = *X_W_disposal;
      }
    }
  }
}

}  // namespace reachgraph::api::detail
