#pragma once

#include <map>
#include <memory>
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
class MemoizedPlanner : public MotionPlanner {
 public:
  explicit MemoizedPlanner(MotionPlanner& planner) : planner_(planner) {}

  MotionResult plan(const MotionRequest& request, const Termination& termination) override;
  std::string name() const override { return planner_.name(); }

  int hits() const { return hits_; }

 private:
  // Everything an answer depends on; grasps are fixed per object in a plan,
  // though a question may exclude some.
  using Key = std::tuple<int, int, std::vector<double>, std::vector<int>, std::vector<int>, bool, std::uint64_t,
                         std::size_t, std::vector<int>>;
  MotionPlanner& planner_;
  std::map<Key, MotionResult> answers_;
  int hits_ = 0;
};

}  // namespace reachgraph
