#include "api/detail/geometry_reader.h"

#include <cmath>
#include <cstddef>

#include "planning/geometry/mesh_loader.h"

namespace reachgraph::api::detail {

namespace {

constexpr double kUnitTolerance = 1e-6;
constexpr double kMinQuaternionNorm = 1e-9;

}  // namespace

std::optional<Eigen::Vector3d> GeometryReader::position(const Json& value,
                                                        const std::string& pointer) {
  if (!context_.expectObject(value, pointer)) return std::nullopt;
  context_.onlyMembers(value, pointer, {"x", "y", "z"});
  Eigen::Vector3d out;
  bool ok = true;
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const Json* coordinate = context_.required(value, pointer, axes[i]);
    const auto read =
        coordinate ? context_.number(*coordinate, member(pointer, axes[i])) : std::nullopt;
    if (read) {
      out[i] = *read;
    } else {
      ok = false;
    }
  }
  return ok ? std::optional<Eigen::Vector3d>(out) : std::nullopt;
}

std::optional<Eigen::Quaterniond> GeometryReader::orientation(const Json& value,
                                                              const std::string& pointer) {
  if (!context_.expectObject(value, pointer)) return std::nullopt;
  context_.onlyMembers(value, pointer, {"x", "y", "z", "w"});
  double xyzw[4] = {0, 0, 0, 1};
  bool ok = true;
  const char* names[] = {"x", "y", "z", "w"};
  for (int i = 0; i < 4; ++i) {
    const Json* component = context_.required(value, pointer, names[i]);
    const auto read =
        component ? context_.number(*component, member(pointer, names[i])) : std::nullopt;
    if (read) {
      xyzw[i] = *read;
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  Eigen::Quaterniond q(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
  const double norm = q.norm();
  if (!std::isfinite(norm)) {
    context_.error(pointer, "the quaternion's length overflows a double");
    return std::nullopt;
  }
  if (norm < kMinQuaternionNorm) {
    context_.error(pointer, "the quaternion's length is below 1e-9: it is no rotation");
    return std::nullopt;
  }
  if (std::fabs(norm - 1.0) > kUnitTolerance) {
    context_.warn(pointer,
                  "the quaternion's length is " + std::to_string(norm) + ", not 1: normalised");
  }
  q.normalize();
  return q;
}

std::optional<Pose> GeometryReader::pose(const Json& value, const std::string& pointer) {
  if (!context_.expectObject(value, pointer)) return std::nullopt;
  context_.onlyMembers(value, pointer, {"position", "orientation"});
  std::optional<Eigen::Vector3d> translation;
  bool ok = true;
  if (const Json* p = context_.required(value, pointer, "position")) {
    translation = position(*p, member(pointer, "position"));
  }
  ok = ok && translation.has_value();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  if (const Json* o = context_.optional(value, "orientation")) {
    const auto read = orientation(*o, member(pointer, "orientation"));
    ok = ok && read.has_value();
    if (read) rotation = *read;
  }
  return ok ? std::optional<Pose>(makePose(*translation, rotation)) : std::nullopt;
}

std::optional<Pose> GeometryReader::requiredPose(const Json& object, const std::string& pointer,
                                                 const char* name) {
  const Json* value = context_.required(object, pointer, name);
  return value ? pose(*value, member(pointer, name)) : std::nullopt;
}

std::optional<Shape> GeometryReader::shape(const Json& value, const std::string& pointer) {
  if (!context_.expectObject(value, pointer)) return std::nullopt;
  // Without a valid type the other members cannot be judged: report the type alone.
  const Json* type = context_.required(value, pointer, "type");
  if (!type) return std::nullopt;
  const std::string type_pointer = member(pointer, "type");
  const std::string name = type->is_string() ? type->get<std::string>() : std::string();
  const std::size_t before = context_.errorCount();
  if (name == "cylinder") {
    context_.onlyMembers(value, pointer, {"type", "radius", "height"});
    const auto radius = context_.requiredPositive(value, pointer, "radius");
    const auto height = context_.requiredPositive(value, pointer, "height");
    if (context_.errorCount() != before) return std::nullopt;
    return Cylinder{*radius, *height};
  }
  if (name == "sphere") {
    context_.onlyMembers(value, pointer, {"type", "radius"});
    const auto radius = context_.requiredPositive(value, pointer, "radius");
    if (context_.errorCount() != before) return std::nullopt;
    return Sphere{*radius};
  }
  if (name == "box") {
    context_.onlyMembers(value, pointer, {"type", "size"});
    const Json* size = context_.required(value, pointer, "size");
    if (!size) return std::nullopt;
    const std::string size_pointer = member(pointer, "size");
    if (!size->is_array() || size->size() != 3) {
      context_.error(size_pointer, "must be an array of exactly 3 numbers > 0");
      return std::nullopt;
    }
    Box box;
    for (std::size_t i = 0; i < 3; ++i) {
      if (const auto edge = context_.positive((*size)[i], element(size_pointer, i))) {
        box.size[static_cast<Eigen::Index>(i)] = *edge;
      }
    }
    if (context_.errorCount() != before) return std::nullopt;
    return box;
  }
  if (name == "mesh") {
    context_.onlyMembers(value, pointer, {"type", "format", "data_base64", "scale"});
    std::optional<MeshFormat> format;
    if (const Json* f = context_.required(value, pointer, "format")) {
      format = context_.meshFormat(*f, member(pointer, "format"));
    }
    const std::string data_pointer = member(pointer, "data_base64");
    std::optional<std::string> bytes;
    if (const Json* data = context_.required(value, pointer, "data_base64")) {
      bytes = context_.base64(*data, data_pointer);
    }
    std::optional<double> scale = 1.0;
    if (const Json* s = context_.optional(value, "scale"))
      scale = context_.positive(*s, member(pointer, "scale"));
    if (context_.errorCount() != before) return std::nullopt;
    try {
      return loadMesh(*bytes, *format, *scale, context_.options().mesh);
    } catch (const MeshImporterBusy&) {
      throw;  // the request is not judged: no field is to blame
    } catch (const MeshError& e) {
      context_.error(data_pointer, e.what());
      return std::nullopt;
    }
  }
  context_.error(type_pointer, "must be one of: cylinder, box, sphere, mesh");
  return std::nullopt;
}

}  // namespace reachgraph::api::detail
