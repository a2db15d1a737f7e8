#include <fstream>
#include <set>
#include <sstream>

#include "api/request_reader.h"
#include "api/result_writer.h"
#include "planning/kinematics/kinematics_memory.h"
#include "planning/motion/object_contacts.h"
#include "planning/plan_solver.h"
#include "planning/verify/plan_checker.h"
#include "tests/support/example_file.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

std::string example(const std::string& name) {
  return testing::exampleFile(name);
}

// Far beyond what a plan takes here, so that a machine 10x slower (the
// sanitizer build) still finishes: the assertions are about answers, not speed.
constexpr double kTimeLimit = 900;

// Solved, every removal was in some arm's SO of a node of the graph, and
// every step's paths start where the arm is (home) and are timed forwards.
void checkSolvedHonestly(const std::string& name, const api::ReadRequest& read,
                         const PlanResult& result) {
  INFO(name);
  REQUIRE(result.solved());
  const nlohmann::json json = api::resultJson(read.request, result);
  CHECK(json["solved"] == true);
  std::set<std::string> in_some_so;
  for (const auto& node : json["graph"]["nodes"])
    for (const auto& [robot, obstacles] : node["obstacles"].items())
      for (const auto& id : obstacles) in_some_so.insert(id.get<std::string>());
  std::set<std::string> grasped;
  for (const auto& step : json["sequence"]) {
    for (const RobotModel& model : read.request.cell->robots) {
      const std::string& robot = model.name;
      if (step[robot].is_null()) continue;
      const auto& action = step[robot];
      if (action["action"] == "remove")
        CHECK(in_some_so.count(action["object"].get<std::string>()));
      if (action["action"] == "grasp") grasped.insert(action["object"].get<std::string>());
      double last_t = -1.0;
      for (const auto& segment : action["trajectory"]["segments"])
        for (const auto& point : segment["points"]) {
          CHECK(point["t"].get<double>() >= last_t);
          last_t = point["t"].get<double>();
          CHECK(point["q"].size() == 6);
        }
    }
  }
  CHECK(grasped.size() == read.request.targets.size());
  CHECK(json["stats"]["paths"][read.request.cell->robots[0].name].get<int>() > 0);
  const std::string dot = api::graphDot(json["graph"]);
  CHECK(dot.rfind("digraph", 0) == 0);
  // Where the time went: the stages that every solved plan passes through
  // took some, and together no more than the whole.
  double staged = 0.0;
  for (double seconds : result.stages.seconds) staged += seconds;
  CHECK(staged <= result.total_time_s);
  for (Stage stage : {Stage::kSetup, Stage::kTaskGraph, Stage::kSchedule, Stage::kSegments,
                      Stage::kTiming, Stage::kCheck}) {
    INFO(stageName(stage));
    CHECK(result.stages[stage] > 0.0);
  }
  if (read.request.options.planner == PlannerKind::kMinRemoval) {
    CHECK(result.stages[Stage::kLabelSearch] > 0.0);
    CHECK(result.stages[Stage::kLabelSweep] + result.stages[Stage::kGraspGoals] > 0.0);
  }
}

void checkSolvedHonestly(const std::string& name, PlannerKind planner) {
  api::ReadRequest read = api::parsePlanRequest(example(name));
  read.request.options.planner = planner;
  checkSolvedHonestly(name, read, solvePlan(read.request, Termination::after(kTimeLimit)));
}

TEST_CASE("end to end with the real planner: the examples are solved honestly", "[e2e]") {
  checkSolvedHonestly("experiment1.json", PlannerKind::kMinRemoval);
  checkSolvedHonestly("experiment2.json", PlannerKind::kMinRemoval);
  checkSolvedHonestly("inline_cell.json", PlannerKind::kMinRemoval);
  checkSolvedHonestly("experiment1.json", PlannerKind::kRrtConnect);
}

// A result without what depends on the work done: times, and counts of
// checks and of paths (what the kept contacts of earlier requests save).
nlohmann::json withoutWork(nlohmann::json result) {
  nlohmann::json& stats = result["stats"];
  for (const char* work : {"planning_time_s", "average_time_per_path_s", "total_time_s",
                           "collision_checks", "collision_checks_ahead", "execution", "check"})
    stats.erase(work);
  return result;
}

TEST_CASE("a table planned again, on what earlier requests swept, gets the same plan", "[e2e]") {
  for (const char* name : {"clutter25.json", "experiment2.json", "inline_cell.json"}) {
    INFO(name);
    api::ReadRequest read = api::parsePlanRequest(example(name));
    // One arm after the other: with both at once, the arm answered first
    // prepares what may come next for as long as the other takes, so what
    // is asked of the caches would hang on timing.
    read.request.options.concurrent_arms = false;
    const PlanResult first = solvePlan(read.request, Termination::after(kTimeLimit));
    const ObjectContactStats before = objectContactStats();
    const KinematicsMemory::Stats kinematics_before = PlanningCaches::process().kinematics.stats();
    const PlanResult again = solvePlan(read.request, Termination::after(kTimeLimit));
    REQUIRE(first.solved());
    CHECK(withoutWork(api::resultJson(read.request, again)) ==
          withoutWork(api::resultJson(read.request, first)));
    CHECK(again.tasks.collision_checks <= first.tasks.collision_checks);
    CHECK(objectContactStats().from_cache > before.from_cache);
    // Every IK solution and tip line of the first plan was kept: the second asks nothing new.
    const KinematicsMemory::Stats kinematics_after = PlanningCaches::process().kinematics.stats();
    CHECK(kinematics_after.hits > kinematics_before.hits);
    CHECK(kinematics_after.misses == kinematics_before.misses);
  }
}

TEST_CASE("a plan with caches of its own fills those and leaves the process's alone", "[e2e]") {
  const api::ReadRequest read = api::parsePlanRequest(example("experiment2.json"));
  const KinematicsMemory::Stats process_before = PlanningCaches::process().kinematics.stats();
  PlanningCaches own(2, std::size_t{8} << 20);
  const PlanResult planned = solvePlan(read.request, Termination::after(kTimeLimit), own);
  REQUIRE(planned.solved());
  CHECK(own.roadmaps.size() == 2);  // one per arm
  CHECK(own.roadmaps.capacity() == 2);
  CHECK(own.kinematics.stats().misses > 0);
  CHECK(own.kinematics.stats().max_bytes == std::size_t{8} << 20);
  const KinematicsMemory::Stats process_after = PlanningCaches::process().kinematics.stats();
  CHECK(process_after.hits == process_before.hits);
  CHECK(process_after.misses == process_before.misses);
  // Planned again with them: nothing new to solve.
  const KinematicsMemory::Stats own_before = own.kinematics.stats();
  solvePlan(read.request, Termination::after(kTimeLimit), own);
  CHECK(own.kinematics.stats().misses == own_before.misses);
}

TEST_CASE("clutter25: solved, the plan checker passed it before it went out", "[e2e]") {
  // C18 is reached only through C13, the other target: C13 is taken first,
  // by the other arm. The checker runs in the planner's loop; what it finds
  // an action touch goes back to the task graph as that action's obstacle.
  const api::ReadRequest read = api::parsePlanRequest(example("clutter25.json"));
  const PlanResult result = solvePlan(read.request, Termination::after(kTimeLimit));
  checkSolvedHonestly("clutter25.json", read, result);
  REQUIRE(result.solved());
  CHECK(result.checked);
  CHECK(result.check.ok());
  // The independent check, as `reachgraph verify` runs it, agrees.
  CHECK(checkPlan(read.request, result.execution.plan).ok());
  const nlohmann::json json = api::resultJson(read.request, result);
  CHECK(json["stats"]["check"]["violations"] == 0);
  CHECK(json["stats"]["rounds"] == result.rounds);
}

TEST_CASE("clutter25: the same plan with the arms asked at once as one after another", "[e2e]") {
  // Each with caches of its own, so neither answers from what the other learned.
  api::ReadRequest read = api::parsePlanRequest(example("clutter25.json"));
  PlanningCaches at_once_caches, one_by_one_caches;
  read.request.options.concurrent_arms = true;
  const PlanResult at_once =
      solvePlan(read.request, Termination::after(kTimeLimit), at_once_caches);
  read.request.options.concurrent_arms = false;
  const PlanResult one_by_one =
      solvePlan(read.request, Termination::after(kTimeLimit), one_by_one_caches);
  REQUIRE(at_once.solved());
  nlohmann::json a = api::resultJson(read.request, at_once);
  nlohmann::json b = api::resultJson(read.request, one_by_one);
  // Asked at once, the arm answered first prepares questions still to
  // come: checks the questions then skip, and some for questions that never
  // come. Asked one after another, nothing is made ahead.
  CHECK(b["stats"]["collision_checks_ahead"] == 0);
  CHECK(b["stats"]["collision_checks"] <= a["stats"]["collision_checks"]);
  CHECK(b["stats"]["collision_checks"] >= a["stats"]["collision_checks"].get<long>() -
                                              a["stats"]["collision_checks_ahead"].get<long>());
  CHECK(a["stats"]["collision_checks_ahead"] > 0);
  CHECK(a["stats"]["paths"] == b["stats"]["paths"]);
  a.erase("stats");  // the rest are times
  b.erase("stats");
  CHECK(a == b);
  CHECK(at_once.stages[Stage::kSecondArm] > 0.0);
  CHECK(one_by_one.stages[Stage::kSecondArm] == 0.0);
}

TEST_CASE("a target that cannot be had leaves a plan for the others", "[e2e]") {
  api::ReadRequest read = api::parsePlanRequest(R"({"cell": "dual_ur5",
    "objects": [{"id": "far", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
                 "pose": {"position": {"x": 2.5, "y": 0.0, "z": 0.06}}},
                {"id": "near", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
                 "pose": {"position": {"x": 0.5, "y": 0.0, "z": 0.06}}}],
    "targets": [{"object": "far"}, {"object": "near"}]})");
  const PlanResult result = solvePlan(read.request, Termination::after(kTimeLimit));
  CHECK_FALSE(result.solved());
  CHECK(result.partial());
  const nlohmann::json json = api::resultJson(read.request, result);
  CHECK(json["solved"] == false);
  REQUIRE(json["unsolved"].size() == 1);
  CHECK(json["unsolved"][0]["object"] == "far");
  CHECK(json["unsolved"][0]["reason"] == "unreachable");
  REQUIRE(json["sequence"].size() == 1);
  bool grasped_near = false;
  for (const RobotModel& model : read.request.cell->robots) {
    const auto& action = json["sequence"][0][model.name];
    if (!action.is_null() && action["action"] == "grasp" && action["object"] == "near")
      grasped_near = true;
  }
  CHECK(grasped_near);
  // Checked for the target it reached; the whole request's check names the other.
  PlanCheckOptions reached;
  reached.held_targets = {"near"};
  CHECK(checkPlan(read.request, result.execution.plan, reached).ok());
  const PlanCheckReport whole = checkPlan(read.request, result.execution.plan);
  REQUIRE(whole.violations.size() == 1);
  CHECK(whole.violations[0].kind == ViolationKind::kTargetNotHeld);
}

TEST_CASE("an unreachable target is an answer, not an error", "[e2e]") {
  api::ReadRequest read = api::parsePlanRequest(R"({"cell": "dual_ur5",
    "objects": [{"id": "far", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
                 "pose": {"position": {"x": 2.5, "y": 0.0, "z": 0.06}}}],
    "targets": [{"object": "far"}]})");
  const PlanResult result = solvePlan(read.request, Termination::after(kTimeLimit));
  CHECK_FALSE(result.solved());
  const nlohmann::json json = api::resultJson(read.request, result);
  REQUIRE(json["unsolved"].size() == 1);
  CHECK(json["unsolved"][0]["object"] == "far");
  CHECK(json["unsolved"][0]["reason"] == "unreachable");
  CHECK(json["sequence"].empty());
}

TEST_CASE("two targets only one arm reaches: one is had, the other no_free_arm", "[e2e]") {
  // Both far out on R2's side, beyond R1's reach: R2 can hold only one.
  api::ReadRequest read = api::parsePlanRequest(R"({"cell": "dual_ur5",
    "objects": [{"id": "A", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
                 "pose": {"position": {"x": 0.45, "y": -0.52, "z": 0.06}}},
                {"id": "B", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
                 "pose": {"position": {"x": 0.62, "y": -0.52, "z": 0.06}}}],
    "targets": [{"object": "A"}, {"object": "B"}]})");
  const PlanResult result = solvePlan(read.request, Termination::after(kTimeLimit));
  CHECK_FALSE(result.solved());
  // The one the graph gave R1 (which cannot reach it) is asked of R1 alone:
  // no way, so it is the arm's other target that R2 holds.
  CHECK(result.rounds == 2);
  CHECK(result.partial());
  const nlohmann::json json = api::resultJson(read.request, result);
  REQUIRE(json["unsolved"].size() == 1);
  CHECK(json["unsolved"][0]["reason"] == "no_free_arm");
  CHECK(json["sequence"].size() == 1);
}

}  // namespace
}  // namespace reachgraph
