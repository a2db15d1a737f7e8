// The two arms' motion questions of a node asked at once (one on a helper
// thread) must build the task graph the questions asked one after another
// build: the same nodes, ways, arcs and actions, and each arm asked the
// same questions in the same order.
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <vector>

#include "planning/task/task_planner.h"
#include "tests/planning/scripted_planner.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

using testing::query;
using testing::ScriptedPlanner;

// A script that may be asked for both robots at once: each robot's
// questions recorded on its own, with the thread that asked them.
class ConcurrentScript : public MotionPlanner {
 public:
  explicit ConcurrentScript(ScriptedPlanner& script, bool concurrent = true)
      : script_(script), concurrent_(concurrent) {}
  std::string name() const override { return "concurrent script"; }
  bool answersRobotsConcurrently() const override { return concurrent_; }
  // Per robot, each question: the object and what it forbade.
  std::map<int, std::vector<std::pair<int, std::vector<int>>>> asked;
  std::map<int, std::set<std::thread::id>> threads;
  int throw_for_robot = -1;
  // Questions prepared ahead (robot, object), and of those, how many had
  // been asked already unconstrained: preparing one then is wasted work.
  std::vector<std::pair<int, int>> prepared;
  int prepared_after_asked = 0;
  static constexpr long kChecksAhead = 3;  // what each preparation reports

 protected:
  void checkRequest(const MotionRequest&) const override {}
  MotionResult planChecked(const MotionRequest& request, const Termination& termination) override {
    const std::lock_guard<std::mutex> lock(mutex_);  // the script itself is not made for two
    if (request.robot == throw_for_robot) throw std::invalid_argument("scripted failure");
    asked[request.robot].emplace_back(
        request.object, request.forbidden ? request.forbidden->elements() : std::vector<int>{});
    threads[request.robot].insert(std::this_thread::get_id());
    return script_.plan(request, termination);
  }
  std::optional<long> prepareChecked(const MotionRequest& request,
                                     const std::function<bool()>&) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    prepared.emplace_back(request.robot, request.object);
    for (const auto& [object, forbidden] : asked[request.robot])
      if (object == request.object && forbidden.empty()) ++prepared_after_asked;
    return kChecksAhead;
  }

 private:
  ScriptedPlanner& script_;
  bool concurrent_;
  std::mutex mutex_;
};

// Everything planTasks decides, in a form that compares.
auto decided(const TaskPlan& plan) {
  std::vector<
      std::tuple<int, bool, int, int, std::vector<int>, std::vector<ArmState>,
                 std::vector<UnreachableReason>, std::vector<std::vector<std::vector<int>>>>>
      nodes;
  for (const TaskNode& node : plan.graph.nodes()) {
    std::vector<std::vector<std::vector<int>>> ways;
    for (const auto& arm : node.ways) {
      ways.emplace_back();
      for (const TaskWay& way : arm) ways.back().push_back(way.obstacles);
    }
    nodes.emplace_back(node.object, node.target, node.root, node.root_cost, node.parents,
                       node.state, node.reason, ways);
  }
  std::vector<std::tuple<int, int, int, int, bool>> arcs;
  for (const TaskArc& arc : plan.graph.arcs())
    arcs.emplace_back(arc.parent, arc.child, arc.robot, arc.way, arc.is_and);
  std::vector<
      std::tuple<int, int, bool, std::vector<int>, std::vector<std::vector<int>>, std::vector<int>>>
      actions;
  for (const TaskAction& action : plan.actions)
    actions.emplace_back(action.object, action.robot, action.grasp_target, action.capable,
                         action.after, action.way);
  std::vector<std::tuple<int, bool, TargetFailure, std::vector<int>>> targets;
  for (const TargetOutcome& target : plan.targets)
    targets.emplace_back(target.object, target.solved, target.reason, target.blocking);
  return std::make_tuple(nodes, arcs, actions, targets, plan.paths, plan.alternative_queries);
}

// A random table of 14 objects: each (robot, object) free, blocked by one
// to three others (some ways around them too) or unreachable.
void randomScript(std::uint64_t seed, ScriptedPlanner* script) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> object(1, 14), kind(0, 9), count(1, 3);
  for (int robot = 0; robot < 2; ++robot) {
    for (int o = 1; o <= 14; ++o) {
      const int k = kind(rng);
      if (k == 0) continue;  // unreachable
      if (k <= 3) {
        script->free(robot, o);
        continue;
      }
      auto draw = [&] {
        std::set<int> way;
        for (int n = count(rng); n > 0; --n)
          if (const int b = object(rng); b != o) way.insert(b);
        return std::vector<int>(way.begin(), way.end());
      };
      script->blocked(robot, o, draw());
      for (int more = k - 6; more > 0; --more) script->otherwise(robot, o, draw());
    }
  }
}

TEST_CASE("the arms asked at once build the graph they build asked one after another",
          "[task][concurrent]") {
  int concurrent_nodes = 0;
  std::size_t prepared = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    INFO("seed " << seed);
    ScriptedPlanner script_a, script_b;
    randomScript(seed, &script_a);
    randomScript(seed, &script_b);
    ConcurrentScript at_once(script_a, true), one_by_one(script_b, false);
    const TaskQuery asked = query({1, 2, 3});
    const TaskPlan a = planTasks(asked, at_once, 2, Termination());
    const TaskPlan b = planTasks(asked, one_by_one, 2, Termination());
    CHECK(decided(a) == decided(b));
    CHECK(at_once.asked == one_by_one.asked);
    CHECK(a.query_time_s.size() == b.query_time_s.size());
    // The arm answered first prepared questions still to come, never one
    // asked already; their checks count in the plan's, and only theirs.
    CHECK(one_by_one.prepared.empty());
    CHECK(at_once.prepared_after_asked == 0);
    CHECK(a.collision_checks ==
          b.collision_checks +
              ConcurrentScript::kChecksAhead * static_cast<long>(at_once.prepared.size()));
    prepared += at_once.prepared.size();
    // Robot 0 on the planning thread; robot 1 there too when asked alone (a
    // question around a dead end), else on one other thread, kept throughout.
    CHECK(at_once.threads[0] == std::set<std::thread::id>{std::this_thread::get_id()});
    std::set<std::thread::id> helpers = at_once.threads[1];
    helpers.erase(std::this_thread::get_id());
    CHECK(helpers.size() <= 1);
    concurrent_nodes += helpers.empty() ? 0 : 1;
    CHECK(one_by_one.threads[1].size() <= 1);
  }
  CHECK(concurrent_nodes > 100);  // most scripts do ask both arms at once
  CHECK(prepared > 0);
}

TEST_CASE("the arms are asked one after another where the query says so", "[task][concurrent]") {
  ScriptedPlanner script;
  randomScript(7, &script);
  ConcurrentScript planner(script);
  TaskQuery asked = query({1, 2, 3});
  asked.concurrent_arms = false;
  planTasks(asked, planner, 2, Termination());
  CHECK(planner.threads[1] == std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST_CASE("a question that throws on the helper thread comes out of planTasks",
          "[task][concurrent]") {
  ScriptedPlanner script;
  script.blocked(0, 1, {2});
  script.blocked(1, 1, {2});
  ConcurrentScript planner(script);
  planner.throw_for_robot = 1;
  CHECK_THROWS_AS(planTasks(query({1}), planner, 2, Termination()), std::invalid_argument);
  planner.throw_for_robot = 0;
  CHECK_THROWS_AS(planTasks(query({1}), planner, 2, Termination()), std::invalid_argument);
}

}  // namespace
}  // namespace reachgraph
