#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "planning/motion/free_motion.h"

namespace reachgraph {

/// Free motions already planned, by their whole question. planFreeMotion
/// answers the same question alike on the same world, and the executable
/// stage asks some again: the schedule as the scheduler made it after the
/// compacted one failed, and every checker round. A transport that has no
/// way spends RRT-Connect's whole budget, up to a second, to say so each
/// time. One memo serves one world: the question's key does not hold it.
class FreeMotionMemo {
 public:
  /// planFreeMotion's answer, planned now or remembered (then no check is
  /// added to `checks`). An answer cut short by `termination` is not kept.
  std::optional<FreeMotion> plan(const CollisionWorld& world, const RobotModel& model,
                                 const FreeMotionRequest& request, const Termination& termination,
                                 long* checks);

  std::size_t size() const { return answers_.size(); }
  long hits() const { return hits_; }

 private:
  struct Question {
    int robot = 0;
    Eigen::VectorXd start;
    std::vector<Eigen::VectorXd> goals;
    std::optional<ObjectSet> present;  // nullopt: every object
    std::optional<HeldObject> held;
    std::uint64_t seed = 0;
    long search_checks = 0;
    std::vector<PlacedObject> placed;  // targets put down at their places

    bool asks(const FreeMotionRequest& request) const;
  };
  struct Answer {
    Question question;
    std::optional<FreeMotion> motion;
  };

  // Few per plan (two or three per action and round): a scan is enough.
  std::vector<Answer> answers_;
  long hits_ = 0;
};

}  // namespace reachgraph
