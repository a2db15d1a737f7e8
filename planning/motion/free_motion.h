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
  std::vector<Eigen::VectorXd> goals;  ///< any will do; straight lines tried in this order
  const ObjectSet* present = nullptr;  ///< objects on the table; nullptr: all
  std::optional<HeldObject> held;      ///< carried in the hand, checked with the arm
  /// Targets already put down at their places: as fixed. nullptr: none.
  const std::vector<PlacedObject>* placed = nullptr;
  std::uint64_t seed = 0;
  /// RRT-Connect's budget in validity checks (about 1 s) for its one
  /// search toward every goal at once; 0: straight lines only.
  long search_checks = 60000;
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
                        const std::optional<HeldObject>& held, long* checks,
                        const std::vector<PlacedObject>* placed = nullptr);

/// A path from the start to one of the goals that touches no fixed or
/// present object, not the arm itself, and (with `held`) nothing with the
/// held object either: a straight line to the first goal that has one clear,
/// else one OMPL RRT-Connect search toward every clear goal, shortened (a
/// search a goal cost a failed transport its whole budget once per goal).
/// nullopt when the start or every goal is in collision, or no path came
/// within the budget or in time.
std::optional<FreeMotion> planFreeMotion(const CollisionWorld& world, const RobotModel& model,
                                         const FreeMotionRequest& request,
                                         const Termination& termination, long* checks);

}  // namespace reachgraph
