#include <algorithm>
#include <map>
#include <string>

#include "planning/scene/grasps.h"
#include "planning/verify/detail/plan_replay.h"

namespace reachgraph::detail {

namespace {
// How far the tip may stray from its straight back-off line while its
// hand may still touch the part it put down (the planner follows the line
// to 1 mm; between samples the checker interpolates in joint space).
constexpr double kBackOffTolerance = 0.005;  // m
}  // namespace

// The arm at time t: where it is, and the object it has (and its phase).
Eigen::VectorXd PlanReplay::configuration(int robot, const std::optional<Replay>& replay,
                                          double t) const {
  return replay ? replay->at(t) : arms_[robot];
}

void PlanReplay::replayCollisions(int step, std::vector<std::optional<Replay>>& replays,
                                  double end) {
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
    std::size_t placed = 0;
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
      if (t >= replay->release_end && state.place == Place::kHeld) {
        if (replay->action->kind == ActionKind::kDeliver)
          state = ObjectState{Place::kPlaced, -1, replay->held, replay->X_WO_rest};
        else
          state.place = Place::kGone;
      }
      if (t >= replay->release_end && state.place == Place::kPlaced && !replay->departed) {
        const Eigen::Vector3d line = replay->backed_off_tip - replay->release_tip;
        const Eigen::Vector3d tip = tipPose(r, q[r]).translation() - replay->release_tip;
        const double along = line.squaredNorm() > 0 ? tip.dot(line) / line.squaredNorm() : 1.0;
        const double off_line = (tip - std::clamp(along, 0.0, 1.0) * line).norm();
        if (off_line > kBackOffTolerance || along >= 1.0 - 1e-6) replay->departed = true;
      }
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
      // Objects put down stand where they were let go; the hand that let
      // one go may touch it until it has backed off.
      std::vector<PlacedObject> placed;
      for (std::size_t i = 0; i < objects_.size(); ++i) {
        if (objects_[i].place != Place::kPlaced) continue;
        const bool leaving =
            replay && replay->action->object == static_cast<int>(i) && !replay->departed;
        placed.push_back(PlacedObject{static_cast<int>(i), objects_[i].X_WO_placed, leaving});
      }
      check.placed = &placed;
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
      if (still && *still && (*still)->present == present && (*still)->held == holding &&
          (*still)->placed == placed.size()) {
        contacts = (*still)->contacts;
      } else {
        ++report_->collision_checks;
        contacts = world_.checkRobot(r, q[r], check);
        if (contacts.fixed) {
          check.collect_fixed = true;
          contacts = world_.checkRobot(r, q[r], check);
        }
        if (still) *still = Standing{present, holding, placed.size(), contacts};
      }
      if (!contacts.placed_hits.empty()) {
        std::vector<std::string> ids;
        for (int o : contacts.placed_hits) ids.push_back(id(o));
        report(r, ViolationKind::kObject, ids,
               name(r) + (held[r] ? " or what it holds" : "") +
                   " touches an object where it was put down");
      }
      if (contacts.fixed && (!contacts.fixed_hits.empty() || contacts.placed_hits.empty())) {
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

}  // namespace reachgraph::detail
