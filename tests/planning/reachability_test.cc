#include "planning/reach/reachability.h"

#include <algorithm>

#include "tests/support/test_scenes.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

using testing::dualUr5Request;
using testing::standingCylinder;

const TargetArmReport& entryFor(const ReachabilityReport& report, const std::string& object,
                                const std::string& robot) {
  for (const auto& entry : report.entries)
    if (entry.object == object && entry.robot == robot) return entry;
  throw std::logic_error("no entry for " + object + "/" + robot);
}

bool anySolutionTouches(const TargetArmReport& entry, const std::string& id) {
  for (const auto& grasp : entry.grasp_reports)
    for (const auto& solution : grasp.solutions)
      if (!solution.fixed_collision && !solution.self_collision &&
          std::count(solution.removable.begin(), solution.removable.end(), id))
        return true;
  return false;
}

TEST_CASE("a target in the shared middle of the table is reachable by both arms") {
  const ReachabilityReport dut = checkReachability(
      dualUr5Request({standingCylinder("O1", 0.55, 0.0)}, {Target{"O1", std::nullopt}}));
  REQUIRE(dut.entries.size() == 2);
  for (const char* robot : {"R1", "R2"}) {
    const TargetArmReport& entry = entryFor(dut, "O1", robot);
    CHECK(entry.ik_solver == "ur_analytic");
    CHECK(entry.grasps == 35);
    CHECK(entry.reachable > 0);
    CHECK(entry.free > 0);
  }
}

TEST_CASE("grasps through a removable cylinder report it as touched") {
  // O3 stands right in front of O1, between it and the arms.
  const ReachabilityReport dut = checkReachability(
      dualUr5Request({standingCylinder("O1", 0.60, 0.0), standingCylinder("O3", 0.52, 0.0)},
                     {Target{"O1", "R2"}}));
  CHECK(anySolutionTouches(entryFor(dut, "O1", "R1"), "O3"));
  CHECK(anySolutionTouches(entryFor(dut, "O1", "R2"), "O3"));
  CHECK_FALSE(entryFor(dut, "O1", "R1").assigned);
  CHECK(entryFor(dut, "O1", "R2").assigned);
}

TEST_CASE("a target out of reach has no IK solutions") {
  const ReachabilityReport dut = checkReachability(
      dualUr5Request({standingCylinder("far", 2.5, 0.0)}, {Target{"far", std::nullopt}}));
  for (const auto& entry : dut.entries) CHECK(entry.reachable == 0);
}

}  // namespace
}  // namespace reachgraph
