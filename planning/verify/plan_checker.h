#pragma once

#include <string>
#include <vector>

#include "planning/execution/trajectory.h"
#include "planning/plan_request.h"

namespace reachgraph {

class SelfCollisionMemory;

/// What is wrong. Collisions: with fixed geometry, the arm itself, objects
/// on the table, the grasped object (by the arm, or by the hand outside its
/// grasp and lift), the other arm. Motion: joint, velocity and acceleration
/// limits, not starting or ending at rest, a jump between points, points
/// too far apart in time, a malformed trajectory. The actions: an object
/// already gone or fixed, a hand already full, a grasped object that is no
/// target (or a target thrown away), the wrong arm, a grasp that is not the
/// object's, an object not lifted, a release away from the disposal pose,
/// a step shorter than its actions, a target not in a hand at the end.
enum class ViolationKind {
  kFixed,
  kSelf,
  kObject,
  kGraspedObject,
  kArms,
  kJointLimit,
  kVelocityLimit,
  kAccelerationLimit,
  kNotAtRest,
  kDiscontinuity,
  kSparsePoints,
  kMalformed,
  kAbsentObject,
  kHandOccupied,
  kNotATarget,
  kWrongRobot,
  kWrongGrasp,
  kNotLifted,
  kWrongDisposal,
  kStepDuration,
  kTargetNotHeld,
  kOffControlPeriod,  ///< a point between two of its controller's cycles
  kWrongPlace,        ///< a delivered target let go away from each of its places
};

/// One thing wrong with a plan: where (step, robot, time from the step's
/// start), what kind, and the objects involved.
struct PlanViolation {
  int step = 0;        ///< 1-based; 0: the plan as a whole
  std::string robot;   ///< empty when it concerns no arm or both
  double t = 0.0;      ///< first moment it happens, from the step's start
  double until = 0.0;  ///< last moment it was seen (the same for an instant)
  ViolationKind kind = ViolationKind::kMalformed;
  std::vector<std::string> objects;
  std::string message;
};

struct PlanCheckOptions {
  double joint_resolution = 0.01;  ///< rad of any joint between collision checks, at most
  double tool_resolution = 0.01;   ///< m of tool (TCP) motion between collision checks, at most
  double pose_tolerance =
      1e-3;  ///< m (and 10× that in rad) between a grasp or release and its pose
  double limit_tolerance = 1e-6;  ///< relative slack on velocity and acceleration limits
  /// The most time between two points while the arm moves: about a
  /// controller's smoothing horizon (servoj's lookahead), so that finite
  /// differences say what the arm does.
  double max_point_interval = 0.1;
  /// The targets that must end in a hand; empty: every target of the
  /// request. A partial plan names the ones it reached.
  std::vector<std::string> held_targets;
  /// Where the robots' pairs proven never to touch are kept between checks
  /// (PlanningCaches::self_collision); nullptr proves them for this check.
  /// The proof is the collision model's, not the planners': sharing it
  /// hides nothing the checker would see.
  SelfCollisionMemory* self_collision = nullptr;
};

struct PlanCheckReport {
  std::vector<PlanViolation> violations;
  long collision_checks = 0;
  bool ok() const { return violations.empty(); }
};

/// The action `violation` concerns: its step's action of its arm, or
/// nullptr when it concerns the plan as a whole, both arms, or an arm
/// that did nothing in that step.
const ArmAction* violatedAction(const ExecutablePlan& plan, const Cell& cell,
                                const PlanViolation& violation);

/// Replays `plan` over the request's scene and reports everything that
/// would go wrong in the cell. Objects are on the table until lifted
/// (kLiftOffHeight above where they were grasped), then move with the hand
/// that lifted them, and are gone once released; a target stays in its
/// hand. Between trajectory points the arms move as a controller servoing
/// through them moves them, linearly in time; that motion is checked for
/// collisions at `options`' resolution: the arm (and what it holds) against
/// fixed objects, itself and the objects on the table (only the hand may
/// touch the object it grasps, and only on the grasp and lift), and the two
/// arms against each other. Also checks joint positions, velocities and
/// accelerations (from the points by finite differences) against the
/// limits, that each action starts where its arm stands and starts and ends
/// at rest, that each grasp is the object's grasp it names, each release is
/// at the arm's disposal pose, and that every target ends in a hand.
/// Shares with the planners only the collision world and the kinematics.
PlanCheckReport checkPlan(const PlanRequest& request, const ExecutablePlan& plan,
                          const PlanCheckOptions& options = {});

}  // namespace reachgraph
