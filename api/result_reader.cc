#include "api/result_reader.h"

#include <cmath>
#include <string>
#include <vector>

#include "api/request_error.h"

namespace reachgraph::api {

namespace {

using Json = nlohmann::json;

class PlanReader {
 public:
  explicit PlanReader(const PlanRequest& request) : request_(request) {}

  ExecutablePlan read(const Json& result) {
    ExecutablePlan plan;
    if (!result.is_object()) return fail("", "must be a result document (an object)"), plan;
    const auto sequence = result.find("sequence");
    if (sequence == result.end() || !sequence->is_array())
      return fail("/sequence", "must be an array of steps"), plan;
    for (std::size_t s = 0; s < sequence->size(); ++s)
      plan.steps.push_back(step((*sequence)[s], "/sequence/" + std::to_string(s)));
    if (!errors_.empty())
      throw RequestError(RequestError::Kind::kInvalid, "the result's sequence is malformed",
                         errors_);
    return plan;
  }

 private:
  void fail(const std::string& pointer, const std::string& message) {
    errors_.push_back({pointer, message});
  }

  std::optional<double> number(const Json& value, const std::string& pointer) {
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
      fail(pointer, "must be a finite number");
      return std::nullopt;
    }
    return value.get<double>();
  }

  PlanStep step(const Json& value, const std::string& pointer) {
    PlanStep out;
    const Cell& cell = *request_.cell;
    out.arms.resize(cell.robots.size());
    if (!value.is_object()) return fail(pointer, "must be an object"), out;
    for (const auto& [key, member] : value.items()) {
      const std::string at = pointer + "/" + escapePointerToken(key);
      if (key == "step") continue;
      if (key == "duration_s") {
        if (const auto d = number(member, at)) out.duration_s = *d;
        continue;
      }
      if (key == "split") {
        if (!member.is_boolean())
          fail(at, "must be true or false");
        else
          out.split = member.get<bool>();
        continue;
      }
      const int robot = cell.robotIndex(key);
      if (robot < 0) {
        fail(at, "is not a robot of the cell");
        continue;
      }
      if (!member.is_null()) out.arms[robot] = action(member, at, robot);
    }
    return out;
  }

  ArmAction action(const Json& value, const std::string& pointer, int robot) {
    ArmAction out;
    if (!value.is_object()) return fail(pointer, "must be an action object or null"), out;
    const auto kind = value.find("action");
    if (kind == value.end() || !kind->is_string() ||
        (*kind != "remove" && *kind != "grasp" && *kind != "deliver")) {
      fail(pointer + "/action", "must be \"remove\", \"grasp\" or \"deliver\"");
    } else {
      out.kind = *kind == "grasp"     ? ActionKind::kGrasp
                 : *kind == "deliver" ? ActionKind::kDeliver
                                      : ActionKind::kRemove;
    }
    const auto object = value.find("object");
    if (object == value.end() || !object->is_string() ||
        request_.objectIndex(object->get<std::string>()) < 0) {
      fail(pointer + "/object", "must name an object of the request");
    } else {
      out.object = request_.objectIndex(object->get<std::string>());
    }
    const auto grasp = value.find("grasp");
    if (grasp == value.end() || !grasp->is_number_integer() || grasp->get<long long>() < 0 ||
        grasp->get<long long>() > 1000000)
      fail(pointer + "/grasp", "must be an integer >= 0: an index into the object's grasps");
    else
      out.grasp = static_cast<int>(grasp->get<long long>());
    if (const auto cleared = value.find("obstacles_cleared");
        cleared != value.end() && cleared->is_array()) {
      for (const Json& id : *cleared)
        if (id.is_string() && request_.objectIndex(id.get<std::string>()) >= 0)
          out.obstacles_cleared.push_back(request_.objectIndex(id.get<std::string>()));
    }
    const auto trajectory = value.find("trajectory");
    if (trajectory == value.end() || !trajectory->is_object()) {
      fail(pointer + "/trajectory", "must be an object with joint_names and segments");
      return out;
    }
    const std::vector<std::string> names = request_.cell->robots[robot].jointNames();
    const auto joint_names = trajectory->find("joint_names");
    if (joint_names == trajectory->end() || *joint_names != Json(names))
      fail(pointer + "/trajectory/joint_names", "must be the robot's joints, in chain order");
    const auto segments = trajectory->find("segments");
    if (segments == trajectory->end() || !segments->is_array()) {
      fail(pointer + "/trajectory/segments", "must be an array");
      return out;
    }
    for (std::size_t i = 0; i < segments->size(); ++i)
      out.segments.push_back(segment(
          (*segments)[i], pointer + "/trajectory/segments/" + std::to_string(i), names.size()));
    return out;
  }

  TrajectorySegment segment(const Json& value, const std::string& pointer, std::size_t dof) {
    TrajectorySegment out;
    if (!value.is_object()) return fail(pointer, "must be an object"), out;
    const auto kind = value.find("kind");
    const auto parsed =
        kind != value.end() && kind->is_string() ? segmentKindFromName(*kind) : std::nullopt;
    if (!parsed)
      fail(pointer + "/kind", "must be approach, grasp, lift, transport, release or retreat");
    else
      out.kind = *parsed;
    const auto points = value.find("points");
    if (points == value.end() || !points->is_array())
      return fail(pointer + "/points", "must be an array"), out;
    for (std::size_t i = 0; i < points->size(); ++i) {
      const std::string at = pointer + "/points/" + std::to_string(i);
      const Json& point = (*points)[i];
      const auto t = point.is_object() ? point.find("t") : point.end();
      const auto q = point.is_object() ? point.find("q") : point.end();
      if (!point.is_object() || t == point.end() || q == point.end() || !q->is_array() ||
          q->size() != dof) {
        fail(at, "must be {\"t\", \"q\"} with " + std::to_string(dof) + " joint values");
        continue;
      }
      TrajectoryPoint read;
      if (const auto time = number(*t, at + "/t")) read.t = *time;
      read.q.resize(static_cast<Eigen::Index>(dof));
      for (std::size_t j = 0; j < dof; ++j)
        if (const auto value_j = number((*q)[j], at + "/q/" + std::to_string(j)))
          read.q[static_cast<Eigen::Index>(j)] = *value_j;
      out.points.push_back(std::move(read));
    }
    return out;
  }

  const PlanRequest& request_;
  std::vector<FieldError> errors_;
};

}  // namespace

ExecutablePlan readExecutablePlan(const Json& result, const PlanRequest& request) {
  return PlanReader(request).read(result);
}

}  // namespace reachgraph::api
