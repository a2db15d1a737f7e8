#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "planning/geometry/mesh_loader.h"
#include "planning/geometry/pose.h"
#include "planning/geometry/shape.h"
#include "planning/kinematics/kinematic_chain.h"

#include <Eigen/Core>

namespace reachgraph {

/// A collision shape fixed to a hand's tip (TCP) frame.
struct HandShape {
  Shape shape;
  Pose X_TS = Pose::Identity();  ///< the shape in the tip link's frame
};

/// Mesh bytes a cell supplies for a URDF `<mesh filename=...>`.
struct MeshResource {
  std::string format;  ///< stl, obj, ply or dae
  std::string bytes;
};

/// URScript's default `movej` acceleration (rad/s²): a cell's limit unless it sets one.
constexpr double kDefaultJointAcceleration = 1.4;
/// A UR controller's cycle (125 Hz; e-Series controllers run 500 Hz, which
/// divides it): every trajectory point's time is a whole number of an arm's
/// control period, unless its cell gives another.
constexpr double kDefaultControlPeriod = 0.008;
/// The shortest control period a cell may give (10 kHz): none runs faster.
constexpr double kMinControlPeriod = 1e-4;

/// Everything needed to build one arm: what a request's inline cell holds.
struct RobotDescription {
  std::string name;
  std::string urdf;  ///< the URDF text; never a path
  std::string base_link;
  std::string
      tip_link;  ///< the TCP (with tcp_offset): grasp centre at its origin, approach along z
  /// The grasp frame in the tip link, for a published URDF whose tip link
  /// is not the grasp frame (a flange, a hand link): identity when the tip
  /// link is the TCP itself.
  Pose X_LG = Pose::Identity();
  Pose X_WB = Pose::Identity();                ///< the base link in the world
  Eigen::VectorXd home;                        ///< joint values, one per moving joint of the chain
  std::vector<HandShape> hand;                 ///< extra shapes fixed to the tip
  std::map<std::string, MeshResource> meshes;  ///< keyed by the URDF's mesh filename
  /// Values (rad, or m for a prismatic joint) at which joints off the
  /// base->tip chain are held: a gripper's fingers, say. A joint not given
  /// here is held by the rule of RobotModel::frozen_joints.
  std::map<std::string, double> joint_positions;
  /// Where the tip releases removed objects; nullopt: the tip pose at home.
  std::optional<Pose> X_W_disposal;
  /// Every joint's acceleration limit (rad/s²) for timing trajectories;
  /// URScript's default movej acceleration.
  double max_joint_acceleration = kDefaultJointAcceleration;
  /// The controller's cycle (s): every point of the arm's trajectories falls
  /// on a whole number of these from its step's start.
  double control_period_s = kDefaultControlPeriod;
};

/// A collision shape of the robot, fixed to one frame of the chain.
struct CollisionBody {
  std::string link;              ///< the URDF link it comes from, or "hand" for a hand shape
  int frame = 0;                 ///< chain frame 0..n it is fixed to
  Pose X_FS = Pose::Identity();  ///< the shape in that frame
  Shape shape;
  bool is_hand = false;  ///< fixed to the tip's frame: may touch an object it grasps
};

/// Thrown when a robot description cannot be built; the message says what is
/// wrong and `field()` which member of the description is at fault ("urdf",
/// "base_link", "tip_link", "home", "hand" or "meshes").
class RobotModelError : public std::runtime_error {
 public:
  RobotModelError(std::string field, const std::string& message)
      : std::runtime_error(message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// One arm with its hand, as the planners see it.
struct RobotModel {
  std::string name;
  std::string urdf;
  std::string base_link;
  std::string tip_link;
  KinematicChain chain;
  std::vector<CollisionBody> bodies;
  /// Body index pairs allowed to touch (same or adjacent links): never checked.
  std::vector<std::pair<int, int>> allowed_pairs;
  Pose X_WB = Pose::Identity();
  Eigen::VectorXd home;
  Pose X_W_disposal = Pose::Identity();
  double max_joint_acceleration = kDefaultJointAcceleration;  ///< rad/s², every joint
  double control_period_s = kDefaultControlPeriod;            ///< s: the time grid of its points
  /// Its chain has the joint layout of Universal Robots' arms (the one the
  /// analytic IK solves): its controller runs URScript, and the defaults of
  /// the acceleration and the control period are its own.
  bool universal_robot = false;

  /// Why a joint off the chain is held where it is: given
  /// (RobotDescription::joint_positions), its <mimic> of another held
  /// joint, open (a prismatic joint, a finger, at its upper limit) or 0
  /// clamped into its limits.
  enum class FrozenRule { kGiven, kMimic, kOpen, kZero };
  /// A joint off the chain, held still: its links are posed at `value`.
  struct FrozenJoint {
    std::string name;
    double value = 0.0;
    FrozenRule rule = FrozenRule::kZero;
  };
  std::vector<FrozenJoint> frozen_joints;

  std::vector<std::string> jointNames() const;
};

/// Builds a robot from its description: parses the URDF (refusing DTDs and
/// entities), extracts the serial chain base_link -> tip_link, its joint
/// limits, every link's collision geometry (links fixed below the tip become
/// part of the hand, and so do links below joints off the chain, held still:
/// see RobotModel::frozen_joints), and adds the hand shapes. Throws
/// RobotModelError naming what is wrong: a URDF that does not parse, a
/// missing link, a tip that is not below the base, a floating or planar
/// branch, a joint off the chain that mimics one on it, a mesh whose bytes
/// are missing.
RobotModel loadRobotModel(const RobotDescription& description, const MeshLimits& mesh_limits = {});

}  // namespace reachgraph
