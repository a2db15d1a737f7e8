#include "api/request_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "api/base64.h"
#include "api/strict_json.h"
#include "planning/geometry/mesh_loader.h"
#include "planning/robot/builtin_cells.h"
#include "planning/robot/robot_model.h"
#include "planning/scene/grasps.h"

namespace reachgraph::api {

namespace {

using Json = nlohmann::json;

// A given grasp backs off as far as an automatic one before its approach.
const double kPreGraspOffset = AutoGraspOptions{}.pre_grasp_offset;
constexpr double kMaxTimeLimitS = 300.0;
constexpr std::int64_t kMaxGraspsPerObject = 1000;
constexpr std::size_t kMaxIdLength = 64;
constexpr std::size_t kMaxTargets = 2;
constexpr std::size_t kCellRobots = 2;
constexpr double kUnitTolerance = 1e-6;
constexpr double kMinQuaternionNorm = 1e-9;
// Doubles hold every integer up to 2^53 exactly; above that "1e18" may not be the integer meant.
constexpr double kMaxExactInteger = 9007199254740992.0;
// A body of 8 MiB can hold millions of broken elements: list this many, count the rest.
constexpr std::size_t kMaxListed = 200;

std::string member(const std::string& pointer, std::string_view name) {
  return pointer + "/" + escapePointerToken(name);
}

std::string element(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

std::string inQuotes(std::string_view text) {
  return Json(std::string(text)).dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

bool isIdentifier(const std::string& text) {
  if (text.empty() || text.size() > kMaxIdLength) return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
  });
}

bool containsIgnoringCase(const std::string& text, std::string_view needle) {
  const auto it =
      std::search(text.begin(), text.end(), needle.begin(), needle.end(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) ==
               std::tolower(static_cast<unsigned char>(b));
      });
  return it != text.end();
}

// Orders pointers as the document reads: token by token, array indices numerically.
bool pointerLess(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {
    const std::size_t a_end = std::min(a.find('/', i + 1), a.size());
    const std::size_t b_end = std::min(b.find('/', j + 1), b.size());
    const std::string_view ta = std::string_view(a).substr(i, a_end - i);
    const std::string_view tb = std::string_view(b).substr(j, b_end - j);
    if (ta != tb) {
      const auto digits = [](std::string_view t) {
        return t.size() > 1 && std::all_of(t.begin() + 1, t.end(), [](char c) {
                 return std::isdigit(static_cast<unsigned char>(c));
               });
      };
      if (digits(ta) && digits(tb) && ta.size() != tb.size()) return ta.size() < tb.size();
      return ta < tb;
    }
    i = a_end;
    j = b_end;
  }
  return a.size() - i < b.size() - j;
}

// A list of errors or warnings that keeps the first kMaxListed and counts the rest.
class FieldList {
 public:
  void add(std::string pointer, std::string message) {
    ++count_;
    if (fields_.size() < kMaxListed) fields_.push_back({std::move(pointer), std::move(message)});
  }
  std::size_t count() const { return count_; }
  std::vector<FieldError> sorted() const {
    std::vector<FieldError> out = fields_;
    std::stable_sort(out.begin(), out.end(), [](const FieldError& a, const FieldError& b) {
      return pointerLess(a.pointer, b.pointer);
    });
    return out;
  }

 private:
  std::vector<FieldError> fields_;
  std::size_t count_ = 0;
};

// What a request says about an object, even when the object as a whole is broken: the target
// checks need the ids and movability of objects whose shape, say, is wrong.
struct ObjectRead {
  std::optional<SceneObject> object;  ///< set when every member is valid
  std::optional<std::string> id;      ///< set when the id is valid
  std::optional<bool> movable;        ///< set when movable is valid or absent
};

struct RobotRead {
  std::optional<RobotDescription> description;  ///< set when every member is valid
  std::optional<std::string> name;              ///< set when the name is valid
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

class Reader {
 public:
  explicit Reader(const ReadOptions& options) : options_(options) {}

  ReadRequest read(const Json& body) {
    ReadRequest out;
    if (!body.is_object()) {
      error("", "must be an object (a plan request), not " + std::string(body.type_name()));
      fail();
    }
    onlyMembers(body, "", {"cell", "objects", "targets", "options"});

    CellRead cell;
    if (const Json* value = required(body, "", "cell")) cell = readCell(*value, "/cell");

    std::set<std::string> disposal_keys;
    if (const Json* value = optional(body, "options")) {
      readOptions(*value, "/options", cell.robot_names, &out.request.options, &disposal_keys);
    }
    if (cell.is_inline) buildInlineCell(&cell, out.request.options, disposal_keys);
    out.request.cell = cell.cell;

    // id -> (index, movable) of the objects whose id is valid.
    std::map<std::string, std::pair<std::size_t, std::optional<bool>>> ids;
    bool all_ids_known = false;
    if (const Json* value = required(body, "", "objects")) {
      all_ids_known = readObjects(*value, "/objects", cell, &ids, &out.request.objects);
    }
    if (const Json* value = required(body, "", "targets")) {
      readTargets(*value, "/targets", cell, ids, all_ids_known, &out.request.targets);
    }

    if (errors_.count() > 0) fail();
    out.warnings = warnings_.sorted();
    return out;
  }

 private:
  [[noreturn]] void fail() const {
    const std::vector<FieldError> errors = errors_.sorted();
    const std::size_t count = errors_.count();
    std::string detail =
        "the plan request has " + std::to_string(count) + (count == 1 ? " error" : " errors");
    if (!errors.empty()) {
      detail += (count == 1 ? ": " : "; the first: ") +
                (errors.front().pointer.empty() ? std::string("(root)") : errors.front().pointer) +
                ": " + errors.front().message;
    }
    if (count > errors.size()) {
      detail += " (" + std::to_string(errors.size()) + " listed)";
    }
    throw RequestError(RequestError::Kind::kInvalid, detail, errors);
  }

  void error(std::string pointer, std::string message) {
    errors_.add(std::move(pointer), std::move(message));
  }
  void warn(std::string pointer, std::string message) {
    warnings_.add(std::move(pointer), std::move(message));
  }

  // ---- Members and types -------------------------------------------------------------------

  bool expectObject(const Json& value, const std::string& pointer) {
    if (value.is_object()) return true;
    error(pointer, "must be an object, not " + std::string(value.type_name()));
    return false;
  }

  bool expectArray(const Json& value, const std::string& pointer, const std::string& of) {
    if (value.is_array()) return true;
    error(pointer, "must be an array of " + of + ", not " + std::string(value.type_name()));
    return false;
  }

  // Every member not in `allowed` is an error at its own pointer: a misspelled option must
  // never be ignored silently.
  void onlyMembers(const Json& object, const std::string& pointer,
                   std::initializer_list<const char*> allowed) {
    for (const auto& item : object.items()) {
      const bool known = std::any_of(allowed.begin(), allowed.end(),
                                     [&](const char* name) { return item.key() == name; });
      if (known) continue;
      std::string expected;
      for (const char* name : allowed)
        expected += (expected.empty() ? "" : ", ") + std::string(name);
      error(member(pointer, item.key()), "unknown member; expected one of: " + expected);
    }
  }

  const Json* required(const Json& object, const std::string& pointer, const char* name) {
    const auto it = object.find(name);
    if (it != object.end()) return &*it;
    error(member(pointer, name), "is required");
    return nullptr;
  }

  static const Json* optional(const Json& object, const char* name) {
    const auto it = object.find(name);
    return it == object.end() ? nullptr : &*it;
  }

  std::optional<double> number(const Json& value, const std::string& pointer) {
    if (!value.is_number()) {
      error(pointer, "must be a number, not " + std::string(value.type_name()));
      return std::nullopt;
    }
    const double number = value.get<double>();
    if (!std::isfinite(number)) {
      error(pointer, "must be a finite number");
      return std::nullopt;
    }
    return number;
  }

  std::optional<double> positive(const Json& value, const std::string& pointer) {
    const auto read = number(value, pointer);
    if (read && !(*read > 0)) {
      error(pointer, "must be > 0");
      return std::nullopt;
    }
    return read;
  }

  std::optional<double> requiredPositive(const Json& object, const std::string& pointer,
                                         const char* name) {
    const Json* value = required(object, pointer, name);
    return value ? positive(*value, member(pointer, name)) : std::nullopt;
  }

  // An integer in [low, high]. A number written with a fraction or exponent counts when its
  // value is a whole number a double holds exactly (JSON Schema's "integer" says the same).
  std::optional<std::int64_t> integer(const Json& value, const std::string& pointer,
                                      std::int64_t low, std::int64_t high,
                                      const std::string& range) {
    std::int64_t read = 0;
    if (value.is_number_unsigned()) {
      const auto unsigned_value = value.get<std::uint64_t>();
      if (unsigned_value > static_cast<std::uint64_t>(high)) {
        error(pointer, range);
        return std::nullopt;
      }
      read = static_cast<std::int64_t>(unsigned_value);
    } else if (value.is_number_integer()) {
      read = value.get<std::int64_t>();
    } else if (value.is_number_float()) {
      const double d = value.get<double>();
      if (!std::isfinite(d) || std::floor(d) != d) {
        error(pointer, "must be an integer");
        return std::nullopt;
      }
      if (std::fabs(d) > kMaxExactInteger) {
        const bool in_range = d >= static_cast<double>(low) && d < static_cast<double>(high);
        error(pointer,
              in_range ? "must be written as an integer: above 2^53 a double is not exact" : range);
        return std::nullopt;
      }
      read = static_cast<std::int64_t>(d);
    } else {
      error(pointer, "must be an integer, not " + std::string(value.type_name()));
      return std::nullopt;
    }
    if (read < low || read > high) {
      error(pointer, range);
      return std::nullopt;
    }
    return read;
  }

  std::optional<std::string> string(const Json& value, const std::string& pointer,
                                    bool allow_empty = false) {
    if (!value.is_string()) {
      error(pointer, "must be a string, not " + std::string(value.type_name()));
      return std::nullopt;
    }
    const auto& text = value.get_ref<const std::string&>();
    if (text.empty() && !allow_empty) {
      error(pointer, "must not be empty");
      return std::nullopt;
    }
    return text;
  }

  std::optional<std::string> requiredString(const Json& object, const std::string& pointer,
                                            const char* name) {
    const Json* value = required(object, pointer, name);
    return value ? string(*value, member(pointer, name)) : std::nullopt;
  }

  std::optional<std::string> identifier(const Json& value, const std::string& pointer) {
    if (!value.is_string()) {
      error(pointer, "must be a string, not " + std::string(value.type_name()));
      return std::nullopt;
    }
    const auto& text = value.get_ref<const std::string&>();
    if (!isIdentifier(text)) {
      error(pointer, "must be 1 to 64 characters of [A-Za-z0-9_.-]");
      return std::nullopt;
    }
    return text;
  }

  std::optional<std::string> base64(const Json& value, const std::string& pointer) {
    const auto text = string(value, pointer);
    if (!text) return std::nullopt;
    auto bytes = decodeBase64(*text);
    if (!bytes) {
      error(pointer, "is not valid base64 (RFC 4648 alphabet, padded with '=', no whitespace)");
    }
    return bytes;
  }

  std::optional<MeshFormat> meshFormat(const Json& value, const std::string& pointer) {
    MeshFormat format = MeshFormat::kStl;
    if (!value.is_string() || !parseMeshFormat(value.get_ref<const std::string&>(), &format)) {
      error(pointer, "must be one of: stl, obj, ply, dae");
      return std::nullopt;
    }
    return format;
  }

  // ---- Geometry -----------------------------------------------------------------------------

  std::optional<Eigen::Vector3d> position(const Json& value, const std::string& pointer) {
    if (!expectObject(value, pointer)) return std::nullopt;
    onlyMembers(value, pointer, {"x", "y", "z"});
    Eigen::Vector3d out;
    bool ok = true;
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      const Json* coordinate = required(value, pointer, axes[i]);
      const auto read = coordinate ? number(*coordinate, member(pointer, axes[i])) : std::nullopt;
      if (read) {
        out[i] = *read;
      } else {
        ok = false;
      }
    }
    return ok ? std::optional<Eigen::Vector3d>(out) : std::nullopt;
  }

  std::optional<Eigen::Quaterniond> orientation(const Json& value, const std::string& pointer) {
    if (!expectObject(value, pointer)) return std::nullopt;
    onlyMembers(value, pointer, {"x", "y", "z", "w"});
    double xyzw[4] = {0, 0, 0, 1};
    bool ok = true;
    const char* names[] = {"x", "y", "z", "w"};
    for (int i = 0; i < 4; ++i) {
      const Json* component = required(value, pointer, names[i]);
      const auto read = component ? number(*component, member(pointer, names[i])) : std::nullopt;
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
      error(pointer, "the quaternion's length overflows a double");
      return std::nullopt;
    }
    if (norm < kMinQuaternionNorm) {
      error(pointer, "the quaternion's length is below 1e-9: it is no rotation");
      return std::nullopt;
    }
    if (std::fabs(norm - 1.0) > kUnitTolerance) {
      warn(pointer, "the quaternion's length is " + std::to_string(norm) + ", not 1: normalised");
    }
    q.normalize();
    return q;
  }

  std::optional<Pose> pose(const Json& value, const std::string& pointer) {
    if (!expectObject(value, pointer)) return std::nullopt;
    onlyMembers(value, pointer, {"position", "orientation"});
    std::optional<Eigen::Vector3d> translation;
    bool ok = true;
    if (const Json* p = required(value, pointer, "position")) {
      translation = position(*p, member(pointer, "position"));
    }
    ok = ok && translation.has_value();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
    if (const Json* o = optional(value, "orientation")) {
      const auto read = orientation(*o, member(pointer, "orientation"));
      ok = ok && read.has_value();
      if (read) rotation = *read;
    }
    return ok ? std::optional<Pose>(makePose(*translation, rotation)) : std::nullopt;
  }

  std::optional<Pose> requiredPose(const Json& object, const std::string& pointer,
                                   const char* name) {
    const Json* value = required(object, pointer, name);
    return value ? pose(*value, member(pointer, name)) : std::nullopt;
  }

  std::optional<Shape> shape(const Json& value, const std::string& pointer) {
    if (!expectObject(value, pointer)) return std::nullopt;
    // Without a valid type the other members cannot be judged: report the type alone.
    const Json* type = required(value, pointer, "type");
    if (!type) return std::nullopt;
    const std::string type_pointer = member(pointer, "type");
    const std::string name = type->is_string() ? type->get<std::string>() : std::string();
    const std::size_t before = errors_.count();
    if (name == "cylinder") {
      onlyMembers(value, pointer, {"type", "radius", "height"});
      const auto radius = requiredPositive(value, pointer, "radius");
      const auto height = requiredPositive(value, pointer, "height");
      if (errors_.count() != before) return std::nullopt;
      return Cylinder{*radius, *height};
    }
    if (name == "sphere") {
      onlyMembers(value, pointer, {"type", "radius"});
      const auto radius = requiredPositive(value, pointer, "radius");
      if (errors_.count() != before) return std::nullopt;
      return Sphere{*radius};
    }
    if (name == "box") {
      onlyMembers(value, pointer, {"type", "size"});
      const Json* size = required(value, pointer, "size");
      if (!size) return std::nullopt;
      const std::string size_pointer = member(pointer, "size");
      if (!size->is_array() || size->size() != 3) {
        error(size_pointer, "must be an array of exactly 3 numbers > 0");
        return std::nullopt;
      }
      Box box;
      for (std::size_t i = 0; i < 3; ++i) {
        if (const auto edge = positive((*size)[i], element(size_pointer, i))) {
          box.size[static_cast<Eigen::Index>(i)] = *edge;
        }
      }
      if (errors_.count() != before) return std::nullopt;
      return box;
    }
    if (name == "mesh") {
      onlyMembers(value, pointer, {"type", "format", "data_base64", "scale"});
      std::optional<MeshFormat> format;
      if (const Json* f = required(value, pointer, "format")) {
        format = meshFormat(*f, member(pointer, "format"));
      }
      const std::string data_pointer = member(pointer, "data_base64");
      std::optional<std::string> bytes;
      if (const Json* data = required(value, pointer, "data_base64")) {
        bytes = base64(*data, data_pointer);
      }
      std::optional<double> scale = 1.0;
      if (const Json* s = optional(value, "scale")) scale = positive(*s, member(pointer, "scale"));
      if (errors_.count() != before) return std::nullopt;
      try {
        return loadMesh(*bytes, *format, *scale, options_.mesh);
      } catch (const MeshImporterBusy&) {
        throw;  // the request is not judged: no field is to blame
      } catch (const MeshError& e) {
        error(data_pointer, e.what());
        return std::nullopt;
      }
    }
    error(type_pointer, "must be one of: cylinder, box, sphere, mesh");
    return std::nullopt;
  }

  // ---- Objects ------------------------------------------------------------------------------

  // "auto" (nullopt in *grasps) or a list of tip poses in the object frame; false if invalid.
  bool grasps(const Json& value, const std::string& pointer,
              std::optional<std::vector<Grasp>>* grasps) {
    if (value.is_string() && value.get_ref<const std::string&>() == "auto") {
      grasps->reset();
      return true;
    }
    if (!value.is_array()) {
      error(pointer, "must be \"auto\" or an array of grasps {\"pose\"}");
      return false;
    }
    if (value.empty() || value.size() > kMaxGrasps) {
      error(pointer, "must hold 1 to " + std::to_string(kMaxGrasps) + " grasps (or be \"auto\")");
      return false;
    }
    const std::size_t before = errors_.count();
    std::vector<Grasp> list;
    list.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string grasp_pointer = element(pointer, i);
      if (!expectObject(value[i], grasp_pointer)) continue;
      onlyMembers(value[i], grasp_pointer, {"pose"});
      if (const auto X_OG = requiredPose(value[i], grasp_pointer, "pose")) {
        list.push_back(graspWithPreGrasp(*X_OG, kPreGraspOffset));
      }
    }
    if (errors_.count() != before) return false;
    *grasps = std::move(list);
    return true;
  }

  ObjectRead object(const Json& value, const std::string& pointer, bool of_cell) {
    ObjectRead out;
    if (!expectObject(value, pointer)) return out;
    const std::size_t before = errors_.count();
    onlyMembers(value, pointer, {"id", "movable", "shape", "pose", "grasps"});
    if (const Json* id = required(value, pointer, "id"))
      out.id = identifier(*id, member(pointer, "id"));
    out.movable = !of_cell;
    if (const Json* movable = optional(value, "movable")) {
      const std::string movable_pointer = member(pointer, "movable");
      if (!movable->is_boolean()) {
        error(movable_pointer, "must be true or false");
        out.movable.reset();
      } else if (of_cell && movable->get<bool>()) {
        error(movable_pointer, "must be false (or absent): a cell's objects are fixed");
      } else {
        out.movable = movable->get<bool>();
      }
    }
    std::optional<Shape> read_shape;
    if (const Json* s = required(value, pointer, "shape"))
      read_shape = shape(*s, member(pointer, "shape"));
    const auto X_WO = requiredPose(value, pointer, "pose");
    std::optional<std::vector<Grasp>> read_grasps;
    if (const Json* g = optional(value, "grasps"))
      grasps(*g, member(pointer, "grasps"), &read_grasps);
    if (errors_.count() == before) {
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

  // Reads /objects; true when every element's id could be read (so "no such id" is certain).
  bool readObjects(const Json& value, const std::string& pointer, const CellRead& cell,
                   std::map<std::string, std::pair<std::size_t, std::optional<bool>>>* ids,
                   std::vector<SceneObject>* objects) {
    if (!expectArray(value, pointer, "objects")) return false;
    if (value.size() > kMaxObjects) {
      error(pointer, "must hold at most " + std::to_string(kMaxObjects) + " objects");
      return false;
    }
    bool all_ids_known = true;
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string object_pointer = element(pointer, i);
      ObjectRead read = object(value[i], object_pointer, /*of_cell=*/false);
      if (!read.id) {
        all_ids_known = false;
      } else if (cell.fixed_ids.count(*read.id) > 0) {
        error(member(object_pointer, "id"),
              inQuotes(*read.id) + " is the id of a fixed object of the cell");
      } else if (const auto it = ids->find(*read.id); it != ids->end()) {
        error(member(object_pointer, "id"), "duplicate id " + inQuotes(*read.id) + " (also " +
                                                element(pointer, it->second.first) + ")");
      } else {
        ids->emplace(*read.id, std::make_pair(i, read.movable));
      }
      if (read.object) objects->push_back(std::move(*read.object));
    }
    return all_ids_known;
  }

  // ---- Targets ------------------------------------------------------------------------------

  void readTargets(const Json& value, const std::string& pointer, const CellRead& cell,
                   const std::map<std::string, std::pair<std::size_t, std::optional<bool>>>& ids,
                   bool all_ids_known, std::vector<Target>* targets) {
    if (!expectArray(value, pointer, "1 or 2 targets")) return;
    if (value.empty() || value.size() > kMaxTargets) {
      error(pointer, "must hold 1 or 2 targets (each arm ends holding at most one), not " +
                         std::to_string(value.size()));
    }
    std::map<std::string, std::size_t> target_of_object;
    std::map<std::string, std::size_t> target_of_robot;
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string target_pointer = element(pointer, i);
      const Json& item = value[i];
      if (!expectObject(item, target_pointer)) continue;
      const std::size_t before = errors_.count();
      onlyMembers(item, target_pointer, {"object", "robot"});
      Target target;
      const std::string object_pointer = member(target_pointer, "object");
      if (const auto id = requiredString(item, target_pointer, "object")) {
        target.object = *id;
        const auto it = ids.find(*id);
        if (cell.fixed_ids.count(*id) > 0) {
          error(object_pointer,
                inQuotes(*id) + " is a fixed object of the cell, not a movable object");
        } else if (it == ids.end()) {
          if (all_ids_known)
            error(object_pointer, "no object with id " + inQuotes(*id) + " in /objects");
        } else if (it->second.second.has_value() && !*it->second.second) {
          error(object_pointer,
                inQuotes(*id) + " is fixed (movable: false); a target must be movable");
        }
        if (const auto seen = target_of_object.find(*id); seen != target_of_object.end()) {
          error(object_pointer,
                inQuotes(*id) + " is already the target " + element(pointer, seen->second));
        } else {
          target_of_object.emplace(*id, i);
        }
      }
      if (const Json* robot = optional(item, "robot")) {
        const std::string robot_pointer = member(target_pointer, "robot");
        if (const auto name = string(*robot, robot_pointer)) {
          target.robot = *name;
          const auto& names = cell.robot_names;
          if (names && std::find(names->begin(), names->end(), *name) == names->end()) {
            error(robot_pointer, "no robot named " + inQuotes(*name) +
                                     " in the cell (its robots: " + joined(*names) + ")");
          } else if (const auto seen = target_of_robot.find(*name); seen != target_of_robot.end()) {
            error(robot_pointer, element(pointer, seen->second) + " names robot " +
                                     inQuotes(*name) +
                                     " too: each arm ends holding at most one object");
          } else {
            target_of_robot.emplace(*name, i);
          }
        }
      }
      if (errors_.count() == before) targets->push_back(std::move(target));
    }
  }

  // ---- Options ------------------------------------------------------------------------------

  void readOptions(const Json& value, const std::string& pointer,
                   const std::optional<std::vector<std::string>>& robot_names, PlanOptions* options,
                   std::set<std::string>* disposal_keys) {
    if (!expectObject(value, pointer)) return;
    onlyMembers(
        value, pointer,
        {"seed", "time_limit_s", "planner", "grasps_per_object", "disposal", "alternatives"});
    if (const Json* alternatives = optional(value, "alternatives")) {
      if (alternatives->is_boolean()) {
        options->alternatives = alternatives->get<bool>();
      } else {
        error(member(pointer, "alternatives"), "must be true or false");
      }
    }
    if (const Json* seed = optional(value, "seed")) {
      if (const auto read =
              integer(*seed, member(pointer, "seed"), 0, std::numeric_limits<std::int64_t>::max(),
                      "must be an integer >= 0 and below 2^63")) {
        options->seed = static_cast<std::uint64_t>(*read);
      }
    }
    if (const Json* limit = optional(value, "time_limit_s")) {
      const std::string limit_pointer = member(pointer, "time_limit_s");
      if (const auto read = number(*limit, limit_pointer)) {
        if (*read > 0 && *read <= kMaxTimeLimitS) {
          options->time_limit_s = *read;
        } else {
          error(limit_pointer, "must be > 0 and <= 300");
        }
      }
    }
    if (const Json* planner = optional(value, "planner")) {
      const std::string planner_pointer = member(pointer, "planner");
      const std::string name = planner->is_string() ? planner->get<std::string>() : std::string();
      if (name == "min_removal") {
        options->planner = PlannerKind::kMinRemoval;
      } else if (name == "rrt_connect") {
        options->planner = PlannerKind::kRrtConnect;
      } else {
        error(planner_pointer, "must be \"min_removal\" or \"rrt_connect\"");
      }
    }
    if (const Json* count = optional(value, "grasps_per_object")) {
      if (const auto read = integer(*count, member(pointer, "grasps_per_object"), 1,
                                    kMaxGraspsPerObject, "must be an integer from 1 to 1000")) {
        options->grasps_per_object = static_cast<int>(*read);
      }
    }
    if (const Json* disposal = optional(value, "disposal")) {
      const std::string disposal_pointer = member(pointer, "disposal");
      if (!expectObject(*disposal, disposal_pointer)) return;
      for (const auto& item : disposal->items()) {
        const std::string robot_pointer = member(disposal_pointer, item.key());
        disposal_keys->insert(item.key());
        if (robot_names &&
            std::find(robot_names->begin(), robot_names->end(), item.key()) == robot_names->end()) {
          error(robot_pointer, "no robot named " + inQuotes(item.key()) +
                                   " in the cell (its robots: " + joined(*robot_names) + ")");
          continue;
        }
        if (const auto X_W_disposal = pose(item.value(), robot_pointer)) {
          options->disposal[item.key()] = *X_W_disposal;
        }
      }
    }
  }

  // ---- Cells --------------------------------------------------------------------------------

  CellRead readCell(const Json& value, const std::string& pointer) {
    CellRead out;
    if (value.is_string()) {
      const auto& name = value.get_ref<const std::string&>();
      out.cell = builtinCell(name);
      if (!out.cell) {
        error(pointer, "no built-in cell named " + inQuotes(name) +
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
      error(pointer,
            "must be a built-in cell's name or an inline cell {\"robots\", \"fixed\"}, not " +
                std::string(value.type_name()));
      return out;
    }
    out.is_inline = true;
    onlyMembers(value, pointer, {"robots", "fixed"});
    if (const Json* robots = required(value, pointer, "robots")) {
      readRobots(*robots, member(pointer, "robots"), &out);
    }
    if (const Json* fixed = optional(value, "fixed"))
      readFixed(*fixed, member(pointer, "fixed"), &out);
    return out;
  }

  void readRobots(const Json& value, const std::string& pointer, CellRead* cell) {
    if (!expectArray(value, pointer, "2 robots")) return;
    if (value.size() != kCellRobots) {
      error(pointer, "must hold exactly 2 robots, not " + std::to_string(value.size()));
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
          error(member(robot_pointer, "name"), "duplicate robot name " + inQuotes(*read.name));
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

  RobotRead robot(const Json& value, const std::string& pointer) {
    RobotRead out;
    if (!expectObject(value, pointer)) return out;
    const std::size_t before = errors_.count();
    onlyMembers(value, pointer,
                {"name", "urdf", "base_link", "tip_link", "base_pose", "home", "hand", "meshes",
                 "acceleration_limit"});
    RobotDescription description;
    if (const Json* name = required(value, pointer, "name")) {
      out.name = identifier(*name, member(pointer, "name"));
      // A result's steps name their arms beside these members.
      if (out.name && (*out.name == "step" || *out.name == "duration_s" || *out.name == "split")) {
        error(member(pointer, "name"),
              "\"" + *out.name + "\" is reserved: a result's steps use it");
        out.name.reset();
      }
      if (out.name) description.name = *out.name;
    }
    if (const auto urdf = requiredString(value, pointer, "urdf")) {
      // Refused before any XML parser sees it: entities are how XML reads files and expands
      // itself a billion times.
      if (containsIgnoringCase(*urdf, "<!DOCTYPE") || containsIgnoringCase(*urdf, "<!ENTITY")) {
        error(member(pointer, "urdf"), "must not contain a DTD or entity declarations");
      } else {
        description.urdf = *urdf;
      }
    }
    if (const auto base_link = requiredString(value, pointer, "base_link")) {
      description.base_link = *base_link;
    }
    if (const auto tip_link = requiredString(value, pointer, "tip_link")) {
      description.tip_link = *tip_link;
    }
    if (const auto X_WB = requiredPose(value, pointer, "base_pose")) description.X_WB = *X_WB;
    if (const Json* home = required(value, pointer, "home")) {
      const std::string home_pointer = member(pointer, "home");
      if (expectArray(*home, home_pointer, "joint values")) {
        description.home.resize(static_cast<Eigen::Index>(home->size()));
        for (std::size_t j = 0; j < home->size(); ++j) {
          if (const auto q = number((*home)[j], element(home_pointer, j))) {
            description.home[static_cast<Eigen::Index>(j)] = *q;
          }
        }
      }
    }
    if (const Json* hand = optional(value, "hand")) {
      readHand(*hand, member(pointer, "hand"), &description.hand);
    }
    if (const Json* limit = optional(value, "acceleration_limit")) {
      if (const auto a = positive(*limit, member(pointer, "acceleration_limit"))) {
        description.max_joint_acceleration = *a;
      }
    }
    if (const Json* meshes = optional(value, "meshes")) {
      readMeshResources(*meshes, member(pointer, "meshes"), &description.meshes);
    }
    if (errors_.count() == before) out.description = std::move(description);
    return out;
  }

  void readHand(const Json& value, const std::string& pointer, std::vector<HandShape>* hand) {
    if (!expectArray(value, pointer, "hand shapes {\"shape\", \"pose\"}")) return;
    if (value.size() > kMaxObjects) {
      error(pointer, "must hold at most " + std::to_string(kMaxObjects) + " shapes");
      return;
    }
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string shape_pointer = element(pointer, i);
      if (!expectObject(value[i], shape_pointer)) continue;
      onlyMembers(value[i], shape_pointer, {"shape", "pose"});
      std::optional<Shape> read_shape;
      if (const Json* s = required(value[i], shape_pointer, "shape")) {
        read_shape = shape(*s, member(shape_pointer, "shape"));
      }
      const auto X_TS = requiredPose(value[i], shape_pointer, "pose");
      if (read_shape && X_TS) hand->push_back(HandShape{*read_shape, *X_TS});
    }
  }

  void readMeshResources(const Json& value, const std::string& pointer,
                         std::map<std::string, MeshResource>* meshes) {
    if (!expectObject(value, pointer)) return;
    for (const auto& item : value.items()) {
      const std::string mesh_pointer = member(pointer, item.key());
      if (!expectObject(item.value(), mesh_pointer)) continue;
      onlyMembers(item.value(), mesh_pointer, {"format", "data_base64"});
      MeshResource resource;
      bool ok = true;
      if (const Json* format = required(item.value(), mesh_pointer, "format")) {
        ok = meshFormat(*format, member(mesh_pointer, "format")).has_value() && ok;
        if (format->is_string()) resource.format = format->get<std::string>();
      } else {
        ok = false;
      }
      if (const Json* data = required(item.value(), mesh_pointer, "data_base64")) {
        auto bytes = base64(*data, member(mesh_pointer, "data_base64"));
        ok = bytes.has_value() && ok;
        if (bytes) resource.bytes = std::move(*bytes);
      } else {
        ok = false;
      }
      if (ok) (*meshes)[item.key()] = std::move(resource);
    }
  }

  void readFixed(const Json& value, const std::string& pointer, CellRead* cell) {
    if (!expectArray(value, pointer, "objects")) {
      cell->fixed_ok = false;
      return;
    }
    if (value.size() > kMaxObjects) {
      error(pointer, "must hold at most " + std::to_string(kMaxObjects) + " objects");
      cell->fixed_ok = false;
      return;
    }
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string object_pointer = element(pointer, i);
      ObjectRead read = object(value[i], object_pointer, /*of_cell=*/true);
      if (read.id) {
        if (const auto it = seen.find(*read.id); it != seen.end()) {
          error(member(object_pointer, "id"), "duplicate id " + inQuotes(*read.id) + " (also " +
                                                  element(pointer, it->second) + ")");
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

  // Builds each inline robot whose description is valid, so that URDF problems are reported
  // with the rest; the cell exists only when both robots and every fixed object are good.
  void buildInlineCell(CellRead* cell, const PlanOptions& options,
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
        warn("/options/disposal", "no disposal pose for robot " + inQuotes(description.name) +
                                      ": it releases removed objects at its tip pose at home");
      }
      const std::string robot_pointer = element("/cell/robots", i);
      try {
        models.push_back(loadRobotModel(description, options_.mesh));
      } catch (const MeshImporterBusy&) {
        throw;
      } catch (const RobotModelError& e) {
        error(e.field().empty() ? robot_pointer : member(robot_pointer, e.field()), e.what());
      } catch (const MeshError& e) {
        error(member(robot_pointer, "meshes"), e.what());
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

  const ReadOptions& options_;
  FieldList errors_;
  FieldList warnings_;
};

}  // namespace

ReadRequest readPlanRequest(const nlohmann::json& body, const ReadOptions& options) {
  try {
    return Reader(options).read(body);
  } catch (const MeshImporterBusy& busy) {
    throw RequestError(RequestError::Kind::kBusy, busy.what());
  }
}

ReadRequest parsePlanRequest(std::string_view text, const ReadOptions& options) {
  nlohmann::json body;
  try {
    body = parseStrictJson(text);
  } catch (const JsonSyntaxError& e) {
    throw RequestError(RequestError::Kind::kSyntax, e.what());
  }
  return readPlanRequest(body, options);
}

}  // namespace reachgraph::api
