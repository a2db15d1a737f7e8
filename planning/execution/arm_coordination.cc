#include "planning/execution/arm_coordination.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "planning/execution/swept_bounds.h"

namespace reachgraph {

ArmMotion ArmMotion::still(const Eigen::VectorXd& q, std::optional<HeldObject> held) {
  // Held all along, however late the step makes it "start".
  return ArmMotion({TrajectoryPoint{0.0, q}}, std::move(held),
                   -std::numeric_limits<double>::infinity());
}

ArmMotion::ArmMotion(std::vector<TrajectoryPoint> points, std::optional<HeldObject> held,
                     double held_from, double held_until)
    : points_(std::move(points)),
      held_(std::move(held)),
      held_from_(held_from),
      held_until_(held_until) {
  if (points_.empty()) throw std::invalid_argument("ArmMotion without points");
}

Eigen::VectorXd ArmMotion::at(double t, double delay) const {
  const double local = t - delay;
  if (local <= points_.front().t) return points_.front().q;
  if (local >= points_.back().t) return points_.back().q;
  const auto after =
      std::upper_bound(points_.begin(), points_.end(), local,
                       [](double value, const TrajectoryPoint& p) { return value < p.t; });
  const TrajectoryPoint& b = *after;
  const TrajectoryPoint& a = *(after - 1);
  const double span = b.t - a.t;
  if (span <= 0.0) return b.q;
  return a.q + (b.q - a.q) * ((local - a.t) / span);
}

std::optional<HeldObject> ArmMotion::heldDuring(double from, double to) const {
  if (!held_ || to < held_from_ || from >= held_until_) return std::nullopt;
  return held_;
}

std::optional<HeldObject> ArmMotion::heldAt(double t, double delay) const {
  const double local = t - delay;
  if (!held_ || local < held_from_ || local >= held_until_) return std::nullopt;
  return held_;
}

namespace {

bool collideAt(const CollisionWorld& world, const ArmMotion& arm0, double delay0,
               const ArmMotion& arm1, double delay1, double t, long* checks) {
  ++*checks;
  return world.robotsCollide(arm0.at(t, delay0), arm1.at(t, delay1), arm0.heldAt(t, delay0),
                             arm1.heldAt(t, delay1));
}

// The first moment (of a sweep at `resolution_s`) the arms touch, or
// nullopt; `touch(t)` says whether they do at t.
template <class Touch>
std::optional<double> firstContact(const ArmMotion& arm0, double delay0, const ArmMotion& arm1,
                                   double delay1, double resolution_s, Touch&& touch) {
  const double end = std::max(arm0.duration() + delay0, arm1.duration() + delay1);
  const int samples = std::max(1, static_cast<int>(std::ceil(end / resolution_s)));
  for (int k = 0; k <= samples; ++k) {
    const double t = end * k / samples;
    if (touch(t)) return t;
  }
  return std::nullopt;
}

}  // namespace

bool armsStayApart(const CollisionWorld& world, const ArmMotion& arm0, double delay0,
                   const ArmMotion& arm1, double delay1, double resolution_s, long* checks) {
  return !firstContact(arm0, delay0, arm1, delay1, resolution_s, [&](double t) {
    return collideAt(world, arm0, delay0, arm1, delay1, t, checks);
  });
}

Coordination coordinateArms(const CollisionWorld& world, const ArmMotion& arm0,
                            const ArmMotion& arm1, const CoordinationOptions& options) {
  Coordination out;
  const double fine = options.joint_resolution / options.max_joint_speed;
  const double coarse = 8.0 * fine;
  // (step length, delay, delayed robot): every timing worth trying, shortest first.
  std::vector<std::tuple<double, double, int>> candidates = {
      {std::max(arm0.duration(), arm1.duration()), 0.0, -1}};
  const ArmMotion* arms[2] = {&arm0, &arm1};
  for (int delayed = 0; delayed < 2; ++delayed) {
    const ArmMotion& late = *arms[delayed];
    const ArmMotion& other = *arms[1 - delayed];
    if (!late.moves() || !other.moves()) continue;  // a still arm gains nothing from waiting
    for (int k = 1; k * options.delay_step_s < other.duration(); ++k) {
      const double period = options.control_period_s[static_cast<std::size_t>(delayed)];
      const double delay = std::ceil(k * options.delay_step_s / period - 1e-9) * period;
      candidates.emplace_back(std::max(other.duration(), late.duration() + delay), delay, delayed);
    }
  }
  std::stable_sort(candidates.begin(), candidates.end());
  // Each arm swept once, for every timing tried: where their boxes for the
  // moment do not meet, the arms cannot touch, and the exact check is not
  // asked. A sweep costs about one posing of the arm per key moment; the
  // first timing alone asks eighteen per coarse step where the arms are
  // apart.
  std::optional<SweptBounds> swept0, swept1;
  if (options.sweep_screen) {
    swept0.emplace(world, 0, arm0, coarse);
    swept1.emplace(world, 1, arm1, coarse);
    out.bounds = swept0->bounds() + swept1->bounds();
  }
  auto touch = [&](double delay0, double delay1, double t) {
    if (swept0 && !swept0->at(t - delay0).intersects(swept1->at(t - delay1))) {
      ++out.screened;
      return false;
    }
    return collideAt(world, arm0, delay0, arm1, delay1, t, &out.checks);
  };
  // Where the arms met, in each arm's own time: a timing close to one that
  // failed mostly fails there again, so those moments are tried first.
  std::vector<std::pair<double, double>> contacts;
  for (const auto& [duration, delay, delayed] : candidates) {
    const double delay0 = delayed == 0 ? delay : 0.0;
    const double delay1 = delayed == 1 ? delay : 0.0;
    bool met = false;
    for (const auto& [own0, own1] : contacts) {
      met = touch(delay0, delay1, own0 + delay0) || touch(delay0, delay1, own1 + delay1);
      if (met) break;
    }
    if (met) continue;
    auto at = [&](double t) { return touch(delay0, delay1, t); };
    std::optional<double> contact = firstContact(arm0, delay0, arm1, delay1, coarse, at);
    if (!contact) contact = firstContact(arm0, delay0, arm1, delay1, fine, at);
    if (contact) {
      if (contacts.size() >= 16) contacts.erase(contacts.begin());
      contacts.emplace_back(*contact - delay0, *contact - delay1);
      continue;
    }
    out.feasible = true;
    out.delayed = delayed;
    out.delay_s = delay;
    out.duration_s = duration;
    return out;
  }
  return out;
}

}  // namespace reachgraph
