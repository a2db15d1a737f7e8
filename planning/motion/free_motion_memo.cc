#include "planning/motion/free_motion_memo.h"

namespace reachgraph {

namespace {

bool sameVector(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && a == b;
}

}  // namespace

bool FreeMotionMemo::Question::asks(const FreeMotionRequest& request) const {
  if (robot != request.robot || seed != request.seed || search_checks != request.search_checks ||
      !sameVector(start, request.start) || goals.size() != request.goals.size() ||
      present.has_value() != (request.present != nullptr) ||
      held.has_value() != request.held.has_value())
    return false;
  for (std::size_t g = 0; g < goals.size(); ++g)
    if (!sameVector(goals[g], request.goals[g])) return false;
  if (present && *present != *request.present) return false;
  if (held &&
      (held->object != request.held->object || held->X_TO.matrix() != request.held->X_TO.matrix()))
    return false;
  const std::size_t placed_count = request.placed ? request.placed->size() : 0;
  if (placed.size() != placed_count) return false;
  for (std::size_t p = 0; p < placed_count; ++p) {
    const PlacedObject& put = (*request.placed)[p];
    if (placed[p].object != put.object || placed[p].hand_may_touch != put.hand_may_touch ||
        placed[p].X_WO.matrix() != put.X_WO.matrix())
      return false;
  }
  return true;
}

std::optional<FreeMotion> FreeMotionMemo::plan(const CollisionWorld& world, const RobotModel& model,
                                               const FreeMotionRequest& request,
                                               const Termination& termination, long* checks) {
  for (const Answer& answer : answers_) {
    if (!answer.question.asks(request)) continue;
    ++hits_;
    return answer.motion;
  }
  std::optional<FreeMotion> motion = planFreeMotion(world, model, request, termination, checks);
  if (termination.shouldStop()) return motion;  // perhaps cut short: not the answer to keep
  Question question{request.robot,
                    request.start,
                    request.goals,
                    request.present ? std::optional<ObjectSet>(*request.present) : std::nullopt,
                    request.held,
                    request.seed,
                    request.search_checks,
                    request.placed ? *request.placed : std::vector<PlacedObject>{}};
  answers_.push_back({std::move(question), motion});
  return motion;
}

}  // namespace reachgraph
