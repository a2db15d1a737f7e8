#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "api/detail/geometry_reader.h"
#include "api/detail/read_context.h"
#include "planning/plan_request.h"
#include "planning/scene/scene_object.h"

namespace reachgraph::api::detail {

/// id -> (index, movable) of the objects whose id is valid.
using ObjectIds = std::map<std::string, std::pair<std::size_t, std::optional<bool>>>;

/// What a request says about an object, even when the object as a whole is broken: the target
/// checks need the ids and movability of objects whose shape, say, is wrong.
struct ObjectRead {
  std::optional<SceneObject> object;  ///< set when every member is valid
  std::optional<std::string> id;      ///< set when the id is valid
  std::optional<bool> movable;        ///< set when movable is valid or absent
};

/// Reads a request's objects, targets and options, checked against what is known of its cell:
/// the ids of its fixed objects and, when all of them are known, its robots' names.
class SceneReader {
 public:
  SceneReader(ReadContext& context, GeometryReader& geometry)
      : context_(context), geometry_(geometry) {}

  /// An object of /objects, or with `of_cell` a fixed object of an inline cell.
  ObjectRead object(const Json& value, const std::string& pointer, bool of_cell);

  /// Reads /objects; true when every element's id could be read (so "no such id" is certain).
  bool readObjects(const Json& value, const std::string& pointer,
                   const std::set<std::string>& fixed_ids, ObjectIds* ids,
                   std::vector<SceneObject>* objects);

  void readTargets(const Json& value, const std::string& pointer,
                   const std::set<std::string>& fixed_ids,
                   const std::optional<std::vector<std::string>>& robot_names, const ObjectIds& ids,
                   bool all_ids_known, std::vector<Target>* targets);

  /// `disposal_keys` gets every robot name the disposal member names, valid or not: a robot
  /// named there with a broken pose is not also warned of having none.
  void readOptions(const Json& value, const std::string& pointer,
                   const std::optional<std::vector<std::string>>& robot_names, PlanOptions* options,
                   std::set<std::string>* disposal_keys);

 private:
  // "auto" (nullopt in *grasps) or a list of tip poses in the object frame; false if invalid.
  bool grasps(const Json& value, const std::string& pointer,
              std::optional<std::vector<Grasp>>* grasps);

  ReadContext& context_;
  GeometryReader& geometry_;
};

}  // namespace reachgraph::api::detail
