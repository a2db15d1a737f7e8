#include "planning/motion/memoized_planner.h"

namespace reachgraph {

MotionResult MemoizedPlanner::plan(const MotionRequest& request, const Termination& termination) {
  const std::vector<double> start(request.start.data(), request.start.data() + request.start.size());
  Key key{request.robot,
          request.object,
          start,
          request.forbidden ? request.forbidden->elements() : std::vector<int>{},
          request.present ? request.present->elements() : std::vector<int>{},
          request.present != nullptr,
          request.seed,
          request.grasps.size(),
          request.excluded_grasps};
  const auto known = answers_.find(key);
  if (known != answers_.end()) {
    ++hits_;
    MotionResult answer = known->second;
    answer.stats = MotionStats{};  // nothing was spent on it this time
    answer.stats.from_memory = true;
    return answer;
  }
  MotionResult answer = planner_.plan(request, termination);
  if (answer.status != MotionStatus::kTimeLimit && !termination.shouldStop()) answers_.emplace(std::move(key), answer);
  return answer;
}

}  // namespace reachgraph
