#include <algorithm>
#include <string>

#include "planning/execution/executable_plan_builder.h"
#include "planning/motion/motion_planner.h"
#include "planning/scene/grasps.h"
#include "planning/verify/plan_checker.h"
#include "tests/support/test_scenes.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

using testing::fixedBox;
using testing::standingCylinder;

// T in a fixed box open towards the arms, O in its doorway: whichever arm
// grasps T, O goes first.
PlanRequest doorwayRequest() {
  std::vector<SceneObject> objects = {standingCylinder("T", 0.55, 0.0),
                                      standingCylinder("O", 0.45, 0.0)};
  objects.push_back(fixedBox("wall_left", {0.555, 0.12, 0.13}, {0.23, 0.02, 0.26}));
  objects.push_back(fixedBox("wall_right", {0.555, -0.12, 0.13}, {0.23, 0.02, 0.26}));
  objects.push_back(fixedBox("wall_back", {0.68, 0.0, 0.13}, {0.02, 0.26, 0.26}));
  objects.push_back(fixedBox("roof", {0.555, 0.0, 0.27}, {0.25, 0.26, 0.02}));
  return testing::dualUr5Request(objects, {{"T", std::nullopt}});
}

struct Planned {
  PlanRequest request;
  CollisionWorld world;
  TaskPlan tasks;
  int remove_o = -1, grasp_t = -1;  // action indices

  explicit Planned(PlanRequest scene)
      : request(std::move(scene)), world(*request.cell, request.objects, parked()) {
    auto planner = makeMotionPlanner(PlannerKind::kMinRemoval, *request.cell, world);
    TaskQuery query;
    for (const RobotModel& robot : request.cell->robots) query.starts.push_back(robot.home);
    for (const SceneObject& object : request.objects) query.grasps.push_back(graspsOf(object));
    query.target_objects = {request.objectIndex("T")};
    query.target_robots = {-1};
    query.seed = 1;
    tasks = planTasks(query, *planner, 2, Termination::after(900));
    for (std::size_t a = 0; a < tasks.actions.size(); ++a) {
      const int object = tasks.actions[a].object;
      if (object == request.objectIndex("O")) remove_o = static_cast<int>(a);
      if (object == request.objectIndex("T")) grasp_t = static_cast<int>(a);
    }
  }
  static CollisionWorldOptions parked() {
    CollisionWorldOptions options;
    options.park_other_robots = true;
    return options;
  }
  // Step 0: R1 removes O; step 1: R2 grasps T.
  TaskSequence oneByR1ThenR2() const {
    TaskSequence sequence;
    sequence.steps = {TaskStep{{remove_o, -1}}, TaskStep{{-1, grasp_t}}};
    sequence.robot_of_action.assign(tasks.actions.size(), 0);
    sequence.robot_of_action[grasp_t] = 1;
    return sequence;
  }
};

// Which arm acts in the plan's step `s` on `object`, or -1.
int armActingOn(const ExecutablePlan& plan, std::size_t s, int object) {
  for (std::size_t r = 0; r < plan.steps.at(s).arms.size(); ++r)
    if (plan.steps[s].arms[r] && plan.steps[s].arms[r]->object == object)
      return static_cast<int>(r);
  return -1;
}

TEST_CASE("a removal its arm cannot carry away goes to the other arm", "[execution]") {
  // R1 cannot reach its disposal pose, so it finds no transport for O; the
  // step is handed to R2, which can, and the plan runs.
  PlanRequest request = doorwayRequest();
  const std::string r1 = request.cell->robots[0].name;
  request.options.disposal[r1] = makePose(Eigen::Vector3d(3.0, 0.0, 1.0));
  const Planned planned(request);
  REQUIRE(planned.tasks.solved());
  REQUIRE(planned.remove_o >= 0);
  REQUIRE(planned.grasp_t >= 0);
  const std::vector<int>& capable = planned.tasks.actions[planned.remove_o].capable;
  REQUIRE(std::find(capable.begin(), capable.end(), 1) != capable.end());

  const ExecutionOutcome outcome =
      buildExecutablePlan(planned.request, planned.world, planned.tasks, planned.oneByR1ThenR2(),
                          Termination::after(900));
  INFO(static_cast<int>(outcome.reason) << ": " << outcome.detail);
  REQUIRE(outcome.executable);
  REQUIRE(outcome.plan.steps.size() >= 2);
  const int o = planned.request.objectIndex("O");
  const int t = planned.request.objectIndex("T");
  CHECK(armActingOn(outcome.plan, 0, o) == 1);
  CHECK(armActingOn(outcome.plan, outcome.plan.steps.size() - 1, t) == 1);
  const PlanCheckReport report = checkPlan(planned.request, outcome.plan);
  std::string violations;
  for (const PlanViolation& violation : report.violations)
    violations +=
        std::to_string(static_cast<int>(violation.kind)) + ": " + violation.message + "\n";
  INFO(violations);
  CHECK(report.ok());
}

TEST_CASE("a step runs on the arm it was given when that arm can", "[execution]") {
  const Planned planned(doorwayRequest());
  REQUIRE(planned.tasks.solved());
  REQUIRE(planned.remove_o >= 0);
  const ExecutionOutcome outcome =
      buildExecutablePlan(planned.request, planned.world, planned.tasks, planned.oneByR1ThenR2(),
                          Termination::after(900));
  INFO(static_cast<int>(outcome.reason) << ": " << outcome.detail);
  REQUIRE(outcome.executable);
  CHECK(armActingOn(outcome.plan, 0, planned.request.objectIndex("O")) == 0);
  CHECK(checkPlan(planned.request, outcome.plan).ok());
}

TEST_CASE("when neither arm can carry a removal away, the plan names it and why", "[execution]") {
  PlanRequest request = doorwayRequest();
  for (const RobotModel& robot : request.cell->robots)
    request.options.disposal[robot.name] = makePose(Eigen::Vector3d(3.0, 0.0, 1.0));
  const Planned planned(request);
  REQUIRE(planned.tasks.solved());
  REQUIRE(planned.remove_o >= 0);
  const ExecutionOutcome outcome =
      buildExecutablePlan(planned.request, planned.world, planned.tasks, planned.oneByR1ThenR2(),
                          Termination::after(900));
  CHECK_FALSE(outcome.executable);
  CHECK(outcome.reason == ExecutionFailure::kNoTransport);
  CHECK(outcome.failed_object == planned.request.objectIndex("O"));
  CHECK_FALSE(outcome.detail.empty());
}

}  // namespace
}  // namespace reachgraph
