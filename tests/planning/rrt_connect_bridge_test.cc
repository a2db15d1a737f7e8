#include "planning/motion/rrt_connect_bridge.h"

#include "planning/robot/builtin_cells.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

// A joint space in which `walled` is valid but unreachable: a shell of
// invalid configurations surrounds it.
struct ShelledGoal {
  Eigen::VectorXd walled;
  bool operator()(const Eigen::VectorXd& q) const {
    const double away = (q - walled).cwiseAbs().maxCoeff();
    return away <= 0.05 || away >= 0.2;
  }
};

TEST_CASE("one search toward several goals reaches an open one past a walled one", "[motion]") {
  const KinematicChain& chain = builtinCell("dual_ur5")->robots[0].chain;
  const Eigen::VectorXd start = builtinCell("dual_ur5")->robots[0].home;
  Eigen::VectorXd walled = start, open = start;
  walled[0] += 1.0;
  open[0] -= 1.0;
  open[1] += 0.3;
  const ShelledGoal valid{walled};
  RrtConnectBridge dut(chain, valid, 11);
  const auto connected = dut.connectToAny(start, {walled, open}, 20000, Termination());
  REQUIRE(connected.has_value());
  CHECK(connected->goal == 1);
  REQUIRE(connected->path.size() >= 2);
  CHECK(connected->path.front() == start);
  CHECK(connected->path.back() == open);
  for (const Eigen::VectorXd& q : connected->path) CHECK(valid(q));
}

TEST_CASE("goals all walled off cost one search's budget, not one a goal", "[motion]") {
  const KinematicChain& chain = builtinCell("dual_ur5")->robots[0].chain;
  const Eigen::VectorXd start = builtinCell("dual_ur5")->robots[0].home;
  std::vector<Eigen::VectorXd> goals;
  for (double turn : {0.8, 1.6, 2.4}) {
    Eigen::VectorXd goal = start;
    goal[0] += turn;
    goals.push_back(goal);
  }
  // Each goal in a shell of its own.
  auto valid = [&goals](const Eigen::VectorXd& q) {
    for (const Eigen::VectorXd& goal : goals)
      if (!ShelledGoal{goal}(q)) return false;
    return true;
  };
  constexpr long kBudget = 3000;
  RrtConnectBridge dut(chain, valid, 3);
  CHECK_FALSE(dut.connectToAny(start, goals, kBudget, Termination()).has_value());
  // The budget, and what was in flight when it ran out (the search stops
  // between its steps): far from three searches' worth.
  CHECK(dut.checks() > kBudget);
  CHECK(dut.checks() < 2 * kBudget);
}

TEST_CASE("a search toward no valid goal checks nothing more", "[motion]") {
  const KinematicChain& chain = builtinCell("dual_ur5")->robots[0].chain;
  const Eigen::VectorXd start = builtinCell("dual_ur5")->robots[0].home;
  Eigen::VectorXd inside = start;
  inside[0] += 1.0;
  Eigen::VectorXd in_shell = inside;
  in_shell[2] += 0.1;
  RrtConnectBridge dut(chain, ShelledGoal{inside}, 3);
  CHECK_FALSE(dut.connectToAny(start, {in_shell}, 3000, Termination()).has_value());
  CHECK(dut.checks() == 2);  // the start and the goal
}

}  // namespace
}  // namespace reachgraph
