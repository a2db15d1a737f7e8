#include "planning/robot/builtin_cells.h"

#include <cmath>
#include <mutex>
#include <sstream>

namespace reachgraph {

namespace {

// --- The UR5 -----------------------------------------------------------------
// Joint origins are the classic ur_description layout of ../shared/ur5.md;
// collision shapes are cylinders sized after the published link radii, laid
// out so links that do not share a joint can touch only where a real UR5's
// would (they never do at home or at q = 0; the tests hold that).

struct LinkShape {
  std::string link;
  std::string geometry;  // URDF <geometry> body
  std::string rpy;       // origin rpy
  std::string xyz;       // origin xyz
};

constexpr const char* kAlongY = "1.5707963267948966 0 0";  // a URDF cylinder turned onto y
constexpr const char* kAlongZ = "0 0 0";

std::string cylinder(double radius, double length) {
  std::ostringstream out;
  out << "<cylinder radius=\"" << radius << "\" length=\"" << length << "\"/>";
  return out.str();
}

std::string link(const std::string& name, const std::vector<LinkShape>& shapes) {
  std::ostringstream out;
  out << "  <link name=\"" << name << "\">\n";
  for (const auto& shape : shapes) {
    out << "    <collision><origin xyz=\"" << shape.xyz << "\" rpy=\"" << shape.rpy
        << "\"/><geometry>" << shape.geometry << "</geometry></collision>\n";
  }
  out << "  </link>\n";
  return out.str();
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& xyz, const std::string& rpy,
                  const std::string& axis, double limit) {
  std::ostringstream out;
  out << "  <joint name=\"" << name << "\" type=\"" << type << "\">\n"
      << "    <parent link=\"" << parent << "\"/><child link=\"" << child << "\"/>\n"
      << "    <origin xyz=\"" << xyz << "\" rpy=\"" << rpy << "\"/>\n";
  if (type != "fixed") {
    out << "    <axis xyz=\"" << axis << "\"/>\n"
        << "    <limit lower=\"" << -limit << "\" upper=\"" << limit
        << "\" effort=\"150\" velocity=\"3.15\"/>\n";
  }
  out << "  </joint>\n";
  return out.str();
}

// The hand, in the TCP frame (z: approach, y: along the grasped cylinder's
// axis, x: across it). The TCP is 0.10 m in front of the flange. An
// Allegro-like hand in the wrap preshape of a side grasp: a palm at the
// flange, three fingers on +x spread along y and a thumb on -x, reaching past
// the grasp centre so they close around a cylinder of up to 4 cm radius.
constexpr double kTcpOffset = 0.10;

std::vector<HandShape> allegroLikeHand() {
  std::vector<HandShape> hand;
  auto box = [&](const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
    hand.push_back(HandShape{Box{size}, makePose(centre)});
  };
  box({0.10, 0.10, 0.04}, {0.0, 0.0, -kTcpOffset + 0.02});  // palm, flange to 4 cm out
  for (double y : {-0.032, 0.0, 0.032}) {
    box({0.02, 0.024, 0.10}, {0.055, y, -0.01});  // index, middle, ring
  }
  box({0.02, 0.024, 0.10}, {-0.055, 0.0, -0.01});  // thumb
  return hand;
}

}  // namespace

std::string ur5Urdf(const std::string& prefix) {
  const std::string& p = prefix;
  const double two_pi = 2 * M_PI;
  std::ostringstream urdf;
  urdf << "<?xml version=\"1.0\"?>\n<robot name=\"" << p << "ur5\">\n";
  urdf << link(p + "base_link", {{"", cylinder(0.075, 0.086), kAlongZ, "0 0 0.043"}});
  // Shoulder: the column around the pan axis.
  urdf << link(p + "shoulder_link", {{"", cylinder(0.06, 0.12), kAlongZ, "0 0 0"}});
  // Upper arm: the lift motor around its axis (y), then the tube to the elbow.
  urdf << link(p + "upper_arm_link", {{"", cylinder(0.06, 0.12), kAlongY, "0 0 0"},
                                      {"", cylinder(0.054, 0.36), kAlongZ, "0 0 0.2125"}});
  // Forearm: the elbow motor around its axis, then the tube to wrist 1.
  urdf << link(p + "forearm_link", {{"", cylinder(0.05, 0.10), kAlongY, "0 0 0"},
                                    {"", cylinder(0.04, 0.30), kAlongZ, "0 0 0.2"}});
  urdf << link(p + "wrist_1_link", {{"", cylinder(0.04, 0.10), kAlongY, "0 0 0"}});
  urdf << link(p + "wrist_2_link", {{"", cylinder(0.04, 0.09), kAlongZ, "0 0 0.005"}});
  urdf << link(p + "wrist_3_link", {{"", cylinder(0.0375, 0.04), kAlongY, "0 0.0623 0"}});
  urdf << link(p + "tool0", {});
  urdf << link(p + "tcp", {});
  urdf << joint(p + "shoulder_pan_joint", "revolute", p + "base_link", p + "shoulder_link",
                "0 0 0.089159", "0 0 0", "0 0 1", two_pi);
  urdf << joint(p + "shoulder_lift_joint", "revolute", p + "shoulder_link", p + "upper_arm_link",
                "0 0.13585 0", "0 1.5707963267948966 0", "0 1 0", two_pi);
  // The elbow is limited to +-pi: beyond it the forearm folds into the upper arm.
  urdf << joint(p + "elbow_joint", "revolute", p + "upper_arm_link", p + "forearm_link",
                "0 -0.1197 0.425", "0 0 0", "0 1 0", M_PI);
  urdf << joint(p + "wrist_1_joint", "revolute", p + "forearm_link", p + "wrist_1_link",
                "0 0 0.39225", "0 1.5707963267948966 0", "0 1 0", two_pi);
  urdf << joint(p + "wrist_2_joint", "revolute", p + "wrist_1_link", p + "wrist_2_link",
                "0 0.093 0", "0 0 0", "0 0 1", two_pi);
  urdf << joint(p + "wrist_3_joint", "revolute", p + "wrist_2_link", p + "wrist_3_link",
                "0 0 0.09465", "0 0 0", "0 1 0", two_pi);
  urdf << joint(p + "flange", "fixed", p + "wrist_3_link", p + "tool0", "0 0.0823 0",
                "-1.5707963267948966 0 0", "", 0);
  urdf << joint(p + "tcp_joint", "fixed", p + "tool0", p + "tcp",
                "0 0 " + std::to_string(kTcpOffset), "0 0 0", "", 0);
  urdf << "</robot>\n";
  return urdf.str();
}

namespace {

std::shared_ptr<const Cell> makeDualUr5() {
  auto cell = std::make_shared<Cell>();
  cell->name = "dual_ur5";
  const std::string urdf = ur5Urdf();
  // Both arms stand at the back edge of the table, 0.7 m apart, facing +x.
  // Home: upper arm up, forearm forward, the hand hanging down above the
  // table's back edge, clear of both the table and the other arm.
  const Eigen::VectorXd home =
      (Eigen::VectorXd(6) << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0).finished();
  struct Arm {
    const char* name;
    double y;
    double disposal_y;
  };
  for (const Arm arm : {Arm{"R1", 0.35, 0.80}, Arm{"R2", -0.35, -0.80}}) {
    RobotDescription description;
    description.name = arm.name;
    description.urdf = urdf;
    description.base_link = "base_link";
    description.tip_link = "tcp";
    description.X_WB = makePose(Eigen::Vector3d(0.0, arm.y, 0.0));
    description.home = home;
    description.hand = allegroLikeHand();
    // Disposal: beside the table, outboard of the arm, the hand level and
    // pointing outwards so the released object falls clear of the table.
    Eigen::Matrix3d R_WT;
    const double out = arm.y > 0 ? 1.0 : -1.0;
    R_WT.col(2) = Eigen::Vector3d(0, out, 0);  // approach: outwards
    R_WT.col(1) = Eigen::Vector3d(0, 0, 1);    // object axis: up
    R_WT.col(0) = R_WT.col(1).cross(R_WT.col(2));
    description.X_W_disposal =
        makePose(Eigen::Vector3d(0.25, arm.disposal_y, 0.20), Eigen::Quaterniond(R_WT));
    cell->robots.push_back(loadRobotModel(description));
  }
  // The table: top at z = 0, from 0.15 m to 1.0 m in front of the bases.
  SceneObject table;
  table.id = "table";
  table.movable = false;
  table.shape = Box{Eigen::Vector3d(0.85, 1.2, 0.05)};
  table.X_WO = makePose(Eigen::Vector3d(0.575, 0.0, -0.025));
  cell->fixed.push_back(table);
  // Each arm's pedestal ends 2 mm below its base; the floor is 0.8 m down.
  for (const auto& [id, y] :
       {std::pair<const char*, double>{"pedestal_R1", 0.35}, {"pedestal_R2", -0.35}}) {
    SceneObject pedestal;
    pedestal.id = id;
    pedestal.movable = false;
    pedestal.shape = Box{Eigen::Vector3d(0.2, 0.2, 0.798)};
    pedestal.X_WO = makePose(Eigen::Vector3d(0.0, y, -0.401));
    cell->fixed.push_back(pedestal);
  }
  SceneObject floor;
  floor.id = "floor";
  floor.movable = false;
  floor.shape = Box{Eigen::Vector3d(4.0, 4.0, 0.02)};
  floor.X_WO = makePose(Eigen::Vector3d(0.0, 0.0, -0.81));
  cell->fixed.push_back(floor);
  return cell;
}

}  // namespace

std::vector<std::string> builtinCellNames() {
  return {"dual_ur5"};
}

std::shared_ptr<const Cell> builtinCell(const std::string& name) {
  if (name != "dual_ur5") return nullptr;
  static std::once_flag once;
  static std::shared_ptr<const Cell> dual_ur5;
  std::call_once(once, [] { dual_ur5 = makeDualUr5(); });
  return dual_ur5;
}

}  // namespace reachgraph
