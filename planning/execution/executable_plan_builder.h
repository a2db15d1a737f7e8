#pragma once

#include <string>

#include "planning/collision/collision_world.h"
#include "planning/execution/arm_coordination.h"
#include "planning/execution/time_parameterization.h"
#include "planning/execution/trajectory.h"
#include "planning/kinematics/kinematics_memory.h"
#include "planning/motion/free_motion_memo.h"
#include "planning/motion/termination.h"
#include "planning/plan_request.h"
#include "planning/task/task_distribution.h"
#include "planning/task/task_planner.h"

namespace reachgraph {

struct ExecutionOptions {
  double gripper_seconds = 0.5;  ///< closing on a grasp, opening at the disposal pose
  double sample_dt = kSampleInterval;
  long free_motion_checks = 60000;  ///< validity checks of a transport's or retreat's search
  CoordinationOptions coordination;
};

/// Where the time of making a plan executable went.
struct ExecutionStats {
  double segments_s = 0.0;      ///< transport and retreat paths, disposal IK
  double timing_s = 0.0;        ///< time parameterisation
  double coordination_s = 0.0;  ///< the arms against each other
  int split_steps = 0;          ///< scheduled steps that had to run as two
  long checks = 0;
};

/// Why the task sequence could not be made executable.
enum class ExecutionFailure {
  kNone,
  kNoTransport,  ///< no clear way to the disposal pose with the object in hand
  kNoRetreat,    ///< no clear way home after the release
  kArmConflict,  ///< no timing or order keeps the arms apart
  kNoFreeArm,    ///< (solvePlan) no schedule holds every target
  kTimeLimit,
};

struct ExecutionOutcome {
  ExecutablePlan plan;
  bool executable = false;
  /// When not executable: the object whose action failed, and why.
  int failed_object = -1;
  int failed_robot = -1;  ///< the arm whose action it was, when one arm's
  /// kArmConflict with the other arm standing still holding a target: that
  /// target and that arm, whose holding it is what the action ran into.
  int blocking_object = -1;
  int blocking_robot = -1;
  ExecutionFailure reason = ExecutionFailure::kNone;
  std::string detail;  ///< a sentence for people
  ExecutionStats stats;
};

/// Turns the task sequence into what a cell runs. Each action becomes its
/// segments: approach and grasp (the planner's path), lift (straight up,
/// object in hand), and for a removal transport to the arm's disposal pose,
/// release and retreat home; the transport and retreat touch nothing still
/// on the table. Every segment is timed within the arm's limits. In a step
/// where both arms act they are coordinated (see coordinateArms), else the
/// step runs as two; a still arm is checked against the one that moves.
/// `free_motions`: transports and retreats planned before on this world,
/// shared by the calls of one solve (nullptr: this call's own).
/// `kinematics`: where the disposal poses' IK answers are kept (nullptr: none).
ExecutionOutcome buildExecutablePlan(const PlanRequest& request, const CollisionWorld& world,
                                     const TaskPlan& tasks, const TaskSequence& sequence,
                                     const Termination& termination,
                                     const ExecutionOptions& options = {},
                                     FreeMotionMemo* free_motions = nullptr,
                                     KinematicsMemory* kinematics = nullptr);

}  // namespace reachgraph
