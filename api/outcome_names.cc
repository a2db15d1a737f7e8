#include "api/outcome_names.h"

namespace reachgraph::api {

const char* reasonName(TargetFailure failure) {
  switch (failure) {
    case TargetFailure::kNone:
      return "none";
    case TargetFailure::kUnreachable:
      return "unreachable";
    case TargetFailure::kBlockedByFixed:
      return "blocked_by_fixed";
    case TargetFailure::kBlockedByUnremovable:
      return "blocked_by_unremovable";
    case TargetFailure::kLoop:
      return "loop";
    case TargetFailure::kNoTransport:
      return "no_transport";
    case TargetFailure::kNoFreeArm:
      return "no_free_arm";
    case TargetFailure::kNoFreePlace:
      return "no_free_place";
    case TargetFailure::kTimeLimit:
      return "time_limit";
  }
  return "unknown";
}

const char* reasonName(ExecutionFailure failure) {
  switch (failure) {
    case ExecutionFailure::kNone:
      return "none";
    case ExecutionFailure::kNoTransport:
      return "no_transport";
    case ExecutionFailure::kNoRetreat:
      return "no_retreat";
    case ExecutionFailure::kArmConflict:
      return "arm_conflict";
    case ExecutionFailure::kNoFreeArm:
      return "no_free_arm";
    case ExecutionFailure::kTimeLimit:
      return "time_limit";
  }
  return "unknown";
}

const char* violationKindName(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::kFixed:
      return "fixed";
    case ViolationKind::kSelf:
      return "self";
    case ViolationKind::kObject:
      return "object";
    case ViolationKind::kGraspedObject:
      return "grasped_object";
    case ViolationKind::kArms:
      return "arms";
    case ViolationKind::kJointLimit:
      return "joint_limit";
    case ViolationKind::kVelocityLimit:
      return "velocity_limit";
    case ViolationKind::kAccelerationLimit:
      return "acceleration_limit";
    case ViolationKind::kNotAtRest:
      return "not_at_rest";
    case ViolationKind::kDiscontinuity:
      return "discontinuity";
    case ViolationKind::kSparsePoints:
      return "sparse_points";
    case ViolationKind::kMalformed:
      return "malformed";
    case ViolationKind::kAbsentObject:
      return "absent_object";
    case ViolationKind::kHandOccupied:
      return "hand_occupied";
    case ViolationKind::kNotATarget:
      return "not_a_target";
    case ViolationKind::kWrongRobot:
      return "wrong_robot";
    case ViolationKind::kWrongGrasp:
      return "wrong_grasp";
    case ViolationKind::kNotLifted:
      return "not_lifted";
    case ViolationKind::kWrongDisposal:
      return "wrong_disposal";
    case ViolationKind::kStepDuration:
      return "step_duration";
    case ViolationKind::kTargetNotHeld:
      return "target_not_held";
    case ViolationKind::kOffControlPeriod:
      return "off_control_period";
    case ViolationKind::kWrongPlace:
      return "wrong_place";
  }
  return "unknown";
}

const char* searchModeName(SearchMode mode) {
  switch (mode) {
    case SearchMode::kNone:
      return "none";
    case SearchMode::kExact:
      return "exact";
    case SearchMode::kGreedy:
      return "greedy";
    case SearchMode::kRrtConnect:
      return "rrt_connect";
  }
  return "unknown";
}

}  // namespace reachgraph::api
