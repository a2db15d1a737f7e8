#include "planning/execution/executable_plan_builder.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

#include "planning/detail/seconds_since.h"
#include "planning/kinematics/arm_kinematics.h"
#include "planning/motion/free_motion.h"
#include "planning/motion/free_motion_memo.h"
#include "planning/motion/grasp_goals.h"
#include "planning/motion/path_checks.h"
#include "planning/stage_times.h"

namespace reachgraph {

namespace {

// How much higher than the lift a transport first climbs, straight up.
constexpr double kTransportClimb = 0.15;  // m

using Clock = std::chrono::steady_clock;

using detail::secondsSince;

struct ArmState {
  Eigen::VectorXd q;
  std::optional<HeldObject> held;  // a target it grasped
};

// An action in space, before it is timed.
struct ActionWaypoints {
  std::vector<std::pair<SegmentKind, std::vector<Eigen::VectorXd>>> segments;
  HeldObject held;
};

// An action timed from t = 0, with what its arm holds when.
struct TimedAction {
  ArmAction action;
  HeldObject held;
  std::optional<Pose> place;  ///< a delivery: where the object stands once released
  double held_from = 0.0;
  double held_until = std::numeric_limits<double>::infinity();

  std::vector<TrajectoryPoint> points() const {
    std::vector<TrajectoryPoint> all;
    for (const TrajectorySegment& segment : action.segments)
      all.insert(all.end(), segment.points.begin(), segment.points.end());
    return all;
  }
  ArmMotion motion() const { return ArmMotion(points(), held, held_from, held_until); }
  void delay(double seconds) {
    for (TrajectorySegment& segment : action.segments)
      for (TrajectoryPoint& point : segment.points) point.t += seconds;
  }
};

class Builder {
 public:
  Builder(const PlanRequest& request, const CollisionWorld& world, const TaskPlan& tasks,
          const Termination& termination, const ExecutionOptions& options,
          const std::set<int>& carry_home, FreeMotionMemo* free_motions,
          KinematicsMemory* kinematics, ExecutionOutcome* out)
      : request_(request),
        cell_(*request.cell),
        world_(world),
        tasks_(tasks),
        termination_(termination),
        options_(options),
        carry_home_(carry_home),
        free_motions_(*free_motions),
        out_(out),
        present_(world.objectCount()) {
    options_.coordination.max_joint_speed = 0.0;
    for (int i = 0; i < world.objectCount(); ++i)
      if (world.object(i).movable) present_.insert(i);
    for (std::size_t r = 0; r < cell_.robots.size(); ++r) {
      const RobotModel& model = cell_.robots[r];
      arms_.push_back({model.home, std::nullopt});
      kinematics_.emplace_back(model.chain, IkOptions{}, kinematics);
      limits_.push_back(jointLimitsOf(model));
      if (r < options_.coordination.control_period_s.size())
        options_.coordination.control_period_s[r] = model.control_period_s;
      options_.coordination.max_joint_speed =
          std::max(options_.coordination.max_joint_speed, limits_.back().velocity.maxCoeff());
    }
  }

  bool run(const TaskSequence& sequence) {
    for (std::size_t s = 0; s < sequence.steps.size(); ++s) {
      if (termination_.shouldStop())
        return fail(-1, ExecutionFailure::kTimeLimit,
                    "the time limit came while making the plan executable");
      if (!runStep(sequence, s)) return false;
    }
    return true;
  }

  /// Targets whose holding arm stood in the way when the arms conflicted:
  /// carried home after their lift, they may not.
  const std::set<int>& conflictingTargets() const { return conflicting_targets_; }

 private:
  bool fail(int object, ExecutionFailure reason, const std::string& detail, int robot = -1) {
    out_->failed_object = object;
    out_->failed_robot = robot;
    out_->reason = reason;
    out_->detail = detail;
    return false;
  }

  const std::string& idOf(int object) const { return world_.object(object).id; }

  // `placed_now`: the parts the other arm puts down this step, counted as
  // there all step (its release comes at a time this arm's paths do not know).
  std::optional<ActionWaypoints> waypoints(int robot, const TaskAction& action,
                                           const std::vector<PlacedObject>& placed_now) {
    const RobotModel& model = cell_.robots[robot];
    const MotionResult& motion = tasks_.motion(action, robot);
    if (!motion.path.complete()) throw std::logic_error("an action without its path");
    if ((motion.path.start() - arms_[robot].q).cwiseAbs().maxCoeff() > 1e-9)
      throw std::logic_error("an action planned from another start than where its arm is");
    ActionWaypoints out;
    out.segments.emplace_back(SegmentKind::kApproach, motion.path.way_in);
    out.segments.emplace_back(SegmentKind::kGrasp, motion.path.approach);
    out.segments.emplace_back(SegmentKind::kLift, motion.path.lift);
    out.held = heldAtGrasp(model, world_.object(action.object), action.object, motion.path.grasp());
    // Every motion after the lift runs among what is still on the table (an
    // object the other arm takes this step counts as there).
    ObjectSet around = present_;
    around.erase(action.object);
    // Targets put down in steps before this one stand at their places: the
    // planner's way in, grasp and lift knew nothing of them. (A part the
    // other arm puts down this step comes later than these.)
    if (!placed_.empty()) {
      // Only the placed parts are asked: the rest the planner checked (the
      // lift starts with the object resting on the table, no contact to it).
      const ObjectSet nothing(world_.objectCount());
      RobotCheckOptions only_placed;
      only_placed.present = &nothing;
      only_placed.placed = &placed_;
      only_placed.check_fixed = false;
      only_placed.check_self = false;
      auto clearOfPlaced = [&](const std::vector<Eigen::VectorXd>& path,
                               std::optional<HeldObject> held) {
        only_placed.held = std::move(held);
        const SegmentCheck check = checkPath(world_, robot, path, only_placed,
                                             GraspObjectRule::kUntouchable, kDenseResolution);
        out_->stats.checks += check.checks;
        return check.valid;
      };
      const bool clear = clearOfPlaced(motion.path.way_in, std::nullopt) &&
                         clearOfPlaced(motion.path.approach, std::nullopt) &&
                         clearOfPlaced(motion.path.lift, out.held);
      if (!clear) {
        fail(action.object, ExecutionFailure::kNoTransport,
             model.name + "'s way to " + idOf(action.object) +
                 " runs into a part put down at its place",
             robot);
        return std::nullopt;
      }
    }
    // From the lift on, those and the other arm's of this step: as fixed.
    std::vector<PlacedObject> placed = placed_;
    placed.insert(placed.end(), placed_now.begin(), placed_now.end());
    const std::uint64_t seed =
        request_.options.seed ^ (static_cast<std::uint64_t>(action.object) << 8) ^ robot;
    auto moveClear = [&](const Eigen::VectorXd& start, std::vector<Eigen::VectorXd> goals,
                         std::optional<HeldObject> held, std::uint64_t motion_seed,
                         bool straight_only = false) {
      FreeMotionRequest free;
      free.robot = robot;
      free.start = start;
      free.goals = std::move(goals);
      free.present = &around;
      free.held = std::move(held);
      free.seed = motion_seed;
      free.search_checks = straight_only ? 0 : options_.free_motion_checks;
      free.placed = &placed;
      return free_motions_.plan(world_, model, free, termination_, &out_->stats.checks);
    };
    if (action.grasp_target) {
      if (carry_home_.count(action.object) == 0) return out;
      // Held where it was lifted, the target was in the other arm's way:
      // carry it home instead (if there is no way, it stays lifted).
      if (const auto home = moveClear(motion.path.lift.back(), {model.home}, out.held, seed))
        out.segments.emplace_back(SegmentKind::kTransport, home->path);
      return out;
    }

    // Carry it to the disposal pose (or a delivery to its place), then go home.
    const Eigen::VectorXd& lifted = motion.path.lift.back();
    const Pose X_W_release = action.place
                                 ? releasePoseAbove(*action.place) * out.held.X_TO.inverse()
                                 : request_.disposalPose(robot);
    std::vector<Eigen::VectorXd> disposal =
        kinematics_[robot].solve(model.X_WB.inverse() * X_W_release);
    std::stable_sort(disposal.begin(), disposal.end(), [&](const auto& a, const auto& b) {
      return (a - lifted).cwiseAbs().maxCoeff() < (b - lifted).cwiseAbs().maxCoeff();
    });
    // Lifted kLiftHeight, an object in clutter is still among its
    // neighbours, and every way sideways is a narrow passage for RRT-Connect
    // (a transport that failed took its whole budget to say so). Unless a
    // straight line goes, climb straight up first where that is clear, and
    // go from there.
    std::optional<FreeMotion> carried =
        moveClear(lifted, disposal, out.held, seed, /*straight_only=*/true);
    std::optional<std::vector<Eigen::VectorXd>> climb;
    if (!carried) climb = planStraightUp(model, kinematics_[robot], lifted, kTransportClimb);
    if (climb && pathTouchesNothing(world_, robot, *climb, &around, out.held, &out_->stats.checks,
                                    &placed)) {
      carried = moveClear(climb->back(), disposal, out.held, seed);
      if (carried) carried->path.insert(carried->path.begin(), climb->begin(), climb->end() - 1);
    }
    if (!carried) carried = moveClear(lifted, std::move(disposal), out.held, seed);
    if (!carried) {
      if (termination_.shouldStop())
        return fail(action.object, ExecutionFailure::kTimeLimit, "the time limit came"),
               std::nullopt;
      fail(action.object, ExecutionFailure::kNoTransport,
           model.name + " finds no clear way to " +
               (action.place ? "the place of " : "its disposal pose carrying ") +
               idOf(action.object),
           robot);
      return std::nullopt;
    }
    out.segments.emplace_back(SegmentKind::kTransport, carried->path);
    out.segments.emplace_back(SegmentKind::kRelease,
                              std::vector<Eigen::VectorXd>{carried->path.back()});
    // A delivered object stays: the hand backs off along its approach
    // (the way it came in to grasp, as far), the hand alone may touch the
    // object it let go meanwhile, and the way home keeps clear of it.
    std::vector<Eigen::VectorXd> depart = {carried->path.back()};
    if (action.place) {
      const Pose X_BT_grasp = model.chain.tipPose(motion.path.grasp());
      const Eigen::Vector3d pre_T =
          X_BT_grasp.inverse() * model.chain.tipPose(motion.path.approach.front()).translation();
      const Pose X_BT_release = model.chain.tipPose(depart.front());
      const auto line = kinematics_[robot].straightMove(depart.front(), X_BT_release,
                                                        X_BT_release.linear() * pre_T);
      placed.push_back(PlacedObject{action.object, *action.place, /*hand_may_touch=*/true});
      if (!line || !pathTouchesNothing(world_, robot, *line, &around, std::nullopt,
                                       &out_->stats.checks, &placed)) {
        fail(action.object, ExecutionFailure::kNoRetreat,
             model.name + " cannot back off from " + idOf(action.object) + " at its place", robot);
        return std::nullopt;
      }
      placed.back().hand_may_touch = false;
      depart = *line;
    }
    auto back = moveClear(depart.back(), {model.home}, std::nullopt, seed + 1);
    if (!back) {
      if (termination_.shouldStop())
        return fail(action.object, ExecutionFailure::kTimeLimit, "the time limit came"),
               std::nullopt;
      fail(action.object, ExecutionFailure::kNoRetreat,
           model.name + " finds no clear way home after releasing " + idOf(action.object), robot);
      return std::nullopt;
    }
    back->path.insert(back->path.begin(), depart.begin(), depart.end() - 1);
    out.segments.emplace_back(SegmentKind::kRetreat, back->path);
    return out;
  }

  TimedAction timed(int robot, int action_index, const ActionWaypoints& way) const {
    const TaskAction& action = tasks_.actions[action_index];
    const MotionResult& motion = tasks_.motion(action, robot);
    TimedAction out;
    out.action.kind = action.grasp_target ? ActionKind::kGrasp
                      : action.place      ? ActionKind::kDeliver
                                          : ActionKind::kRemove;
    out.place = action.place;
    out.action.object = action.object;
    out.action.grasp = motion.grasp;
    out.action.obstacles_cleared = action.after[robot];
    out.held = way.held;
    double t = 0.0;
    for (const auto& [kind, path] : way.segments) {
      TrajectorySegment segment{kind, {}};
      const double gripper =
          ceilToControlPeriod(options_.gripper_seconds, limits_[robot].control_period);
      if (kind == SegmentKind::kRelease) {
        segment.points = holdStill(path.front(), t, gripper);
      } else {
        segment.points = timePath(path, limits_[robot], t, options_.sample_dt);
        // The hand closes at the grasp before anything moves on.
        if (kind == SegmentKind::kGrasp)
          segment.points.push_back({segment.points.back().t + gripper, path.back()});
      }
      t = segment.points.back().t;
      if (kind == SegmentKind::kGrasp) out.held_from = t;
      if (kind == SegmentKind::kRelease) out.held_until = t;
      out.action.segments.push_back(std::move(segment));
    }
    return out;
  }

  ArmMotion stillArm(int robot) const {
    return ArmMotion::still(arms_[robot].q, arms_[robot].held);
  }

  // After `action` ran: where its arm stands, and what it holds.
  ArmMotion endOf(const TimedAction& action) const {
    const bool holds = action.action.kind == ActionKind::kGrasp;
    return ArmMotion::still(action.action.segments.back().points.back().q,
                            holds ? std::optional<HeldObject>(action.held) : std::nullopt);
  }

  bool apart(const ArmMotion& arm0, const ArmMotion& arm1) {
    const double resolution =
        options_.coordination.joint_resolution / options_.coordination.max_joint_speed;
    return armsStayApart(world_, arm0, 0.0, arm1, 0.0, resolution, &out_->stats.checks);
  }

  void finish(const TimedAction& timed, int robot) {
    present_.erase(timed.action.object);
    if (timed.place) placed_.push_back(PlacedObject{timed.action.object, *timed.place, false});
    arms_[robot].q = timed.action.segments.back().points.back().q;
    if (timed.action.kind == ActionKind::kGrasp) arms_[robot].held = timed.held;
  }

  PlanStep stepWith(const std::vector<std::pair<int, const TimedAction*>>& acting, double duration,
                    bool split) const {
    PlanStep step;
    step.arms.resize(cell_.robots.size());
    for (const auto& [robot, action] : acting) step.arms[robot] = action->action;
    step.duration_s = duration;
    step.split = split;
    return step;
  }

  // The step as scheduled, else with its actions handed to the other arm
  // (the scheduler counts steps, not where the arms stand): the first
  // assignment that runs wins; when none does, the first one's failure.
  bool runStep(const TaskSequence& sequence, std::size_t index) {
    const TaskStep& step = sequence.steps[index];
    const std::set<int> conflicting_before = conflicting_targets_;
    if (tryStep(step)) return true;
    if (cell_.robots.size() != 2 || out_->reason == ExecutionFailure::kTimeLimit) return false;
    TaskStep swapped;
    swapped.action = {step.action[1], step.action[0]};
    if (!assignable(swapped, sequence, index)) return false;
    const int failed_object = out_->failed_object, failed_robot = out_->failed_robot;
    const ExecutionFailure reason = out_->reason;
    const std::string detail = out_->detail;
    const std::set<int> conflicting_first = conflicting_targets_;
    conflicting_targets_ = conflicting_before;
    if (tryStep(swapped)) {  // what the first try blamed was not in the way after all
      out_->failed_object = -1;
      out_->failed_robot = -1;
      out_->reason = ExecutionFailure::kNone;
      out_->detail.clear();
      return true;
    }
    if (out_->reason == ExecutionFailure::kTimeLimit) return false;
    // Both failed: report the scheduled one, and carry home what either blamed.
    if (out_->reason == ExecutionFailure::kArmConflict && reason != ExecutionFailure::kArmConflict)
      return false;
    conflicting_targets_.insert(conflicting_first.begin(), conflicting_first.end());
    out_->failed_object = failed_object;
    out_->failed_robot = failed_robot;
    out_->reason = reason;
    out_->detail = detail;
    return false;
  }

  // Can each arm take the action `step` gives it, now?
  bool assignable(const TaskStep& step, const TaskSequence& sequence, std::size_t index) const {
    for (std::size_t r = 0; r < step.action.size(); ++r) {
      const int a = step.action[r];
      if (a < 0) continue;
      const TaskAction& action = tasks_.actions[a];
      const int robot = static_cast<int>(r);
      if (std::find(action.capable.begin(), action.capable.end(), robot) == action.capable.end())
        return false;
      if (arms_[r].held) return false;  // done: it holds its target
      const MotionResult& motion = tasks_.motion(action, robot);
      if (!motion.path.complete()) return false;
      for (int o : action.after[r])
        if (present_.contains(o)) return false;  // its way is not clear yet
      if (action.grasp_target) {                 // a grasp ends the arm's work
        for (std::size_t k = index + 1; k < sequence.steps.size(); ++k)
          if (sequence.steps[k].action[r] >= 0) return false;
      }
    }
    return true;
  }

  bool tryStep(const TaskStep& step) {
    const int robots = static_cast<int>(cell_.robots.size());
    std::vector<std::optional<TimedAction>> actions(robots);
    for (int r = 0; r < robots; ++r) {
      const int a = step.action[r];
      if (a < 0) continue;
      std::vector<PlacedObject> placed_now;  // by the other arms, this step
      for (int other = 0; other < robots; ++other) {
        const int b = step.action[other];
        if (other != r && b >= 0 && tasks_.actions[b].place)
          placed_now.push_back(
              PlacedObject{tasks_.actions[b].object, *tasks_.actions[b].place, false});
      }
      auto started = Clock::now();
      std::optional<ActionWaypoints> way;
      {
        const StageScope stage(Stage::kSegments);
        way = waypoints(r, tasks_.actions[a], placed_now);
      }
      out_->stats.segments_s += secondsSince(started);
      if (!way) return false;
      started = Clock::now();
      {
        const StageScope stage(Stage::kTiming);
        actions[r] = timed(r, a, *way);
      }
      out_->stats.timing_s += secondsSince(started);
    }
    const auto started = Clock::now();
    const StageScope stage(Stage::kCoordination);
    const bool ok = robots == 2 ? coordinate(&actions) : placeAlone(&actions);
    out_->stats.coordination_s += secondsSince(started);
    return ok;
  }

  bool placeAlone(std::vector<std::optional<TimedAction>>* actions) {
    for (std::size_t r = 0; r < actions->size(); ++r) {
      if (!(*actions)[r]) continue;
      const TimedAction& action = *(*actions)[r];
      out_->plan.steps.push_back(
          stepWith({{static_cast<int>(r), &action}}, action.action.endTime(), false));
      finish(action, static_cast<int>(r));
    }
    return true;
  }

  bool coordinate(std::vector<std::optional<TimedAction>>* actions) {
    auto& first = (*actions)[0];
    auto& second = (*actions)[1];
    if (!first && !second) return true;
    if (first && second) {
      const Coordination timing =
          coordinateArms(world_, first->motion(), second->motion(), options_.coordination);
      out_->stats.checks += timing.checks;
      if (timing.feasible) {
        if (timing.delayed >= 0) (*actions)[timing.delayed]->delay(timing.delay_s);
        out_->plan.steps.push_back(
            stepWith({{0, &*first}, {1, &*second}}, timing.duration_s, false));
        finish(*first, 0);
        finish(*second, 1);
        return true;
      }
      // No timing keeps them apart: one after the other, in the order that works.
      for (const int lead : {0, 1}) {
        const TimedAction& a = *(*actions)[lead];
        const TimedAction& b = *(*actions)[1 - lead];
        const ArmMotion a_moving = a.motion(), b_moving = b.motion(), a_done = endOf(a),
                        b_waiting = stillArm(1 - lead);
        const bool a_clear = lead == 0 ? apart(a_moving, b_waiting) : apart(b_waiting, a_moving);
        const bool b_clear =
            a_clear && (lead == 0 ? apart(a_done, b_moving) : apart(b_moving, a_done));
        if (!b_clear) continue;
        out_->plan.steps.push_back(stepWith({{lead, &a}}, a.action.endTime(), true));
        out_->plan.steps.push_back(stepWith({{1 - lead, &b}}, b.action.endTime(), true));
        ++out_->stats.split_steps;
        finish(a, lead);
        finish(b, 1 - lead);
        return true;
      }
      for (const TimedAction* action : {&*first, &*second})
        if (action->action.kind == ActionKind::kGrasp)
          conflicting_targets_.insert(action->action.object);
      for (const ArmState& arm : arms_)
        if (arm.held) conflicting_targets_.insert(arm.held->object);
      return fail(first->action.object, ExecutionFailure::kArmConflict,
                  "no timing or order of " + cell_.robots[0].name + " taking " +
                      idOf(first->action.object) + " and " + cell_.robots[1].name + " taking " +
                      idOf(second->action.object) + " keeps the arms apart");
    }
    const int mover = first ? 0 : 1;
    const TimedAction& action = first ? *first : *second;
    const ArmMotion moving = action.motion(), waiting = stillArm(1 - mover);
    if (!(mover == 0 ? apart(moving, waiting) : apart(waiting, moving))) {
      if (arms_[1 - mover].held) {
        conflicting_targets_.insert(arms_[1 - mover].held->object);
        out_->blocking_object = arms_[1 - mover].held->object;
        out_->blocking_robot = 1 - mover;
      }
      if (action.action.kind == ActionKind::kGrasp)
        conflicting_targets_.insert(action.action.object);
      return fail(action.action.object, ExecutionFailure::kArmConflict,
                  cell_.robots[mover].name + " taking " + idOf(action.action.object) +
                      " runs into " + cell_.robots[1 - mover].name + " standing still",
                  mover);
    }
    out_->plan.steps.push_back(stepWith({{mover, &action}}, action.action.endTime(), false));
    finish(action, mover);
    return true;
  }

  const PlanRequest& request_;
  const Cell& cell_;
  const CollisionWorld& world_;
  const TaskPlan& tasks_;
  const Termination& termination_;
  ExecutionOptions options_;
  const std::set<int>& carry_home_;
  FreeMotionMemo& free_motions_;
  ExecutionOutcome* out_;
  std::set<int> conflicting_targets_;
  ObjectSet present_;
  std::vector<PlacedObject> placed_;  // targets delivered so far, at their places
  std::vector<ArmState> arms_;
  std::vector<ArmKinematics> kinematics_;
  std::vector<JointLimits> limits_;
};

}  // namespace

ExecutionOutcome buildExecutablePlan(const PlanRequest& request, const CollisionWorld& world,
                                     const TaskPlan& tasks, const TaskSequence& sequence,
                                     const Termination& termination,
                                     const ExecutionOptions& options, FreeMotionMemo* free_motions,
                                     KinematicsMemory* kinematics) {
  FreeMotionMemo own;
  if (!free_motions) free_motions = &own;
  // Targets are held where they were lifted unless that is in the other
  // arm's way; then the plan is built again with them carried home.
  std::set<int> carry_home;
  ExecutionStats spent;
  for (;;) {
    ExecutionOutcome out;
    Builder builder(request, world, tasks, termination, options, carry_home, free_motions,
                    kinematics, &out);
    out.executable = builder.run(sequence);
    spent.segments_s += out.stats.segments_s;
    spent.timing_s += out.stats.timing_s;
    spent.coordination_s += out.stats.coordination_s;
    spent.checks += out.stats.checks;
    const std::size_t before = carry_home.size();
    if (!out.executable && out.reason == ExecutionFailure::kArmConflict)
      carry_home.insert(builder.conflictingTargets().begin(), builder.conflictingTargets().end());
    if (out.executable || carry_home.size() == before) {
      spent.split_steps = out.stats.split_steps;
      out.stats = spent;
      if (!out.executable) out.plan.steps.clear();
      return out;
    }
  }
}

}  // namespace reachgraph
