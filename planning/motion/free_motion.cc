#include "planning/motion/free_motion.h"

#include "planning/motion/path_checks.h"
#include "planning/motion/path_shortcut.h"
#include "planning/motion/rrt_connect_bridge.h"

namespace reachgraph {

bool pathTouchesNothing(const CollisionWorld& world, int robot,
                        const std::vector<Eigen::VectorXd>& path, const ObjectSet* present,
                        const std::optional<HeldObject>& held, long* checks) {
  RobotCheckOptions options;
  options.present = present;
  options.held = held;
  const ObjectSet nothing(world.objectCount());
  const SegmentCheck check = checkPath(world, robot, path, options, GraspObjectRule::kUntouchable,
                                       kDenseResolution, &nothing);
  *checks += check.checks;
  return check.valid && check.obstacles.empty();
}

std::optional<FreeMotion> planFreeMotion(const CollisionWorld& world, const RobotModel& model,
                                         const FreeMotionRequest& request,
                                         const Termination& termination, long* checks) {
  RobotCheckOptions options;
  options.present = request.present;
  options.held = request.held;
  const ObjectSet nothing(world.objectCount());
  auto clear = [&](const Eigen::VectorXd& q) {
    ++*checks;
    const RobotContacts contacts = world.checkRobot(request.robot, q, options);
    return contacts.valid() && contacts.removable.empty();
  };
  auto clearPath = [&](const std::vector<Eigen::VectorXd>& path) {
    return pathTouchesNothing(world, request.robot, path, request.present, request.held, checks);
  };
  if (!clear(request.start)) return std::nullopt;

  std::optional<RrtConnectBridge> bridge;
  for (std::size_t g = 0; g < request.goals.size(); ++g) {
    if (termination.shouldStop()) return std::nullopt;
    const Eigen::VectorXd& goal = request.goals[g];
    if (!clear(goal)) continue;
    std::vector<Eigen::VectorXd> path = {request.start, goal};
    if (!clearPath(path)) {
      if (request.checks_per_goal <= 0) continue;  // straight lines only
      if (!bridge) bridge.emplace(model.chain, clear, request.seed);
      auto connected = bridge->connect(request.start, goal, request.checks_per_goal, termination);
      if (!connected) continue;
      path = *connected;
      *checks += shortcutPath(world, request.robot, options, nothing, &path);
      // Either may clip something between the search's checks.
      if (!clearPath(path)) {
        path = std::move(*connected);
        if (!clearPath(path)) continue;
      }
    }
    return FreeMotion{std::move(path), static_cast<int>(g)};
  }
  return std::nullopt;
}

}  // namespace reachgraph
