#pragma once

#include <vector>

#include "planning/collision/collision_world.h"

#include <Eigen/Core>

namespace reachgraph {

/// The largest joint step (radians, any joint) between two checks of a
/// motion. OMPL's default, 1 % of the space's extent, is about 0.29 rad for
/// a UR5's limits: enough to step over an 8 cm cylinder.
constexpr double kMotionResolution = 0.02;
/// The step of the final check of a returned path: half the search's, and
/// 1/29 of OMPL's default.
constexpr double kDenseResolution = 0.01;

/// What a straight joint-space segment passes through.
struct SegmentCheck {
  bool valid = true;  ///< never fixed, never itself, never the protected object by a non-hand body
  bool blocked_by_fixed = false;  ///< invalid because of fixed geometry or self-collision
  ObjectSet obstacles;            ///< removable objects touched
  ObjectSet by_hand;              ///< of those, touched by the hand
  ObjectSet by_arm;               ///< of those, touched by another body
  long checks = 0;
};

/// How a segment treats the object being grasped.
enum class GraspObjectRule {
  kUntouchable,  ///< any contact invalidates (the way to the pre-grasp)
  kHandOnly,     ///< the hand may touch it (the final approach)
};

/// The intervals checkSegment splits a -> b into at `resolution`: at most
/// `resolution` in every joint, none for a == b.
int segmentSteps(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution);
/// The `i`th of the steps + 1 samples checkSegment takes of a -> b: those
/// who sweep a segment a piece at a time see the same configurations.
Eigen::VectorXd segmentSample(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int i, int steps);

/// Sweeps the segment a -> b at `resolution`, both ends included.
/// `options.grasp_object` is the object the rule protects. With `allowed`,
/// stops (invalid) as soon as an obstacle outside `allowed` is touched.
SegmentCheck checkSegment(const CollisionWorld& world, int robot, const Eigen::VectorXd& a,
                          const Eigen::VectorXd& b, const RobotCheckOptions& options,
                          GraspObjectRule rule, double resolution,
                          const ObjectSet* allowed = nullptr);

/// The samples halfway between those checkSegment takes at `resolution`:
/// with them, the segment is checked at half that step, and a sweep made at
/// `resolution` before is not paid twice.
SegmentCheck checkSegmentMidpoints(const CollisionWorld& world, int robot, const Eigen::VectorXd& a,
                                   const Eigen::VectorXd& b, const RobotCheckOptions& options,
                                   GraspObjectRule rule, double resolution);

/// The same over a whole waypoint path.
SegmentCheck checkPath(const CollisionWorld& world, int robot,
                       const std::vector<Eigen::VectorXd>& path, const RobotCheckOptions& options,
                       GraspObjectRule rule, double resolution, const ObjectSet* allowed = nullptr);

}  // namespace reachgraph
