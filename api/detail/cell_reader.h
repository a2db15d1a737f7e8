#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "api/detail/geometry_reader.h"
#include "api/detail/read_context.h"
#include "api/detail/scene_reader.h"
#include "planning/plan_request.h"
#include "planning/robot/cell.h"
#include "planning/robot/robot_model.h"
#include "planning/scene/scene_object.h"

namespace reachgraph::api::detail {

struct RobotRead {
  std::optional<RobotDescription> description;  ///< set when every member is valid
  std::optional<std::string> name;              ///< set when the name is valid
  /// Whether the cell gave these: a robot that is not a UR is warned that
  /// the UR's defaults stand in for what it left out.
  bool acceleration_given = false;
  bool control_period_given = false;
};

struct CellRead {
  std::shared_ptr<const Cell> cell;  ///< a built-in cell, or the inline cell once built
  bool is_inline = false;
  /// The robots' names when all of them are known; nullopt skips the checks that need them.
  std::optional<std::vector<std::string>> robot_names;
  std::set<std::string> fixed_ids;  ///< the valid ids of the cell's fixed objects
  std::vector<RobotRead> robots;    ///< an inline cell's robots, in request order
  bool robot_count_ok = false;
  std::vector<SceneObject> fixed;  ///< an inline cell's fixed objects
  bool fixed_ok = true;
};

/// Reads /cell: a built-in cell's name, or an inline cell, whose robots are built only once the
/// options have said where each one disposes of what it removes.
class CellReader {
 public:
  CellReader(ReadContext& context, GeometryReader& geometry, SceneReader& scene)
      : context_(context), geometry_(geometry), scene_(scene) {}

  CellRead readCell(const Json& value, const std::string& pointer);

  /// Builds each inline robot whose description is valid, so that URDF problems are reported
  /// with the rest; the cell exists only when both robots and every fixed object are good.
  void buildInlineCell(CellRead* cell, const PlanOptions& options,
                       const std::set<std::string>& disposal_keys);

 private:
  void readRobots(const Json& value, const std::string& pointer, CellRead* cell);
  RobotRead robot(const Json& value, const std::string& pointer);
  void readHand(const Json& value, const std::string& pointer, std::vector<HandShape>* hand);
  void readMeshResources(const Json& value, const std::string& pointer,
                         std::map<std::string, MeshResource>* meshes);
  void readFixed(const Json& value, const std::string& pointer, CellRead* cell);

  ReadContext& context_;
  GeometryReader& geometry_;
  SceneReader& scene_;  ///< reads the fixed objects as a request's objects are read
};

}  // namespace reachgraph::api::detail
