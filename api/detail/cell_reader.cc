#include "api/detail/cell_reader.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <utility>

#include "planning/execution/time_parameterization.h"
#include "planning/geometry/mesh_loader.h"
#include "planning/robot/builtin_cells.h"

namespace reachgraph::api::detail {

namespace {

constexpr std::size_t kCellRobots = 2;

bool containsIgnoringCase(const std::string& text, std::string_view needle) {
  const auto it =
      std::search(text.begin(), text.end(), needle.begin(), needle.end(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) ==
               std::tolower(static_cast<unsigned char>(b));
      });
  return it != text.end();
}

}  // namespace

CellRead CellReader::readCell(const Json& value, const std::string& pointer) {
  CellRead out;
  if (value.is_string()) {
    const auto& name = value.get_ref<const std::string&>();
    out.cell = builtinCell(name);
    if (!out.cell) {
      context_.error(pointer, "no built-in cell named " + inQuotes(name) +
                                  " (the built-in cells: " + joined(builtinCellNames()) + ")");
      return out;
    }
    std::vector<std::string> names;
    for (const RobotModel& robot : out.cell->robots) names.push_back(robot.name);
    out.robot_names = std::move(names);
    for (const SceneObject& fixed : out.cell->fixed) out.fixed_ids.insert(fixed.id);
    return out;
  }
  if (!value.is_object()) {
    context_.error(
        pointer, "must be a built-in cell's name or an inline cell {\"robots\", \"fixed\"}, not " +
                     std::string(value.type_name()));
    return out;
  }
  out.is_inline = true;
  context_.onlyMembers(value, pointer, {"robots", "fixed"});
  if (const Json* robots = context_.required(value, pointer, "robots")) {
    readRobots(*robots, member(pointer, "robots"), &out);
  }
  if (const Json* fixed = context_.optional(value, "fixed"))
    readFixed(*fixed, member(pointer, "fixed"), &out);
  return out;
}

void CellReader::readRobots(const Json& value, const std::string& pointer, CellRead* cell) {
  if (!context_.expectArray(value, pointer, "2 robots")) return;
  if (value.size() != kCellRobots) {
    context_.error(pointer, "must hold exactly 2 robots, not " + std::to_string(value.size()));
    // Many robots would be many URDFs to read for nothing.
    if (value.size() > 2 * kCellRobots) return;
  }
  cell->robot_count_ok = value.size() == kCellRobots;
  std::vector<std::string> names;
  bool all_names = true;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string robot_pointer = element(pointer, i);
    RobotRead read = robot(value[i], robot_pointer);
    if (read.name) {
      if (std::find(names.begin(), names.end(), *read.name) != names.end()) {
        context_.error(member(robot_pointer, "name"),
                       "duplicate robot name " + inQuotes(*read.name));
        read.description.reset();
      } else {
        names.push_back(*read.name);
      }
    } else {
      all_names = false;
    }
    cell->robots.push_back(std::move(read));
  }
  if (all_names) cell->robot_names = std::move(names);
}

RobotRead CellReader::robot(const Json& value, const std::string& pointer) {
  RobotRead out;
  if (!context_.expectObject(value, pointer)) return out;
  const std::size_t before = context_.errorCount();
  context_.onlyMembers(
      value, pointer,
      {"name", "urdf", "base_link", "tip_link", "base_pose", "home", "hand", "meshes",
       "acceleration_limit", "control_period_s", "joint_positions", "tcp_offset"});
  RobotDescription description;
  if (const Json* name = context_.required(value, pointer, "name")) {
    out.name = context_.identifier(*name, member(pointer, "name"));
    // A result's steps name their arms beside these members.
    if (out.name && (*out.name == "step" || *out.name == "duration_s" || *out.name == "split")) {
      context_.error(member(pointer, "name"),
                     "\"" + *out.name + "\" is reserved: a result's steps use it");
      out.name.reset();
    }
    if (out.name) description.name = *out.name;
  }
  if (const auto urdf = context_.requiredString(value, pointer, "urdf")) {
    // Refused before any XML parser sees it: entities are how XML reads files and expands
    // itself a billion times.
    if (containsIgnoringCase(*urdf, "<!DOCTYPE") || containsIgnoringCase(*urdf, "<!ENTITY")) {
      context_.error(member(pointer, "urdf"), "must not contain a DTD or entity declarations");
    } else {
      description.urdf = *urdf;
    }
  }
  if (const auto base_link = context_.requiredString(value, pointer, "base_link")) {
    description.base_link = *base_link;
  }
  if (const auto tip_link = context_.requiredString(value, pointer, "tip_link")) {
    description.tip_link = *tip_link;
  }
  if (const auto X_WB = geometry_.requiredPose(value, pointer, "base_pose"))
    description.X_WB = *X_WB;
  if (const Json* home = context_.required(value, pointer, "home")) {
    const std::string home_pointer = member(pointer, "home");
    if (context_.expectArray(*home, home_pointer, "joint values")) {
      description.home.resize(static_cast<Eigen::Index>(home->size()));
      for (std::size_t j = 0; j < home->size(); ++j) {
        if (const auto q = context_.number((*home)[j], element(home_pointer, j))) {
          description.home[static_cast<Eigen::Index>(j)] = *q;
        }
      }
    }
  }
  if (const Json* offset = context_.optional(value, "tcp_offset")) {
    if (const auto X_LG = geometry_.pose(*offset, member(pointer, "tcp_offset")))
      description.X_LG = *X_LG;
  }
  if (const Json* hand = context_.optional(value, "hand")) {
    readHand(*hand, member(pointer, "hand"), &description.hand);
  }
  if (const Json* limit = context_.optional(value, "acceleration_limit")) {
    out.acceleration_given = true;
    if (const auto a = context_.positive(*limit, member(pointer, "acceleration_limit"))) {
      description.max_joint_acceleration = *a;
    }
  }
  if (const Json* period = context_.optional(value, "control_period_s")) {
    out.control_period_given = true;
    const std::string period_pointer = member(pointer, "control_period_s");
    if (const auto seconds = context_.positive(*period, period_pointer)) {
      // Points come every kSampleInterval or closer, each on a whole cycle:
      // a cycle longer could not hold them; one under 0.1 ms is no controller's.
      if (*seconds < kMinControlPeriod || *seconds > kSampleInterval) {
        std::ostringstream message;
        message << "must be between " << kMinControlPeriod << " and " << kSampleInterval
                << " s (the time between trajectory points)";
        context_.error(period_pointer, message.str());
      } else {
        description.control_period_s = *seconds;
      }
    }
  }
  if (const Json* meshes = context_.optional(value, "meshes")) {
    readMeshResources(*meshes, member(pointer, "meshes"), &description.meshes);
  }
  if (const Json* held = context_.optional(value, "joint_positions")) {
    const std::string held_pointer = member(pointer, "joint_positions");
    if (context_.expectObject(*held, held_pointer)) {
      for (const auto& item : held->items()) {
        if (const auto q = context_.number(item.value(), member(held_pointer, item.key())))
          description.joint_positions[item.key()] = *q;
      }
    }
  }
  if (context_.errorCount() == before) out.description = std::move(description);
  return out;
}

void CellReader::readHand(const Json& value, const std::string& pointer,
                          std::vector<HandShape>* hand) {
  if (!context_.expectArray(value, pointer, "hand shapes {\"shape\", \"pose\"}")) return;
  if (value.size() > kMaxObjects) {
    context_.error(pointer, "must hold at most " + std::to_string(kMaxObjects) + " shapes");
    return;
  }
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string shape_pointer = element(pointer, i);
    if (!context_.expectObject(value[i], shape_pointer)) continue;
    context_.onlyMembers(value[i], shape_pointer, {"shape", "pose"});
    std::optional<Shape> read_shape;
    if (const Json* s = context_.required(value[i], shape_pointer, "shape")) {
      read_shape = geometry_.shape(*s, member(shape_pointer, "shape"));
    }
    const auto X_TS = geometry_.requiredPose(value[i], shape_pointer, "pose");
    if (read_shape && X_TS) hand->push_back(HandShape{*read_shape, *X_TS});
  }
}

void CellReader::readMeshResources(const Json& value, const std::string& pointer,
                                   std::map<std::string, MeshResource>* meshes) {
  if (!context_.expectObject(value, pointer)) return;
  for (const auto& item : value.items()) {
    const std::string mesh_pointer = member(pointer, item.key());
    if (!context_.expectObject(item.value(), mesh_pointer)) continue;
    context_.onlyMembers(item.value(), mesh_pointer, {"format", "data_base64"});
    MeshResource resource;
    bool ok = true;
    if (const Json* format = context_.required(item.value(), mesh_pointer, "format")) {
      ok = context_.meshFormat(*format, member(mesh_pointer, "format")).has_value() && ok;
      if (format->is_string()) resource.format = format->get<std::string>();
    } else {
      ok = false;
    }
    if (const Json* data = context_.required(item.value(), mesh_pointer, "data_base64")) {
      auto bytes = context_.base64(*data, member(mesh_pointer, "data_base64"));
      ok = bytes.has_value() && ok;
      if (bytes) resource.bytes = std::move(*bytes);
    } else {
      ok = false;
    }
    if (ok) (*meshes)[item.key()] = std::move(resource);
  }
}

void CellReader::readFixed(const Json& value, const std::string& pointer, CellRead* cell) {
  if (!context_.expectArray(value, pointer, "objects")) {
    cell->fixed_ok = false;
    return;
  }
  if (value.size() > kMaxObjects) {
    context_.error(pointer, "must hold at most " + std::to_string(kMaxObjects) + " objects");
    cell->fixed_ok = false;
    return;
  }
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string object_pointer = element(pointer, i);
    ObjectRead read = scene_.object(value[i], object_pointer, /*of_cell=*/true);
    if (read.id) {
      if (const auto it = seen.find(*read.id); it != seen.end()) {
        context_.error(
            member(object_pointer, "id"),
            "duplicate id " + inQuotes(*read.id) + " (also " + element(pointer, it->second) + ")");
        read.object.reset();
      } else {
        seen.emplace(*read.id, i);
        cell->fixed_ids.insert(*read.id);
      }
    }
    if (read.object) {
      cell->fixed.push_back(std::move(*read.object));
    } else {
      cell->fixed_ok = false;
    }
  }
}

namespace {

const char* heldBecause(RobotModel::FrozenRule rule) {
  switch (rule) {
    case RobotModel::FrozenRule::kGiven:
      return " (joint_positions)";
    case RobotModel::FrozenRule::kMimic:
      return " (its <mimic>)";
    case RobotModel::FrozenRule::kOpen:
      return " (prismatic, a finger: open, at its upper limit)";
    case RobotModel::FrozenRule::kZero:
      break;
  }
  return " (0 within its limits)";
}

}  // namespace

void CellReader::buildInlineCell(CellRead* cell, const PlanOptions& options,
                                 const std::set<std::string>& disposal_keys) {
  std::vector<RobotModel> models;
  for (std::size_t i = 0; i < cell->robots.size(); ++i) {
    RobotRead& read = cell->robots[i];
    if (!read.description) continue;
    RobotDescription& description = *read.description;
    const auto disposal = options.disposal.find(description.name);
    if (disposal != options.disposal.end()) {
      description.X_W_disposal = disposal->second;
    } else if (disposal_keys.count(description.name) == 0) {
      context_.warn("/options/disposal",
                    "no disposal pose for robot " + inQuotes(description.name) +
                        ": it releases removed objects at its tip pose at home");
    }
    const std::string robot_pointer = element("/cell/robots", i);
    try {
      models.push_back(loadRobotModel(description, context_.options().mesh));
      const RobotModel& model = models.back();
      // The defaults are a UR controller's: say so where another arm takes them.
      if (!model.universal_robot) {
        const std::string not_ur = "robot " + inQuotes(model.name) +
                                   " is not a UR arm (its chain is not the UR joint layout): ";
        std::ostringstream acceleration, period;
        acceleration << not_ur << "its joints accelerate at up to the UR's default "
                     << kDefaultJointAcceleration << " rad/s²";
        period << not_ur << "its points fall on the UR's " << 1000 * kDefaultControlPeriod
               << " ms control cycle";
        if (!read.acceleration_given)
          context_.warn(member(robot_pointer, "acceleration_limit"), acceleration.str());
        if (!read.control_period_given)
          context_.warn(member(robot_pointer, "control_period_s"), period.str());
      }
      // Say where each joint off the chain is held: the planner poses the
      // fingers there, and a value the cell did not give is our guess.
      for (const RobotModel::FrozenJoint& frozen : models.back().frozen_joints) {
        std::ostringstream message;
        message << "joint " << frozen.name << " is off the chain and held at " << frozen.value
                << heldBecause(frozen.rule);
        context_.warn(frozen.rule == RobotModel::FrozenRule::kGiven
                          ? member(member(robot_pointer, "joint_positions"), frozen.name)
                          : member(robot_pointer, "urdf"),
                      message.str());
      }
    } catch (const MeshImporterBusy&) {
      throw;
    } catch (const RobotModelError& e) {
      context_.error(e.field().empty() ? robot_pointer : member(robot_pointer, e.field()),
                     e.what());
    } catch (const MeshError& e) {
      context_.error(member(robot_pointer, "meshes"), e.what());
    }
  }
  if (cell->robot_count_ok && models.size() == kCellRobots && cell->fixed_ok) {
    auto built = std::make_shared<Cell>();
    built->name = "inline";
    built->robots = std::move(models);
    built->fixed = std::move(cell->fixed);
    cell->cell = std::move(built);
  }
}

}  // namespace reachgraph::api::detail
