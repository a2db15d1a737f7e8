#include "planning/robot/robot_model.h"

#include <algorithm>
#include <cmath>
#include <console_bridge/console.h>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <tinyxml.h>

#include "planning/detail/utf8.h"
#include "planning/geometry/mesh_loader.h"
#include "planning/kinematics/ur_inverse_kinematics.h"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

namespace reachgraph {

namespace {

// urdfdom reports why a URDF fails only through console_bridge's global
// output handler; capture it for the duration of one parse.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages_.empty()) messages_ += "; ";
      messages_ += text;
    }
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

// The links and joints as a tree, checked before urdfdom builds them: its
// links own their children, so a joint that closes a cycle (a link its own
// parent, or its own ancestor) leaks the model, and a walk up from the tip
// or down the fixed branches would never end (both found by fuzzing). One
// parent per link, no cycle, one root: loadRobotModel's walks rely on it.
void checkLinkTree(const std::string& urdf) {
  TiXmlDocument document;
  document.Parse(urdf.c_str());
  if (document.Error()) return;  // urdfdom says what is wrong with the XML
  const TiXmlElement* robot = document.FirstChildElement("robot");
  if (robot == nullptr) return;
  std::set<std::string> links;
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link"))
    if (const char* name = link->Attribute("name")) links.insert(name);
  std::map<std::string, std::string> parent_of;
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const TiXmlElement* parent = joint->FirstChildElement("parent");
    const TiXmlElement* child = joint->FirstChildElement("child");
    const char* parent_name = parent ? parent->Attribute("link") : nullptr;
    const char* child_name = child ? child->Attribute("link") : nullptr;
    if (parent_name == nullptr || child_name == nullptr) continue;  // urdfdom names it
    const char* joint_name = joint->Attribute("name");
    const std::string named =
        joint_name ? std::string("joint '") + joint_name + "'" : std::string("a joint");
    if (std::string(parent_name) == child_name) {
      throw RobotModelError("urdf", named + " makes link '" + child_name + "' its own parent");
    }
    if (!parent_of.emplace(child_name, parent_name).second) {
      throw RobotModelError(
          "urdf", "link '" + std::string(child_name) + "' is the child of more than one joint");
    }
  }
  // Each link walked up until a root or a link already known to reach one:
  // linear in the links, whatever a request sends.
  std::set<std::string> reaches_root;
  for (const auto& entry : parent_of) {
    std::set<std::string> on_walk;
    std::string at = entry.first;
    while (!reaches_root.count(at)) {
      if (!on_walk.insert(at).second)
        throw RobotModelError("urdf", "the joints above link '" + at + "' form a cycle");
      const auto up = parent_of.find(at);
      if (up == parent_of.end()) break;  // a root
      at = up->second;
    }
    reaches_root.insert(on_walk.begin(), on_walk.end());
  }
  int roots = 0;
  for (const std::string& link : links) roots += parent_of.count(link) ? 0 : 1;
  if (!links.empty() && roots != 1) {
    throw RobotModelError("urdf", "the links form " + std::to_string(roots) + " trees, not one");
  }
}

urdf::ModelInterfaceSharedPtr parseUrdfText(const std::string& urdf) {
  if (urdf.find("<!DOCTYPE") != std::string::npos || urdf.find("<!ENTITY") != std::string::npos) {
    throw RobotModelError("urdf", "URDF must not contain a DTD or entity declarations");
  }
  // urdfdom 3 hands text it cannot parse (a number, a vector) to
  // console_bridge as the printf format itself: "%n" or "%s" there crashes
  // the process or writes memory (found by fuzzing).
  if (const std::size_t at = urdf.find('%'); at != std::string::npos) {
    throw RobotModelError("urdf", "URDF must not contain '%' (byte " + std::to_string(at) +
                                      "): urdfdom would print it as a format");
  }
  // TinyXML 2.6 (under urdfdom, and our tree check) steps over a whole
  // UTF-8 sequence by its lead byte: one cut short at the end reads past
  // the text (found by fuzzing, ASan: heap-buffer-overflow in ReadName).
  if (const auto at = detail::firstInvalidUtf8(urdf)) {
    throw RobotModelError("urdf", "URDF is not valid UTF-8 (byte " + std::to_string(*at) + ")");
  }
  checkLinkTree(urdf);
  static std::mutex console_mutex;
  std::lock_guard<std::mutex> lock(console_mutex);
  CapturingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(urdf);
  } catch (const std::exception& error) {
    console_bridge::restorePreviousOutputHandler();
    throw RobotModelError("urdf", std::string("URDF does not parse: ") + error.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    throw RobotModelError(
        "urdf", "URDF does not parse" +
                    (handler.messages().empty() ? std::string() : ": " + handler.messages()));
  }
  return model;
}

Pose toPose(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  return makePose(Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z),
                  Eigen::Quaterniond(w, x, y, z));
}

bool isMoving(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

std::string jointTypeName(const urdf::Joint& joint) {
  switch (joint.type) {
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

ChainJoint toChainJoint(const urdf::Joint& joint, const Pose& X_PJ) {
  ChainJoint out;
  out.name = joint.name;
  out.type = joint.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
  out.X_PJ = X_PJ;
  out.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
  if (out.axis.norm() < 1e-9)
    throw RobotModelError("urdf", "joint " + joint.name + " has a zero axis");
  if (joint.type == urdf::Joint::CONTINUOUS) {
    // Unlimited in the URDF; bounded to one turn each way so the planners'
    // spaces stay finite.
    out.lower = -2 * M_PI;
    out.upper = 2 * M_PI;
  } else {
    if (!joint.limits) throw RobotModelError("urdf", "joint " + joint.name + " has no <limit>");
    out.lower = joint.limits->lower;
    out.upper = joint.limits->upper;
    if (!(out.lower < out.upper)) {
      throw RobotModelError("urdf", "joint " + joint.name + " has lower limit >= upper limit");
    }
  }
  out.velocity = joint.limits ? joint.limits->velocity : 0.0;
  if (!(out.velocity > 0.0) || !std::isfinite(out.velocity)) {
    throw RobotModelError("urdf", "joint " + joint.name + " needs a positive velocity limit");
  }
  return out;
}

Shape toShape(const urdf::Geometry& geometry, const std::string& link_name,
              const RobotDescription& description, const MeshLimits& mesh_limits) {
  switch (geometry.type) {
    case urdf::Geometry::SPHERE:
      return Sphere{static_cast<const urdf::Sphere&>(geometry).radius};
    case urdf::Geometry::BOX: {
      const auto& dim = static_cast<const urdf::Box&>(geometry).dim;
      return Box{Eigen::Vector3d(dim.x, dim.y, dim.z)};
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      return Cylinder{cylinder.radius, cylinder.length};
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      auto found = description.meshes.find(mesh.filename);
      if (found == description.meshes.end()) {
        throw RobotModelError("meshes", "link " + link_name + " names mesh '" + mesh.filename +
                                            "' whose bytes the cell does not supply");
      }
      MeshFormat format;
      if (!parseMeshFormat(found->second.format, &format)) {
        throw RobotModelError("meshes", "mesh '" + mesh.filename + "' has unknown format '" +
                                            found->second.format + "'");
      }
      Mesh loaded;
      try {
        loaded = loadMesh(found->second.bytes, format, 1.0, mesh_limits);
      } catch (const MeshImporterBusy&) {
        throw;
      } catch (const MeshError& error) {
        throw RobotModelError("meshes", "mesh '" + mesh.filename + "': " + error.what());
      }
      const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      if (!(scale.minCoeff() > 0.0)) {
        throw RobotModelError("urdf",
                              "link " + link_name + " has a mesh scale that is not positive");
      }
      auto scaled = std::make_shared<TriangleMesh>(*loaded.triangles);
      for (auto& vertex : scaled->vertices) vertex = vertex.cwiseProduct(scale);
      return Mesh{std::move(scaled)};
    }
  }
  throw RobotModelError("urdf", "link " + link_name + " has an unknown geometry type");
}

void checkPositive(const Shape& shape, const std::string& where) {
  const Eigen::Vector3d extent = localHalfExtents(shape);
  if (!(extent.minCoeff() > 0.0) && !std::holds_alternative<Mesh>(shape)) {
    throw RobotModelError(where == "hand" ? "hand" : "urdf",
                          where + " has a shape with a size that is not positive");
  }
}

// The values at which joints off the chain are held, found once each:
// given by the cell, else implied by a <mimic> of another held joint, else
// open (a prismatic joint, which in a gripper is a finger, at its upper
// limit) or 0, clamped into the joint's limits.
class FrozenJoints {
 public:
  FrozenJoints(const urdf::ModelInterface& model, const RobotDescription& description,
               const std::set<std::string>& chain_links)
      : model_(model), description_(description), chain_links_(chain_links) {
    for (const auto& [name, value] : description.joint_positions) {
      const urdf::JointConstSharedPtr joint = model.getJoint(name);
      if (!joint || !isMoving(*joint) || chain_links.count(joint->child_link_name)) {
        throw RobotModelError("joint_positions",
                              "\"" + name + "\" is not a moving joint off the chain from '" +
                                  description.base_link + "' to '" + description.tip_link + "'");
      }
      if (!std::isfinite(value) ||
          (limited(*joint) && (value < joint->limits->lower || value > joint->limits->upper))) {
        std::ostringstream message;
        message << "joint " << name << " cannot be held at " << value;
        if (limited(*joint))
          message << ": outside its limits [" << joint->limits->lower << ", "
                  << joint->limits->upper << "]";
        throw RobotModelError("joint_positions", message.str());
      }
    }
  }

  // Where the joint puts its child link, past its origin.
  Pose motion(const urdf::Joint& joint) {
    const double value = valueOf(joint, 0);
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (axis.norm() < 1e-9)
      throw RobotModelError("urdf", "joint " + joint.name + " has a zero axis");
    Pose X = Pose::Identity();
    if (joint.type == urdf::Joint::PRISMATIC)
      X.translation() = value * axis.normalized();
    else
      X.linear() = Eigen::AngleAxisd(value, axis.normalized()).toRotationMatrix();
    return X;
  }

  std::vector<RobotModel::FrozenJoint> held() const {
    std::vector<RobotModel::FrozenJoint> out;
    for (const auto& [name, joint] : held_) out.push_back(joint);
    return out;
  }

 private:
  static bool limited(const urdf::Joint& joint) {
    return joint.type != urdf::Joint::CONTINUOUS && joint.limits &&
           joint.limits->lower < joint.limits->upper;
  }
  static double clampInto(const urdf::Joint& joint, double value) {
    return limited(joint) ? std::clamp(value, joint.limits->lower, joint.limits->upper) : value;
  }

  double valueOf(const urdf::Joint& joint, int depth) {
    if (const auto known = held_.find(joint.name); known != held_.end()) return known->second.value;
    RobotModel::FrozenJoint frozen{joint.name, 0.0, RobotModel::FrozenRule::kZero};
    if (const auto given = description_.joint_positions.find(joint.name);
        given != description_.joint_positions.end()) {
      frozen = {joint.name, given->second, RobotModel::FrozenRule::kGiven};
    } else if (joint.mimic) {
      const urdf::JointConstSharedPtr source = model_.getJoint(joint.mimic->joint_name);
      if (!source || !isMoving(*source)) {
        throw RobotModelError("urdf", "joint " + joint.name + " mimics '" +
                                          joint.mimic->joint_name + "', which is no moving joint");
      }
      if (chain_links_.count(source->child_link_name)) {
        throw RobotModelError("urdf", "joint " + joint.name + " mimics " + source->name +
                                          ", a joint of the chain: it would move with the arm, "
                                          "which the planner cannot pose");
      }
      if (depth > 32) throw RobotModelError("urdf", "joint " + joint.name + " mimics in a loop");
      frozen = {joint.name,
                clampInto(joint, joint.mimic->multiplier * valueOf(*source, depth + 1) +
                                     joint.mimic->offset),
                RobotModel::FrozenRule::kMimic};
    } else if (joint.type == urdf::Joint::PRISMATIC && limited(joint)) {
      frozen = {joint.name, joint.limits->upper, RobotModel::FrozenRule::kOpen};
    } else {
      frozen.value = clampInto(joint, 0.0);
    }
    held_[joint.name] = frozen;
    return frozen.value;
  }

  const urdf::ModelInterface& model_;
  const RobotDescription& description_;
  const std::set<std::string>& chain_links_;
  std::map<std::string, RobotModel::FrozenJoint> held_;
};

}  // namespace

std::vector<std::string> RobotModel::jointNames() const {
  std::vector<std::string> names;
  for (const auto& joint : chain.joints()) names.push_back(joint.name);
  return names;
}

RobotModel loadRobotModel(const RobotDescription& description, const MeshLimits& mesh_limits) {
  const urdf::ModelInterfaceSharedPtr model = parseUrdfText(description.urdf);
  const urdf::LinkConstSharedPtr base = model->getLink(description.base_link);
  if (!base) throw RobotModelError("base_link", "URDF has no link '" + description.base_link + "'");
  const urdf::LinkConstSharedPtr tip = model->getLink(description.tip_link);
  if (!tip) throw RobotModelError("tip_link", "URDF has no link '" + description.tip_link + "'");

  // The links from the tip up to the base; the tip must hang below the base.
  std::vector<urdf::LinkConstSharedPtr> path;  // base first after reversal
  for (urdf::LinkConstSharedPtr link = tip; link;
       link = link->getParent()) {  // a tree: checkLinkTree
    path.push_back(link);
    if (link == base) break;
  }
  if (path.back() != base) {
    throw RobotModelError("tip_link", "tip link '" + description.tip_link +
                                          "' is not below base link '" + description.base_link +
                                          "'");
  }
  std::reverse(path.begin(), path.end());

  // Frame of every link in the base's subtree: chain frame index and the
  // link's pose in that frame. Moving joints advance the frame index.
  std::vector<ChainJoint> joints;
  std::map<std::string, std::pair<int, Pose>> link_frames;
  link_frames[base->name] = {0, Pose::Identity()};
  std::string last_moving_link;  // its own geometry is the wrist, not the hand
  std::set<std::string> on_chain;
  for (const auto& link : path) on_chain.insert(link->name);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const urdf::Joint& joint = *path[i]->parent_joint;
    const auto [parent_frame, X_FP] = link_frames.at(path[i - 1]->name);
    const Pose X_FJ = X_FP * toPose(joint.parent_to_joint_origin_transform);
    if (isMoving(joint)) {
      joints.push_back(toChainJoint(joint, X_FJ));
      link_frames[path[i]->name] = {static_cast<int>(joints.size()), Pose::Identity()};
      last_moving_link = path[i]->name;
    } else if (joint.type == urdf::Joint::FIXED) {
      link_frames[path[i]->name] = {parent_frame, X_FJ};
    } else {
      throw RobotModelError("urdf", "joint " + joint.name + " on the chain is " +
                                        jointTypeName(joint) +
                                        ": only revolute, continuous, prismatic and fixed joints");
    }
  }
  if (joints.empty()) {
    throw RobotModelError("tip_link", "the chain from '" + description.base_link + "' to '" +
                                          description.tip_link + "' has no moving joint");
  }
  const int last_frame = static_cast<int>(joints.size());
  // Nothing moves after the last moving joint on the path, so the tip's
  // frame is the last one; the grasp frame is tcp_offset past the tip link.
  const Pose X_NL = link_frames.at(tip->name).second;
  const Pose X_NT = X_NL * description.X_LG;

  // Links that hang off the chain carry geometry too (covers, a flange, hand
  // links, fingers). Through a fixed joint they are where the URDF puts
  // them; a moving joint off the chain is frozen (FrozenJoints) and its
  // links posed at that value, as every gripper URDF needs.
  FrozenJoints frozen(*model, description, on_chain);
  std::vector<urdf::LinkConstSharedPtr> pending(path.begin(), path.end());
  while (!pending.empty()) {
    const urdf::LinkConstSharedPtr link = pending.back();
    pending.pop_back();
    for (const auto& child_joint : link->child_joints) {
      const std::string& child = child_joint->child_link_name;
      if (on_chain.count(child)) continue;
      if (child_joint->type != urdf::Joint::FIXED && !isMoving(*child_joint)) {
        throw RobotModelError("urdf", "link '" + child + "' hangs off the chain by " +
                                          jointTypeName(*child_joint) + " joint " +
                                          child_joint->name + ": only revolute, continuous, " +
                                          "prismatic and fixed joints can be held still");
      }
      const urdf::LinkConstSharedPtr child_link = model->getLink(child);
      if (!child_link)
        throw RobotModelError("urdf",
                              "joint " + child_joint->name + " names no link '" + child + "'");
      const auto [frame, X_FL] = link_frames.at(link->name);
      Pose X_FC = X_FL * toPose(child_joint->parent_to_joint_origin_transform);
      if (isMoving(*child_joint)) X_FC = X_FC * frozen.motion(*child_joint);
      link_frames[child] = {frame, X_FC};
      pending.push_back(child_link);
    }
  }

  RobotModel robot;
  robot.name = description.name;
  robot.urdf = description.urdf;
  robot.base_link = description.base_link;
  robot.tip_link = description.tip_link;
  robot.chain = KinematicChain(std::move(joints), X_NT);
  robot.X_WB = description.X_WB;
  robot.frozen_joints = frozen.held();

  for (const auto& [link_name, frame_pose] : link_frames) {
    const urdf::LinkConstSharedPtr link = model->getLink(link_name);
    std::vector<urdf::CollisionSharedPtr> collisions = link->collision_array;
    if (collisions.empty() && link->collision) collisions.push_back(link->collision);
    for (const auto& collision : collisions) {
      if (!collision || !collision->geometry) continue;
      CollisionBody body;
      body.link = link_name;
      body.frame = frame_pose.first;
      body.X_FS = frame_pose.second * toPose(collision->origin);
      body.shape = toShape(*collision->geometry, link_name, description, mesh_limits);
      checkPositive(body.shape, "link " + link_name);
      body.is_hand = body.frame == last_frame && link_name != last_moving_link;
      robot.bodies.push_back(std::move(body));
    }
  }
  for (std::size_t i = 0; i < description.hand.size(); ++i) {
    CollisionBody body;
    body.link = "hand";
    body.frame = last_frame;
    body.X_FS = X_NL * description.hand[i].X_TS;  // hand shapes are given in the tip link
    body.shape = description.hand[i].shape;
    checkPositive(body.shape, "hand");
    body.is_hand = true;
    robot.bodies.push_back(std::move(body));
  }
  // Shapes of one link, or of links joined by one joint, touch by design.
  for (std::size_t i = 0; i < robot.bodies.size(); ++i) {
    for (std::size_t j = i + 1; j < robot.bodies.size(); ++j) {
      if (std::abs(robot.bodies[i].frame - robot.bodies[j].frame) <= 1) {
        robot.allowed_pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
  }

  const int dof = robot.chain.dof();
  if (description.home.size() != dof) {
    std::ostringstream message;
    message << "home has " << description.home.size() << " values; the chain from '"
            << description.base_link << "' to '" << description.tip_link << "' has " << dof
            << " moving joints";
    throw RobotModelError("home", message.str());
  }
  for (int i = 0; i < dof; ++i) {
    const ChainJoint& joint = robot.chain.joints()[i];
    if (!std::isfinite(description.home[i]) || description.home[i] < joint.lower ||
        description.home[i] > joint.upper) {
      std::ostringstream message;
      message << "home value " << description.home[i] << " of joint " << joint.name
              << " is outside its limits [" << joint.lower << ", " << joint.upper << "]";
      throw RobotModelError("home", message.str());
    }
  }
  robot.home = description.home;
  robot.max_joint_acceleration = description.max_joint_acceleration;
  robot.control_period_s = description.control_period_s;
  robot.universal_robot = UrInverseKinematics::tryCreate(robot.chain) != nullptr;
  robot.X_W_disposal = description.X_W_disposal ? *description.X_W_disposal
                                                : robot.X_WB * robot.chain.tipPose(robot.home);
  return robot;
}

}  // namespace reachgraph
