#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "planning/kinematics/kinematic_chain.h"
#include "planning/motion/termination.h"

#include <Eigen/Core>

namespace reachgraph {

/// OMPL RRT-Connect in an arm's joint space, set up once and asked many
/// times: the paper's planner for `rrt_connect`, and the bridge
/// `min_removal` throws to a goal its roadmap does not reach.
class RrtConnectBridge {
 public:
  using Validity = std::function<bool(const Eigen::VectorXd&)>;

  /// `valid` decides single configurations; motions are checked at
  /// kMotionResolution. Sampling is seeded by `seed` alone.
  RrtConnectBridge(const KinematicChain& chain, Validity valid, std::uint64_t seed);
  ~RrtConnectBridge();

  /// Waypoints from `start` to `goal`, both included, or nullopt when no exact
  /// solution came within `max_checks` validity checks (or before
  /// `termination`). A budget of checks, not seconds: the same request
  /// gets the same answer on a loaded machine or under a sanitizer. An
  /// approximate OMPL solution is never returned.
  std::optional<std::vector<Eigen::VectorXd>> connect(const Eigen::VectorXd& start,
                                                      const Eigen::VectorXd& goal, long max_checks,
                                                      const Termination& termination);

  /// Waypoints from `start` to whichever of `goals` the search reaches
  /// first, both included, and that goal's index; nullopt as connect(). One
  /// search for them all (a tree rooted at each), one budget:
  /// where every goal is walled off, that costs one search, not one a goal.
  struct Connection {
    std::vector<Eigen::VectorXd> path;
    int goal = -1;
  };
  std::optional<Connection> connectToAny(const Eigen::VectorXd& start,
                                         const std::vector<Eigen::VectorXd>& goals, long max_checks,
                                         const Termination& termination);

  /// States checked so far.
  long checks() const { return checks_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  long checks_ = 0;
};

}  // namespace reachgraph
