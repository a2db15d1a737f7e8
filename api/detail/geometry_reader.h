#pragma once

#include <optional>
#include <string>

#include "api/detail/read_context.h"
#include "planning/geometry/pose.h"
#include "planning/geometry/shape.h"

#include <Eigen/Geometry>

namespace reachgraph::api::detail {

/// Reads the contract's poses and shapes, reporting into the request's context.
class GeometryReader {
 public:
  explicit GeometryReader(ReadContext& context) : context_(context) {}

  std::optional<Pose> pose(const Json& value, const std::string& pointer);
  std::optional<Pose> requiredPose(const Json& object, const std::string& pointer,
                                   const char* name);
  /// Imports a mesh here, so that its faults are the field's errors; throws MeshImporterBusy
  /// when no importer was free in time, since then no field is to blame.
  std::optional<Shape> shape(const Json& value, const std::string& pointer);

 private:
  std::optional<Eigen::Vector3d> position(const Json& value, const std::string& pointer);
  std::optional<Eigen::Quaterniond> orientation(const Json& value, const std::string& pointer);

  ReadContext& context_;
};

}  // namespace reachgraph::api::detail
