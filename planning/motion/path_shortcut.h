#pragma once

#include <vector>

#include "planning/motion/path_checks.h"

#include <Eigen/Core>

namespace reachgraph {

/// Shortens a path greedily and deterministically: from each kept waypoint,
/// jump to the farthest later one that a straight segment reaches without
/// touching an object outside `allowed` and without anything fixed. Returns
/// the number of checks spent.
long shortcutPath(const CollisionWorld& world, int robot, const RobotCheckOptions& options,
                  const ObjectSet& allowed, std::vector<Eigen::VectorXd>* path);

/// Path length in joint space (sum of Euclidean segment lengths).
double pathLength(const std::vector<Eigen::VectorXd>& path);

}  // namespace reachgraph
