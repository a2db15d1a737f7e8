#include "planning/verify/plan_checker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "planning/scene/grasps.h"
#include "planning/verify/detail/plan_replay.h"

namespace reachgraph {

namespace detail {

namespace {

CollisionWorldOptions worldOptions(const PlanCheckOptions& options) {
  CollisionWorldOptions world;
  world.self_collision = options.self_collision;
  return world;
}

}  // namespace

PlanReplay::PlanReplay(const PlanRequest& request, const PlanCheckOptions& options,
                       PlanCheckReport* report)
    : request_(request),
      cell_(*request.cell),
      options_(options),
      report_(report),
      world_(cell_, request.objects, worldOptions(options)),
      objects_(request.objects.size()) {
  for (const RobotModel& robot : cell_.robots) arms_.push_back(robot.home);
  for (std::size_t i = 0; i < request.objects.size(); ++i)
    if (!request.objects[i].movable)
      objects_[i].place = Place::kGone;  // never "on the table" as removable
}

void PlanReplay::run(const ExecutablePlan& plan) {
  for (std::size_t s = 0; s < plan.steps.size(); ++s)
    runStep(static_cast<int>(s) + 1, plan.steps[s]);
  for (const Target& target : request_.targets) {
    const auto& expected = options_.held_targets;
    if (!expected.empty() &&
        std::find(expected.begin(), expected.end(), target.object) == expected.end())
      continue;
    const int object = request_.objectIndex(target.object);
    const ObjectState& state = objects_.at(static_cast<std::size_t>(object));
    if (!target.places.empty()) {
      if (state.place != Place::kPlaced)
        add(0, "", 0.0, ViolationKind::kTargetNotHeld, {target.object},
            "target " + target.object + " is not at its place at the end");
    } else if (state.place != Place::kHeld) {
      add(0, "", 0.0, ViolationKind::kTargetNotHeld, {target.object},
          "target " + target.object + " is not in a hand at the end");
    } else if (target.robot && cell_.robots[state.robot].name != *target.robot) {
      add(0, cell_.robots[state.robot].name, 0.0, ViolationKind::kWrongRobot, {target.object},
          "target " + target.object + " ends in " + cell_.robots[state.robot].name +
              "'s hand, not " + *target.robot + "'s");
    }
  }
}

void PlanReplay::add(int step, const std::string& robot, double t, ViolationKind kind,
                     std::vector<std::string> objects, const std::string& message) {
  report_->violations.push_back({step, robot, t, t, kind, std::move(objects), message});
}

// Shape, object and pose checks of one action; false when it cannot be replayed.
bool PlanReplay::prepare(int step, int robot, const ArmAction& action, Replay* replay) {
  const std::string& arm = name(robot);
  replay->action = &action;
  if (action.object < 0 || action.object >= static_cast<int>(request_.objects.size())) {
    add(step, arm, 0.0, ViolationKind::kMalformed, {}, "the action names no object of the request");
    return false;
  }
  const SceneObject& object = request_.objects[action.object];
  if (!object.movable) {
    add(step, arm, 0.0, ViolationKind::kAbsentObject, {object.id},
        object.id + " is fixed: it cannot be taken");
    return false;
  }
  if (objects_[action.object].place != Place::kOnTable) {
    add(step, arm, 0.0, ViolationKind::kAbsentObject, {object.id},
        object.id + " is no longer on the table");
    return false;
  }
  for (const ObjectState& other : objects_) {
    if (other.place == Place::kHeld && other.robot == robot) {
      add(step, arm, 0.0, ViolationKind::kHandOccupied, {object.id, id(other.held.object)},
          arm + " still holds " + id(other.held.object) + " and cannot take " + object.id);
      return false;
    }
  }
  bool is_target = false;
  const Target* delivered = nullptr;  // the target, when it has places
  for (const Target& target : request_.targets) {
    if (target.object != object.id) continue;
    is_target = true;
    if (!target.places.empty()) delivered = &target;
    if (target.robot && *target.robot != arm)
      add(step, arm, 0.0, ViolationKind::kWrongRobot, {object.id},
          "target " + object.id + " is for " + *target.robot);
  }
  if (action.kind == ActionKind::kGrasp && (!is_target || delivered))
    add(step, arm, 0.0, ViolationKind::kNotATarget, {object.id},
        object.id + (delivered ? " is to be put at its place, not held"
                               : " is grasped to hold, but it is no target"));
  if (action.kind == ActionKind::kDeliver && !delivered)
    add(step, arm, 0.0, ViolationKind::kNotATarget, {object.id},
        object.id + " is delivered, but it is no target with a place");
  if (action.kind == ActionKind::kRemove && is_target)
    add(step, arm, 0.0, ViolationKind::kNotATarget, {object.id},
        "target " + object.id + " is thrown away");

  const std::vector<SegmentKind> expected =
      action.kind == ActionKind::kGrasp
          ? std::vector<SegmentKind>{SegmentKind::kApproach, SegmentKind::kGrasp,
                                     SegmentKind::kLift}
          : std::vector<SegmentKind>{SegmentKind::kApproach, SegmentKind::kGrasp,
                                     SegmentKind::kLift,     SegmentKind::kTransport,
                                     SegmentKind::kRelease,  SegmentKind::kRetreat};
  // A target may be carried home after its lift, out of the other arm's way.
  std::vector<SegmentKind> wanted = expected;
  if (action.kind == ActionKind::kGrasp && action.segments.size() == 4)
    wanted.push_back(SegmentKind::kTransport);
  bool same = action.segments.size() == wanted.size();
  for (std::size_t i = 0; same && i < wanted.size(); ++i)
    same = action.segments[i].kind == wanted[i];
  if (!same) {
    std::string names;
    for (SegmentKind kind : expected)
      names += std::string(names.empty() ? "" : ", ") + segmentKindName(kind);
    add(step, arm, 0.0, ViolationKind::kMalformed, {object.id},
        "the segments must be " + names +
            (action.kind == ActionKind::kGrasp ? " (and may end with transport)" : ""));
    return false;
  }
  const int dof = cell_.robots[robot].chain.dof();
  for (const TrajectorySegment& segment : action.segments) {
    if (segment.points.empty()) {
      add(step, arm, 0.0, ViolationKind::kMalformed, {object.id},
          std::string(segmentKindName(segment.kind)) + " has no points");
      return false;
    }
    for (const TrajectoryPoint& point : segment.points) {
      if (point.q.size() != dof || !point.q.allFinite() || !std::isfinite(point.t)) {
        add(step, arm, point.t, ViolationKind::kMalformed, {object.id},
            "a point without " + std::to_string(dof) + " finite joint values");
        return false;
      }
    }
    if (!replay->points.empty()) {
      const TrajectoryPoint& last = replay->points.back();
      const TrajectoryPoint& first = segment.points.front();
      if (first.t != last.t || (first.q - last.q).cwiseAbs().maxCoeff() > kSameConfiguration)
        add(step, arm, first.t, ViolationKind::kDiscontinuity, {object.id},
            std::string(segmentKindName(segment.kind)) +
                " does not begin where the segment before ends");
    }
    for (const TrajectoryPoint& point : segment.points) {
      replay->points.push_back(point);
      replay->kinds.push_back(segment.kind);
    }
    if (segment.kind == SegmentKind::kGrasp) replay->grasp_end = segment.points.back().t;
    if (segment.kind == SegmentKind::kRelease) replay->release_end = segment.points.back().t;
  }
  if (replay->points.front().t < 0.0)
    add(step, arm, replay->points.front().t, ViolationKind::kMalformed, {object.id},
        "a point before the step starts");
  if ((replay->points.front().q - arms_[robot]).cwiseAbs().maxCoeff() > kSameConfiguration)
    add(step, arm, replay->points.front().t, ViolationKind::kDiscontinuity, {object.id},
        "the action does not start where " + arm + " stands");

  // The grasp it names, and where it lets go.
  const Eigen::VectorXd& q_grasp = action.segments[1].points.back().q;
  const Pose X_WT = tipPose(robot, q_grasp);
  AutoGraspOptions grasp_options;
  grasp_options.count = request_.options.grasps_per_object;
  const std::vector<Grasp> grasps = graspsOf(object, grasp_options);
  if (action.grasp < 0 || action.grasp >= static_cast<int>(grasps.size())) {
    add(step, arm, replay->grasp_end, ViolationKind::kWrongGrasp, {object.id},
        "grasp " + std::to_string(action.grasp) + " is not one of " + object.id + "'s " +
            std::to_string(grasps.size()));
  } else {
    const Pose X_WG = object.X_WO * grasps[action.grasp].X_OG;
    if (translationDistance(X_WT, X_WG) > options_.pose_tolerance ||
        rotationDistance(X_WT, X_WG) > 10 * options_.pose_tolerance)
      add(step, arm, replay->grasp_end, ViolationKind::kWrongGrasp, {object.id},
          "the hand closes " + fixed3(1000 * translationDistance(X_WT, X_WG)) + " mm from grasp " +
              std::to_string(action.grasp) + " of " + object.id);
  }
  if (action.kind == ActionKind::kDeliver) {
    // Let go above one of its places, then backed off the way it came in:
    // the pre-grasp's offset from the grasp, in the tip frame, from the
    // release on.
    const Pose X_WR = tipPose(robot, action.segments[4].points.front().q);
    replay->X_WO_release = X_WR * (X_WT.inverse() * object.X_WO);
    replay->X_WO_rest = replay->X_WO_release;
    replay->release_tip = X_WR.translation();
    const Eigen::Vector3d pre_T =
        X_WT.inverse() * tipPose(robot, action.segments[1].points.front().q).translation();
    replay->backed_off_tip = X_WR * pre_T;
  }
  if (action.kind == ActionKind::kDeliver && delivered) {
    double nearest = kInfinity;
    const Pose* rest = nullptr;  // the place it was let go above
    for (const Pose& X_WP : delivered->places) {
      const Pose X_WP_release = releasePoseAbove(X_WP);
      if (rotationDistance(replay->X_WO_release, X_WP_release) > 10 * options_.pose_tolerance)
        continue;
      const double distance = translationDistance(replay->X_WO_release, X_WP_release);
      if (distance < nearest) rest = &X_WP;
      nearest = std::min(nearest, distance);
    }
    // Let go above a place, it comes to rest there; anywhere else, it stays
    // where it was let go (and is reported).
    replay->X_WO_rest = rest && nearest <= options_.pose_tolerance ? *rest : replay->X_WO_release;
    if (nearest > options_.pose_tolerance)
      add(step, arm, action.segments[4].points.front().t, ViolationKind::kWrongPlace, {object.id},
          object.id + " is put down " +
              (nearest < kInfinity ? fixed3(100 * nearest) + " cm from its nearest place"
                                   : "turned from every place of its"));
  }
  if (action.kind == ActionKind::kRemove) {
    const Pose X_WD = request_.disposalPose(robot);
    const Pose X_WR = tipPose(robot, action.segments[4].points.front().q);
    if (translationDistance(X_WR, X_WD) > options_.pose_tolerance ||
        rotationDistance(X_WR, X_WD) > 10 * options_.pose_tolerance)
      add(step, arm, action.segments[4].points.front().t, ViolationKind::kWrongDisposal,
          {object.id},
          object.id + " is released " + fixed3(100 * translationDistance(X_WR, X_WD)) +
              " cm from " + arm + "'s disposal pose");
  }
  replay->z_grasp = X_WT.translation().z();
  const double rise =
      tipPose(robot, action.segments[2].points.back().q).translation().z() - replay->z_grasp;
  if (rise < kLiftHeight - options_.pose_tolerance)
    add(step, arm, action.segments[2].points.back().t, ViolationKind::kNotLifted, {object.id},
        object.id + " is lifted " + fixed3(100 * rise) + " cm, not " + fixed3(100 * kLiftHeight));
  replay->held = HeldObject{action.object, X_WT.inverse() * object.X_WO};
  // An arm sent outside its joint limits is not replayed: the points may
  // be anywhere, and sampling between them at 0.01 rad could take forever.
  return checkLimits(step, robot, *replay);
}

// False when a point is outside the joint limits.
bool PlanReplay::checkLimits(int step, int robot, const Replay& replay) {
  const KinematicChain& chain = cell_.robots[robot].chain;
  const double accel =
      cell_.robots[robot].max_joint_acceleration * (1 + options_.limit_tolerance) + 1e-9;
  const std::string& arm = name(robot);
  const std::string& object = id(replay.action->object);
  std::set<ViolationKind> reported;
  auto once = [&](ViolationKind kind, double t, const std::string& message) {
    if (reported.insert(kind).second) add(step, arm, t, kind, {object}, message);
  };
  const auto& p = replay.points;
  // A controller runs a servo for whole cycles: a point between two of them
  // is reached early or late by up to a cycle.
  const double period = cell_.robots[robot].control_period_s;
  for (const TrajectoryPoint& point : p) {
    const double cycles = point.t / period;
    if (std::abs(cycles - std::round(cycles)) > 1e-6)
      once(ViolationKind::kOffControlPeriod, point.t,
           "a point at " + fixed3(point.t) + " s is not on " + arm + "'s " + fixed3(1000 * period) +
               " ms control cycle");
  }
  for (const TrajectoryPoint& point : p) {
    for (int j = 0; j < chain.dof(); ++j) {
      const ChainJoint& joint = chain.joints()[j];
      if (point.q[j] < joint.lower - 1e-9 || point.q[j] > joint.upper + 1e-9)
        once(ViolationKind::kJointLimit, point.t,
             joint.name + " at " + fixed3(point.q[j]) + " is outside its limits");
    }
  }
  // Velocities over each interval (zero-length ones are the same instant),
  // accelerations between neighbouring intervals.
  Eigen::VectorXd previous_v;
  double previous_dt = 0.0;
  bool first = true;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double dt = p[i].t - p[i - 1].t;
    const Eigen::VectorXd dq = p[i].q - p[i - 1].q;
    if (dt < 0.0) {
      once(ViolationKind::kMalformed, p[i].t, "time runs backwards");
      continue;
    }
    if (dt == 0.0) {
      if (dq.cwiseAbs().maxCoeff() > kSameConfiguration)
        once(ViolationKind::kDiscontinuity, p[i].t, "the arm jumps with no time to move");
      continue;
    }
    if (dt > options_.max_point_interval && dq.cwiseAbs().maxCoeff() > kSameConfiguration)
      once(ViolationKind::kSparsePoints, p[i - 1].t,
           "points " + fixed3(dt) +
               " s apart while moving: speeds and accelerations between them are not known");
    const Eigen::VectorXd v = dq / dt;
    for (int j = 0; j < chain.dof(); ++j) {
      if (std::abs(v[j]) > chain.joints()[j].velocity * (1 + options_.limit_tolerance) + 1e-9)
        once(ViolationKind::kVelocityLimit, p[i - 1].t,
             chain.joints()[j].name + " moves at " + fixed3(std::abs(v[j])) + " rad/s, over its " +
                 fixed3(chain.joints()[j].velocity));
    }
    if (first) {
      if ((v.cwiseAbs().array() > 0.5 * accel * dt).any())
        once(ViolationKind::kNotAtRest, p[i - 1].t, "the action does not start at rest");
      first = false;
    } else {
      const Eigen::VectorXd a = (v - previous_v) / (0.5 * (dt + previous_dt));
      if (a.cwiseAbs().maxCoeff() > accel)
        once(ViolationKind::kAccelerationLimit, p[i - 1].t,
             "accelerates at " + fixed3(a.cwiseAbs().maxCoeff()) + " rad/s², over " +
                 fixed3(cell_.robots[robot].max_joint_acceleration));
    }
    previous_v = v;
    previous_dt = dt;
  }
  if (!first && (previous_v.cwiseAbs().array() > 0.5 * accel * previous_dt).any())
    once(ViolationKind::kNotAtRest, p.back().t, "the action does not end at rest");
  return reported.count(ViolationKind::kJointLimit) == 0;
}

void PlanReplay::runStep(int step, const PlanStep& plan_step) {
  const int robots = static_cast<int>(cell_.robots.size());
  if (static_cast<int>(plan_step.arms.size()) != robots) {
    add(step, "", 0.0, ViolationKind::kMalformed, {}, "the step does not have one entry per robot");
    return;
  }
  std::vector<std::optional<Replay>> replays(robots);
  std::set<int> taken;
  for (int r = 0; r < robots; ++r) {
    if (!plan_step.arms[r]) continue;
    const int object = plan_step.arms[r]->object;
    if (object >= 0 && object < static_cast<int>(request_.objects.size()) &&
        !taken.insert(object).second) {
      add(step, name(r), 0.0, ViolationKind::kAbsentObject, {id(plan_step.arms[r]->object)},
          "both arms take the same object");
      continue;
    }
    Replay replay;
    if (prepare(step, r, *plan_step.arms[r], &replay)) replays[r] = std::move(replay);
  }
  double end = 0.0;
  for (const auto& replay : replays)
    if (replay) end = std::max(end, replay->end());
  if (plan_step.duration_s + 1e-9 < end)
    add(step, "", plan_step.duration_s, ViolationKind::kStepDuration, {},
        "the step lasts " + fixed3(plan_step.duration_s) + " s but its trajectories run " +
            fixed3(end) + " s");
  replayCollisions(step, replays, end);
  for (int r = 0; r < robots; ++r) {
    if (!replays[r]) continue;
    const Replay& replay = *replays[r];
    arms_[r] = replay.points.back().q;
    // Taken only if it was lifted off the table; else it stays there.
    ObjectState& state = objects_[replay.action->object];
    if (!replay.lifted)
      state.place = Place::kOnTable;
    else if (replay.action->kind == ActionKind::kRemove)
      state.place = Place::kGone;
    else if (replay.action->kind == ActionKind::kDeliver)
      state = ObjectState{Place::kPlaced, -1, replay.held, replay.X_WO_rest};
    else
      state = ObjectState{Place::kHeld, r, replay.held};
  }
}

}  // namespace detail

PlanCheckReport checkPlan(const PlanRequest& request, const ExecutablePlan& plan,
                          const PlanCheckOptions& options) {
  PlanCheckReport report;
  detail::PlanReplay checker(request, options, &report);
  checker.run(plan);
  return report;
}

const ArmAction* violatedAction(const ExecutablePlan& plan, const Cell& cell,
                                const PlanViolation& violation) {
  if (violation.step < 1 || static_cast<std::size_t>(violation.step) > plan.steps.size())
    return nullptr;
  const int robot = violation.robot.empty() ? -1 : cell.robotIndex(violation.robot);
  if (robot < 0) return nullptr;
  const auto& action = plan.steps[violation.step - 1].arms[robot];
  return action ? &*action : nullptr;
}

}  // namespace reachgraph
