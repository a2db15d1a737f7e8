#include "api/cell_writer.h"

#include <algorithm>

#include "api/scene_json.h"
#include "planning/robot/builtin_cells.h"

namespace reachgraph::api {

namespace {

nlohmann::json robotJson(const RobotModel& robot, bool include_urdf) {
  nlohmann::json joints = nlohmann::json::array();
  for (const ChainJoint& joint : robot.chain.joints()) {
    joints.push_back({
        {"name", joint.name},
        {"type", joint.type == JointType::kPrismatic ? "prismatic" : "revolute"},
        {"lower", numberJson(joint.lower)},
        {"upper", numberJson(joint.upper)},
        {"velocity", numberJson(joint.velocity)},
    });
  }
  const auto hand_bodies = std::count_if(robot.bodies.begin(), robot.bodies.end(),
                                         [](const CollisionBody& body) { return body.is_hand; });
  nlohmann::json out = {
      {"name", robot.name},
      {"base_link", robot.base_link},
      {"tip_link", robot.tip_link},
      {"joint_names", robot.jointNames()},
      {"joints", std::move(joints)},
      {"base_pose", poseJson(robot.X_WB)},
      {"home", vectorJson(robot.home)},
      {"disposal_pose", poseJson(robot.X_W_disposal)},
      {"acceleration_limit", numberJson(robot.max_joint_acceleration)},
      {"control_period_s", numberJson(robot.control_period_s)},
      {"universal_robot", robot.universal_robot},
      {"collision_bodies", robot.bodies.size()},
      {"hand_bodies", hand_bodies},
  };
  if (include_urdf) {
    out["urdf"] = robot.urdf;
    // The hand is not in the URDF: its shapes in the tip link's frame, for
    // a viewer to draw it where the planner sees it.
    nlohmann::json hand = nlohmann::json::array();
    const Pose X_TF = robot.chain.tipOffset().inverse();
    for (const CollisionBody& body : robot.bodies) {
      if (!body.is_hand) continue;
      hand.push_back({{"shape", shapeJson(body.shape)}, {"pose", poseJson(X_TF * body.X_FS)}});
    }
    out["hand"] = std::move(hand);
  }
  return out;
}

}  // namespace

nlohmann::json cellJson(const Cell& cell, bool include_urdf) {
  nlohmann::json robots = nlohmann::json::array();
  for (const RobotModel& robot : cell.robots) robots.push_back(robotJson(robot, include_urdf));
  nlohmann::json fixed = nlohmann::json::array();
  for (const SceneObject& object : cell.fixed) fixed.push_back(objectJson(object));
  return {{"name", cell.name}, {"robots", std::move(robots)}, {"fixed", std::move(fixed)}};
}

nlohmann::json cellsJson() {
  nlohmann::json cells = nlohmann::json::array();
  for (const std::string& name : builtinCellNames()) {
    if (const auto cell = builtinCell(name)) cells.push_back(cellJson(*cell, false));
  }
  return {{"cells", std::move(cells)}};
}

}  // namespace reachgraph::api
