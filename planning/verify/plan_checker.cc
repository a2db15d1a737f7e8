#include "planning/verify/plan_checker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "planning/collision/collision_world.h"
#include "planning/scene/grasps.h"

namespace reachgraph {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kSameConfiguration = 1e-6;  // rad: where an action must start

std::string fixed3(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

enum class Place { kOnTable, kHeld, kGone };

struct ObjectState {
  Place place = Place::kOnTable;
  int robot = -1;  // holding it
  HeldObject held;
};

// One arm's action in one step, flattened for replay.
struct Replay {
  const ArmAction* action = nullptr;
  std::vector<TrajectoryPoint> points;
  std::vector<SegmentKind> kinds;  // of each point's segment
  double grasp_end = kInfinity;    // the hand has closed
  double release_end = kInfinity;  // the hand has opened at the disposal pose
  double z_grasp = 0.0;            // tip height at the grasp
  HeldObject held;
  bool lifted = false;  // latched when the object leaves its support

  double end() const { return points.empty() ? 0.0 : points.back().t; }

  // Linear in time between points; the first point before, the last after.
  Eigen::VectorXd at(double t) const {
    if (t <= points.front().t) return points.front().q;
    if (t >= points.back().t) return points.back().q;
    const std::size_t i = static_cast<std::size_t>(
        std::lower_bound(points.begin(), points.end(), t,
                         [](const TrajectoryPoint& p, double v) { return p.t < v; }) -
        points.begin());
    const double span = points[i].t - points[i - 1].t;
    if (span <= 0.0) return points[i].q;
    return points[i - 1].q + (points[i].q - points[i - 1].q) * ((t - points[i - 1].t) / span);
  }
  // The segment running at t; at a boundary, the one that begins there.
  SegmentKind kindAt(double t) const {
    const auto after = std::upper_bound(points.begin(), points.end(), t,
                                        [](double v, const TrajectoryPoint& p) { return v < p.t; });
    return kinds[after == points.begin() ? 0
                                         : static_cast<std::size_t>(after - points.begin()) - 1];
  }
};

CollisionWorldOptions worldOptions(const PlanCheckOptions& options) {
  CollisionWorldOptions world;
  world.self_collision = options.self_collision;
  return world;
}

class Checker {
 public:
  Checker(const PlanRequest& request, const PlanCheckOptions& options, PlanCheckReport* report)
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

  void run(const ExecutablePlan& plan) {
    for (std::size_t s = 0; s < plan.steps.size(); ++s)
      runStep(static_cast<int>(s) + 1, plan.steps[s]);
    for (const Target& target : request_.targets) {
      const auto& expected = options_.held_targets;
      if (!expected.empty() &&
          std::find(expected.begin(), expected.end(), target.object) == expected.end())
        continue;
      const int object = request_.objectIndex(target.object);
      const ObjectState& state = objects_.at(static_cast<std::size_t>(object));
      if (state.place != Place::kHeld) {
        add(0, "", 0.0, ViolationKind::kTargetNotHeld, {target.object},
            "target " + target.object + " is not in a hand at the end");
      } else if (target.robot && cell_.robots[state.robot].name != *target.robot) {
        add(0, cell_.robots[state.robot].name, 0.0, ViolationKind::kWrongRobot, {target.object},
            "target " + target.object + " ends in " + cell_.robots[state.robot].name +
                "'s hand, not " + *target.robot + "'s");
      }
    }
  }

 private:
  void add(int step, const std::string& robot, double t, ViolationKind kind,
           std::vector<std::string> objects, const std::string& message) {
    report_->violations.push_back({step, robot, t, t, kind, std::move(objects), message});
  }

  const std::string& id(int object) const { return request_.objects[object].id; }
  const std::string& name(int robot) const { return cell_.robots[robot].name; }

  Pose tipPose(int robot, const Eigen::VectorXd& q) const {
    return cell_.robots[robot].X_WB * cell_.robots[robot].chain.tipPose(q);
  }

  // Shape, object and pose checks of one action; false when it cannot be replayed.
  bool prepare(int step, int robot, const ArmAction& action, Replay* replay) {
    const std::string& arm = name(robot);
    replay->action = &action;
    if (action.object < 0 || action.object >= static_cast<int>(request_.objects.size())) {
      add(step, arm, 0.0, ViolationKind::kMalformed, {},
          "the action names no object of the request");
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
    for (const Target& target : request_.targets) {
      if (target.object != object.id) continue;
      is_target = true;
      if (target.robot && *target.robot != arm)
        add(step, arm, 0.0, ViolationKind::kWrongRobot, {object.id},
            "target " + object.id + " is for " + *target.robot);
    }
    if (action.kind == ActionKind::kGrasp && !is_target)
      add(step, arm, 0.0, ViolationKind::kNotATarget, {object.id},
          object.id + " is grasped to hold, but it is no target");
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
            "the hand closes " + fixed3(1000 * translationDistance(X_WT, X_WG)) +
                " mm from grasp " + std::to_string(action.grasp) + " of " + object.id);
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
  bool checkLimits(int step, int robot, const Replay& replay) {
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
               chain.joints()[j].name + " moves at " + fixed3(std::abs(v[j])) +
                   " rad/s, over its " + fixed3(chain.joints()[j].velocity));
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

  void runStep(int step, const PlanStep& plan_step) {
    const int robots = static_cast<int>(cell_.robots.size());
    if (static_cast<int>(plan_step.arms.size()) != robots) {
      add(step, "", 0.0, ViolationKind::kMalformed, {},
          "the step does not have one entry per robot");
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
      else
        state = ObjectState{Place::kHeld, r, replay.held};
    }
  }

  // The arm at time t: where it is, and the object it has (and its phase).
  Eigen::VectorXd configuration(int robot, const std::optional<Replay>& replay, double t) const {
    return replay ? replay->at(t) : arms_[robot];
  }

  void replayCollisions(int step, std::vector<std::optional<Replay>>& replays, double end) {
    const int robots = static_cast<int>(cell_.robots.size());
    std::vector<double> times = {0.0, end};
    for (const auto& replay : replays)
      if (replay)
        for (const TrajectoryPoint& point : replay->points)
          times.push_back(std::clamp(point.t, 0.0, end));
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());

    std::map<std::string, std::size_t>
        open;  // violations seen at the sample before, by what they are
    // Per arm without an action this step: its last check, and what was on
    // the table then (its configuration and what it holds stay as they are).
    struct Standing {
      ObjectSet present;
      int held = -1;
      RobotContacts contacts;
    };
    std::vector<std::optional<Standing>> standing(static_cast<std::size_t>(robots));
    auto sampleAt = [&](double t) {
      std::map<std::string, std::size_t> now;
      auto report = [&](int robot, ViolationKind kind, std::vector<std::string> objects,
                        const std::string& message) {
        std::string key = std::to_string(robot) + "/" + std::to_string(static_cast<int>(kind));
        for (const auto& o : objects) key += "/" + o;
        const auto found = open.find(key);
        if (found != open.end()) {
          report_->violations[found->second].until = t;
          now[key] = found->second;
          return;
        }
        add(step, robot >= 0 ? name(robot) : "", t, kind, std::move(objects), message);
        now[key] = report_->violations.size() - 1;
      };
      std::vector<Eigen::VectorXd> q(robots);
      for (int r = 0; r < robots; ++r) {
        q[r] = configuration(r, replays[r], t);
        auto& replay = replays[r];
        if (!replay) continue;
        ObjectState& state = objects_[replay->action->object];
        const SegmentKind kind = replay->kindAt(t);
        if (!replay->lifted && t >= replay->grasp_end && kind != SegmentKind::kGrasp &&
            tipPose(r, q[r]).translation().z() - replay->z_grasp >= kLiftOffHeight) {
          replay->lifted = true;
          state = ObjectState{Place::kHeld, r, replay->held};
        }
        if (t >= replay->release_end && state.place == Place::kHeld) state.place = Place::kGone;
      }
      ObjectSet present(world_.objectCount());
      for (std::size_t i = 0; i < objects_.size(); ++i)
        if (objects_[i].place == Place::kOnTable) present.insert(static_cast<int>(i));
      std::vector<std::optional<HeldObject>> held(robots);
      for (const ObjectState& state : objects_)
        if (state.place == Place::kHeld) held[state.robot] = state.held;

      for (int r = 0; r < robots; ++r) {
        RobotCheckOptions check;
        check.present = &present;
        check.held = held[r];
        const auto& replay = replays[r];
        SegmentKind kind = SegmentKind::kRetreat;
        if (replay && present.contains(replay->action->object)) {
          check.grasp_object = replay->action->object;
          kind = replay->kindAt(t);
        }
        // An arm that stands still this step touches the same things until
        // what is on the table changes: checked again only then.
        std::optional<Standing>* still = replay ? nullptr : &standing[static_cast<std::size_t>(r)];
        RobotContacts contacts;
        const int holding = held[r] ? held[r]->object : -1;
        if (still && *still && (*still)->present == present && (*still)->held == holding) {
          contacts = (*still)->contacts;
        } else {
          ++report_->collision_checks;
          contacts = world_.checkRobot(r, q[r], check);
          if (contacts.fixed) {
            check.collect_fixed = true;
            contacts = world_.checkRobot(r, q[r], check);
          }
          if (still) *still = Standing{present, holding, contacts};
        }
        if (contacts.fixed) {
          std::vector<std::string> hit;
          for (int f : contacts.fixed_hits) hit.push_back(world_.fixedId(f));
          report(r, ViolationKind::kFixed, hit,
                 name(r) + (held[r] ? " or what it holds" : "") + " touches fixed geometry");
        }
        if (contacts.self) report(r, ViolationKind::kSelf, {}, name(r) + " touches itself");
        if (!contacts.removable.empty()) {
          std::vector<std::string> ids;
          for (int o : contacts.removable.elements()) ids.push_back(id(o));
          report(r, ViolationKind::kObject, ids,
                 name(r) + (held[r] ? " or what it holds" : "") + " touches objects on the table");
        }
        const bool hand_may_touch = kind == SegmentKind::kGrasp || kind == SegmentKind::kLift;
        if (check.grasp_object >= 0 &&
            (contacts.grasp_object_by_arm || (contacts.grasp_object_by_hand && !hand_may_touch)))
          report(r, ViolationKind::kGraspedObject, {id(check.grasp_object)},
                 name(r) + " touches " + id(check.grasp_object) +
                     (contacts.grasp_object_by_arm ? " with its arm" : " before the grasp"));
      }
      if (robots == 2) {
        ++report_->collision_checks;
        if (world_.robotsCollide(q[0], q[1], held[0], held[1]))
          report(-1, ViolationKind::kArms, {}, "the arms touch each other");
      }
      open = std::move(now);
    };

    for (std::size_t i = 0; i + 1 < times.size(); ++i) {
      const double ta = times[i], tb = times[i + 1];
      int pieces = 1;
      for (int r = 0; r < robots; ++r) {
        if (!replays[r]) continue;
        const Eigen::VectorXd qa = replays[r]->at(ta), qb = replays[r]->at(tb);
        const double joint = (qb - qa).cwiseAbs().maxCoeff() / options_.joint_resolution;
        const double tool = (tipPose(r, qb).translation() - tipPose(r, qa).translation()).norm() /
                            options_.tool_resolution;
        pieces = std::max(pieces, static_cast<int>(std::ceil(std::max(joint, tool))));
      }
      for (int k = 0; k < pieces; ++k) sampleAt(ta + (tb - ta) * k / pieces);
    }
    sampleAt(times.back());
  }

  const PlanRequest& request_;
  const Cell& cell_;
  const PlanCheckOptions& options_;
  PlanCheckReport* report_;
  CollisionWorld world_;
  std::vector<ObjectState> objects_;
  std::vector<Eigen::VectorXd> arms_;
};

}  // namespace

PlanCheckReport checkPlan(const PlanRequest& request, const ExecutablePlan& plan,
                          const PlanCheckOptions& options) {
  PlanCheckReport report;
  Checker checker(request, options, &report);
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
