#pragma once

// The task planner's tests over a scripted motion planner: the paper's
// examples and the cases around them, without a robot or a scene.

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "planning/motion/motion_planner.h"
#include "planning/task/task_distribution.h"
#include "planning/task/task_planner.h"

#include <catch2/catch.hpp>

namespace reachgraph::testing {

// A motion planner that answers from a script: (robot, object) -> the
// obstacle set, or no path. Objects are named O1.. as in the paper (scene
// index = number - 1), robots R1 = 0 and R2 = 1.
class ScriptedPlanner : public MotionPlanner {
 public:
  void free(int robot, int object) { script_[{robot, object - 1}] = std::vector<int>{}; }
  void blocked(int robot, int object, std::vector<int> obstacles) {
    script_[{robot, object - 1}] = obstacles;
  }
  // The way asked for when the first one is forbidden: the next one in the
  // list whose obstacles avoid every forbidden object, as a planner that
  // treats them as fixed would find.
  void otherwise(int robot, int object, std::vector<int> obstacles) {
    alternatives_[{robot, object - 1}].push_back(obstacles);
  }
  void checkRequest(const MotionRequest&) const override {}
  MotionResult planChecked(const MotionRequest& request, const Termination&) override {
    ++calls;
    asked.push_back(request);
    if (request.forbidden) ++forbidden_calls;
    MotionResult result;
    result.obstacles = ObjectSet(16);
    auto found = script_.find({request.robot, request.object});
    if (found == script_.end()) {
      result.status = MotionStatus::kUnreachable;
      return result;
    }
    std::vector<std::vector<int>> ways = {found->second};
    const auto more = alternatives_.find({request.robot, request.object});
    if (more != alternatives_.end())
      ways.insert(ways.end(), more->second.begin(), more->second.end());
    for (const std::vector<int>& way : ways) {
      const bool avoids = std::none_of(way.begin(), way.end(), [&](int o) {
        return request.forbidden && request.forbidden->contains(o - 1);
      });
      if (!avoids) continue;
      result.status = MotionStatus::kFound;
      for (int object : way) result.obstacles.insert(object - 1);
      result.stats.paths = 1;
      return result;
    }
    result.status = MotionStatus::kBlockedByFixed;  // every way runs through a forbidden object
    return result;
  }
  std::string name() const override { return "scripted"; }
  int calls = 0;
  int forbidden_calls = 0;
  std::vector<MotionRequest> asked;

 private:
  std::map<std::pair<int, int>, std::vector<int>> script_;
  std::map<std::pair<int, int>, std::vector<std::vector<int>>> alternatives_;
};

inline TaskQuery query(std::vector<int> targets, std::vector<int> robots = {}) {
  TaskQuery q;
  q.starts = {Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6)};
  q.grasps.assign(16, {});
  for (int t : targets) q.target_objects.push_back(t - 1);
  q.target_robots = robots.empty() ? std::vector<int>(targets.size(), -1) : robots;
  return q;
}

inline const TaskNode& node(const TaskPlan& plan, int object) {
  const int index = plan.graph.nodeOf(object - 1);
  REQUIRE(index >= 0);
  return plan.graph.nodes()[index];
}

inline std::vector<int> names(const std::vector<int>& objects) {
  std::vector<int> out;
  for (int o : objects) out.push_back(o + 1);
  return out;
}

// Which arm ends up doing what, by object number.
inline std::map<int, int> assignment(const TaskPlan& plan, const TaskSequence& sequence) {
  std::map<int, int> out;
  for (std::size_t i = 0; i < plan.actions.size(); ++i)
    out[plan.actions[i].object + 1] = sequence.robot_of_action[i];
  return out;
}

// Every action after the obstacles its arm's path needs gone, each once, a
// grasp the last action of its arm.
inline void checkSequenceConsistent(const TaskPlan& plan, const TaskSequence& sequence) {
  std::set<int> removed;
  std::vector<char> holding(2, 0);
  std::size_t taken = 0;
  for (const TaskStep& step : sequence.steps) {
    std::set<int> this_step;
    for (int r = 0; r < 2; ++r) {
      const int a = step.action[r];
      if (a < 0) continue;
      ++taken;
      CHECK_FALSE(holding[r]);
      const TaskAction& action = plan.actions[a];
      for (int needed : action.after[r]) CHECK(removed.count(needed));
      this_step.insert(action.object);
      if (action.grasp_target) holding[r] = 1;
    }
    removed.insert(this_step.begin(), this_step.end());
  }
  CHECK(taken == plan.actions.size());
}

}  // namespace reachgraph::testing
