#include "planning/motion/free_motion.h"

#include "planning/motion/path_checks.h"
#include "planning/motion/path_shortcut.h"
#include "planning/motion/rrt_connect_bridge.h"

namespace reachgraph {

namespace {

// A check of a motion that must touch nothing: whether anything removable
// is touched, not what (the first contact ends it).
RobotCheckOptions touchNothing(const ObjectSet* present, const std::optional<HeldObject>& held,
                               const std::vector<PlacedObject>* placed) {
  RobotCheckOptions options;
  options.present = present;
  options.held = held;
  options.placed = placed;
  options.first_removable_ends = true;
  return options;
}

}  // namespace

bool pathTouchesNothing(const CollisionWorld& world, int robot,
                        const std::vector<Eigen::VectorXd>& path, const ObjectSet* present,
                        const std::optional<HeldObject>& held, long* checks,
                        const std::vector<PlacedObject>* placed) {
  const RobotCheckOptions options = touchNothing(present, held, placed);
  const ObjectSet nothing(world.objectCount());
  const SegmentCheck check = checkPath(world, robot, path, options, GraspObjectRule::kUntouchable,
                                       kDenseResolution, &nothing);
  *checks += check.checks;
  return check.valid && check.obstacles.empty();
}

std::optional<FreeMotion> planFreeMotion(const CollisionWorld& world, const RobotModel& model,
                                         const FreeMotionRequest& request,
                                         const Termination& termination, long* checks) {
  const RobotCheckOptions options = touchNothing(request.present, request.held, request.placed);
  const ObjectSet nothing(world.objectCount());
  auto clear = [&](const Eigen::VectorXd& q) {
    ++*checks;
    const RobotContacts contacts = world.checkRobot(request.robot, q, options);
    return contacts.valid() && contacts.removable.empty();
  };
  auto clearPath = [&](const std::vector<Eigen::VectorXd>& path) {
    return pathTouchesNothing(world, request.robot, path, request.present, request.held, checks,
                              request.placed);
  };
  if (!clear(request.start)) return std::nullopt;

  // A straight line to any goal first, in the goals' order.
  std::vector<Eigen::VectorXd> searched;  // the clear goals, for one search toward them all
  std::vector<int> searched_index;
  for (std::size_t g = 0; g < request.goals.size(); ++g) {
    if (termination.shouldStop()) return std::nullopt;
    const Eigen::VectorXd& goal = request.goals[g];
    if (!clear(goal)) continue;
    std::vector<Eigen::VectorXd> path = {request.start, goal};
    if (clearPath(path)) return FreeMotion{std::move(path), static_cast<int>(g)};
    searched.push_back(goal);
    searched_index.push_back(static_cast<int>(g));
  }
  if (request.search_checks <= 0 || searched.empty()) return std::nullopt;
  RrtConnectBridge bridge(model.chain, clear, request.seed);
  // One goal: searched from the start, as RRT-Connect is asked everywhere.
  std::optional<RrtConnectBridge::Connection> connected;
  if (searched.size() == 1) {
    if (auto path = bridge.connect(request.start, searched[0], request.search_checks, termination))
      connected = RrtConnectBridge::Connection{std::move(*path), 0};
  } else {
    connected = bridge.connectToAny(request.start, searched, request.search_checks, termination);
  }
  if (!connected) return std::nullopt;
  std::vector<Eigen::VectorXd> path = connected->path;
  *checks += shortcutPath(world, request.robot, options, nothing, &path);
  // Either may clip something between the search's checks.
  if (!clearPath(path)) {
    path = std::move(connected->path);
    if (!clearPath(path)) return std::nullopt;
  }
  return FreeMotion{std::move(path), searched_index[static_cast<std::size_t>(connected->goal)]};
}

}  // namespace reachgraph
