#include "planning/motion/path_shortcut.h"

namespace reachgraph {

long shortcutPath(const CollisionWorld& world, int robot, const RobotCheckOptions& options,
                  const ObjectSet& allowed, std::vector<Eigen::VectorXd>* path) {
  long checks = 0;
  if (path->size() < 3) return checks;
  std::vector<Eigen::VectorXd> out = {path->front()};
  std::size_t from = 0;
  while (from + 1 < path->size()) {
    std::size_t to = path->size() - 1;
    for (; to > from + 1; --to) {
      const SegmentCheck direct =
          checkSegment(world, robot, (*path)[from], (*path)[to], options,
                       GraspObjectRule::kUntouchable, kMotionResolution, &allowed);
      checks += direct.checks;
      if (direct.valid) break;
    }
    out.push_back((*path)[to]);
    from = to;
  }
  *path = std::move(out);
  return checks;
}

double pathLength(const std::vector<Eigen::VectorXd>& path) {
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) length += (path[i + 1] - path[i]).norm();
  return length;
}

}  // namespace reachgraph
