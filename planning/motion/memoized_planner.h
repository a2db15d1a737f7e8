#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "planning/motion/motion_planner.h"

namespace reachgraph {

/// A motion planner that answers a question it was asked before from
/// memory: when the plan checker sends the task graph back to be solved
/// again with what it found, only the questions that changed cost a search.
/// Answers are the planner's own, so the same request gets the same plan.
/// An answer cut short by the termination condition is not kept.
///
/// It also answers what follows from an earlier answer, since forbidding
/// more objects only takes ways away: a question whose forbidden objects
/// include an earlier one's gets that way when it passes through none of
/// them (still the fewest: every way left was a way before), and "no grasp"
/// when there was none (walls never make one). A "no way" is not carried
/// over: the bridges a planner throws are sampled, and more walls sample
/// differently.
class MemoizedPlanner : public MotionPlanner {
 public:
  explicit MemoizedPlanner(MotionPlanner& planner) : planner_(planner) {}
  std::string name() const override { return planner_.name(); }
  bool answersRobotsConcurrently() const override { return planner_.answersRobotsConcurrently(); }
  /// Questions answered from memory, and of those, answers that followed
  /// from one to fewer forbidden objects.
  int hits() const { return hits_.load(); }
  int inferred() const { return inferred_.load(); }

 protected:
  void checkRequest(const MotionRequest&) const override {}  // the planner asked checks it
  MotionResult planChecked(const MotionRequest& request, const Termination& termination) override;
  std::optional<long> prepareChecked(const MotionRequest& request,
                                     const std::function<bool()>& stop) override {
    return planner_.prepare(request, stop);
  }

 private:
  // Everything an answer depends on but the objects it must avoid; grasps
  // are fixed per object in a plan, though a question may exclude some.
  using Key = std::tuple<int, int, std::vector<double>, std::vector<int>, bool, std::uint64_t,
                         std::size_t, std::vector<int>>;
  struct Answer {
    std::vector<int> forbidden;  // sorted
    MotionResult result;
  };
  MotionPlanner& planner_;
  std::mutex mutex_;  // answers_: robots may be asked at once (never one robot twice)
  std::map<Key, std::vector<Answer>> answers_;
  std::atomic<int> hits_{0};
  std::atomic<int> inferred_{0};
};

}  // namespace reachgraph
