#pragma once

#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/execution/arm_coordination.h"

#include <Eigen/Core>

namespace reachgraph {

/// An arm's bodies (with what it holds) swept over windows of its own time:
/// at every moment of a window, every body lies in that window's box. Two
/// arms whose boxes for the moments in question do not meet cannot touch,
/// so the coordination asks the exact check only where they do.
///
/// Between two key moments (window edges, trajectory points) the arm moves
/// linearly in joint space, and no point of it moves farther than the sum
/// of the joints' travel times its distance from their axes; that distance
/// is bounded from the frames' origins (each axis passes through one) with
/// room for the travel itself.
class SweptBounds {
 public:
  SweptBounds(const CollisionWorld& world, int robot, const ArmMotion& arm, double window_s);

  /// The box of the window that holds `t` of the arm's own time (before its
  /// start, the first; after its end, the last: it stands still there).
  const Eigen::AlignedBox3d& at(double t) const;
  int windowCount() const { return static_cast<int>(boxes_.size()); }
  long bounds() const { return bounds_; }  ///< robot bounds computed

 private:
  double window_s_;
  std::vector<Eigen::AlignedBox3d> boxes_;
  long bounds_ = 0;
};

}  // namespace reachgraph
