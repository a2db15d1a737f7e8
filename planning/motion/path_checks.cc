#include "planning/motion/path_checks.h"

#include <algorithm>
#include <cmath>

namespace reachgraph {

namespace {

// a + (b - a) * t, exactly a at t = 0 and exactly b at t = 1: a segment's
// sweep then always holds its ends' contacts.
Eigen::VectorXd segmentPoint(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double t) {
  return t == 0.0 ? a : t == 1.0 ? b : Eigen::VectorXd(a + (b - a) * t);
}

// Where checkSegment's sample i of `steps` intervals lies on the segment.
double sampleParameter(int i, int steps) {
  return steps == 0 ? 0.0 : static_cast<double>(i) / steps;
}

// Checks a + (b - a) * t for each t of `at`, in order, into `out`.
template <class Parameters>
void sweepAt(const CollisionWorld& world, int robot, const Eigen::VectorXd& a,
             const Eigen::VectorXd& b, const RobotCheckOptions& options, GraspObjectRule rule,
             const ObjectSet* allowed, int count, Parameters&& at, SegmentCheck* out) {
  out->obstacles = ObjectSet(world.objectCount());
  out->by_hand = ObjectSet(world.objectCount());
  out->by_arm = ObjectSet(world.objectCount());
  for (int i = 0; i < count; ++i) {
    const RobotContacts contacts = world.checkRobot(robot, segmentPoint(a, b, at(i)), options);
    ++out->checks;
    const bool target_violation =
        contacts.grasp_object_by_arm ||
        (rule == GraspObjectRule::kUntouchable && contacts.grasp_object_by_hand);
    if (!contacts.valid() || target_violation) {
      out->valid = false;
      out->blocked_by_fixed = !contacts.valid();
      return;
    }
    out->obstacles |= contacts.removable;
    out->by_hand |= contacts.removable_by_hand;
    out->by_arm |= contacts.removable_by_arm;
    if (allowed && !out->obstacles.isSubsetOf(*allowed)) {
      out->valid = false;
      return;
    }
  }
}

}  // namespace

int segmentSteps(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution) {
  const double span = (b - a).cwiseAbs().maxCoeff();
  return span > 0.0 ? std::max(1, static_cast<int>(std::ceil(span / resolution))) : 0;
}

Eigen::VectorXd segmentSample(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int i,
                              int steps) {
  return segmentPoint(a, b, sampleParameter(i, steps));
}

SegmentCheck checkSegment(const CollisionWorld& world, int robot, const Eigen::VectorXd& a,
                          const Eigen::VectorXd& b, const RobotCheckOptions& options,
                          GraspObjectRule rule, double resolution, const ObjectSet* allowed) {
  SegmentCheck out;
  // Both ends included; a single configuration (a == b) is one check.
  const int steps = segmentSteps(a, b, resolution);
  sweepAt(
      world, robot, a, b, options, rule, allowed, steps + 1,
      [steps](int i) { return sampleParameter(i, steps); }, &out);
  return out;
}

SegmentCheck checkSegmentMidpoints(const CollisionWorld& world, int robot, const Eigen::VectorXd& a,
                                   const Eigen::VectorXd& b, const RobotCheckOptions& options,
                                   GraspObjectRule rule, double resolution) {
  SegmentCheck out;
  const int steps = segmentSteps(a, b, resolution);
  sweepAt(
      world, robot, a, b, options, rule, nullptr, steps,
      [steps](int i) { return (i + 0.5) / steps; }, &out);
  return out;
}

SegmentCheck checkPath(const CollisionWorld& world, int robot,
                       const std::vector<Eigen::VectorXd>& path, const RobotCheckOptions& options,
                       GraspObjectRule rule, double resolution, const ObjectSet* allowed) {
  SegmentCheck out;
  out.obstacles = ObjectSet(world.objectCount());
  if (path.size() == 1)
    return checkSegment(world, robot, path[0], path[0], options, rule, resolution, allowed);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const SegmentCheck segment =
        checkSegment(world, robot, path[i], path[i + 1], options, rule, resolution, allowed);
    out.checks += segment.checks;
    out.obstacles |= segment.obstacles;
    out.by_hand |= segment.by_hand;
    out.by_arm |= segment.by_arm;
    if (!segment.valid) {
      out.valid = false;
      out.blocked_by_fixed = segment.blocked_by_fixed;
      return out;
    }
  }
  return out;
}

}  // namespace reachgraph
