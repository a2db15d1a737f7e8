#include "planning/motion/memoized_planner.h"

#include <algorithm>

namespace reachgraph {

namespace {

bool passesThrough(const MotionResult& result, const std::vector<int>& objects) {
  return std::any_of(objects.begin(), objects.end(),
                     [&](int o) { return result.obstacles.contains(o); });
}

}  // namespace

MotionResult MemoizedPlanner::planChecked(const MotionRequest& request,
                                          const Termination& termination) {
  const std::vector<double> start(request.start.data(),
                                  request.start.data() + request.start.size());
  Key key{request.robot,
          request.object,
          start,
          request.present ? request.present->elements() : std::vector<int>{},
          request.present != nullptr,
          request.seed,
          request.grasps.size(),
          request.excluded_grasps};
  const std::vector<int> forbidden =
      request.forbidden ? request.forbidden->elements() : std::vector<int>{};
  std::unique_lock<std::mutex> lock(mutex_);
  // A map's elements stay where they are as others are added: `known` is
  // this robot's alone, read and grown below by this thread only.
  std::vector<Answer>& known = answers_[key];
  lock.unlock();
  const Answer* follows = nullptr;
  for (const Answer& answer : known) {
    if (answer.forbidden == forbidden) {
      follows = &answer;
      break;
    }
    // Fewer walls before: a way clear of the new walls is still the fewest;
    // no grasp then is no grasp now.
    if (!follows &&
        std::includes(forbidden.begin(), forbidden.end(), answer.forbidden.begin(),
                      answer.forbidden.end()) &&
        (answer.result.status == MotionStatus::kFound
             ? !passesThrough(answer.result, forbidden)
             : answer.result.status == MotionStatus::kUnreachable))
      follows = &answer;
  }
  if (follows) {
    ++hits_;
    if (follows->forbidden != forbidden) ++inferred_;
    MotionResult answer = follows->result;
    answer.stats = MotionStats{};  // nothing was spent on it this time
    answer.stats.from_memory = true;
    return answer;
  }
  MotionResult answer = planner_.plan(request, termination);
  if (answer.status != MotionStatus::kTimeLimit && !termination.shouldStop())
    known.push_back({forbidden, answer});
  return answer;
}

}  // namespace reachgraph
