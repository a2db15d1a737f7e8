#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/motion/termination.h"
#include "planning/robot/robot_model.h"

#include <Eigen/Core>

namespace reachgraph {

/// A motion that must touch nothing: the transport with an object in hand
/// and the retreat, which run among the objects still on the table.
struct FreeMotionRequest {
  int robot = 0;
  Eigen::VectorXd start;
  std::vector<Eigen::VectorXd> goals;  ///< any will do; tried in this order
  const ObjectSet* present = nullptr;  ///< objects on the table; nullptr: all
  std::optional<HeldObject> held;      ///< carried in the hand, checked with the arm
  std::uint64_t seed = 0;
  long checks_per_goal = 60000;  ///< RRT-Connect's budget per goal (about 1 s), in validity checks;
                                 ///< 0: straight lines only
};

struct FreeMotion {
  std::vector<Eigen::VectorXd> path;  ///< start ... the goal reached, checked at kDenseResolution
  int goal = -1;                      ///< index into the request's goals
};

/// Whether `path` (joint waypoints) touches nothing fixed or present, not
/// the arm itself, and (with `held`) nothing with the held object either,
/// checked at kDenseResolution: what planFreeMotion holds its paths to.
bool pathTouchesNothing(const CollisionWorld& world, int robot,
                        const std::vector<Eigen::VectorXd>& path, const ObjectSet* present,
                        const std::optional<HeldObject>& held, long* checks);

/// A path from the start to one of the goals that touches no fixed or
/// present object, not the arm itself, and (with `held`) nothing with the
/// held object either: a straight line when one is clear, else OMPL
/// RRT-Connect, shortened. nullopt when the start or every goal is in
/// collision, or no path came in time.
std::optional<FreeMotion> planFreeMotion(const CollisionWorld& world, const RobotModel& model,
                                         const FreeMotionRequest& request,
                                         const Termination& termination, long* checks);

}  // namespace reachgraph
