#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "api/outcome_names.h"
#include "api/request_error.h"
#include "api/request_reader.h"
#include "api/result_reader.h"
#include "api/result_writer.h"
#include "api/urscript_writer.h"
#include "planning/collision/collision_world.h"
#include "planning/plan_solver.h"
#include "planning/verify/plan_checker.h"
#include "tests/support/example_file.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

std::string example(const std::string& name) {
  return testing::exampleFile(name);
}

struct Planned {
  PlanRequest request;
  nlohmann::json result;
  ExecutablePlan plan;  // read back from the result document, as `reachgraph verify` does
};

Planned planned(const std::string& request_text, PlannerKind planner = PlannerKind::kMinRemoval) {
  Planned out;
  out.request = api::parsePlanRequest(request_text).request;
  out.request.options.planner = planner;
  const PlanResult result = solvePlan(out.request, Termination::after(900));
  REQUIRE(result.solved());
  out.result = api::resultJson(out.request, result);
  out.plan = api::readExecutablePlan(out.result, out.request);
  return out;
}

// Two cylinders on the built-in cell, A for R1 and B for R2.
std::string pinnedPair(double ax, double ay, double bx, double by) {
  auto cylinder = [](const char* id, double x, double y) {
    return nlohmann::json{{"id", id},
                          {"shape", {{"type", "cylinder"}, {"radius", 0.03}, {"height", 0.12}}},
                          {"pose", {{"position", {{"x", x}, {"y", y}, {"z", 0.06}}}}}};
  };
  return nlohmann::json{
      {"cell", "dual_ur5"},
      {"objects", {cylinder("A", ax, ay), cylinder("B", bx, by)}},
      {"targets", {{{"object", "A"}, {"robot", "R1"}}, {{"object", "B"}, {"robot", "R2"}}}},
      {"options", {{"seed", 1}}}}
      .dump();
}

std::string describe(const PlanCheckReport& report) {
  std::string text;
  for (const PlanViolation& v : report.violations)
    text += "step " + std::to_string(v.step) + " " + v.robot + " t=" + std::to_string(v.t) + " " +
            api::violationKindName(v.kind) + ": " + v.message + "\n";
  return text;
}

const PlanViolation* find(const PlanCheckReport& report, const std::string& kind) {
  for (const PlanViolation& v : report.violations)
    if (api::violationKindName(v.kind) == kind) return &v;
  return nullptr;
}

// The first step in which `robot` acts, and its action.
std::pair<int, ArmAction*> firstAction(ExecutablePlan* plan, int robot) {
  for (std::size_t s = 0; s < plan->steps.size(); ++s)
    if (plan->steps[s].arms[robot]) return {static_cast<int>(s), &*plan->steps[s].arms[robot]};
  FAIL("the robot never acts");
  return {-1, nullptr};
}

// The plan's first delivery.
ArmAction* firstDelivery(ExecutablePlan* plan) {
  for (PlanStep& step : plan->steps)
    for (auto& action : step.arms)
      if (action && action->kind == ActionKind::kDeliver) return &*action;
  FAIL("the plan delivers nothing");
  return nullptr;
}

TEST_CASE("every plan the planners make verifies: segments, timing, coordination", "[verify]") {
  for (const auto& [name, planner] : std::vector<std::pair<std::string, PlannerKind>>{
           {"experiment1.json", PlannerKind::kMinRemoval},
           {"experiment2.json", PlannerKind::kMinRemoval},
           {"inline_cell.json", PlannerKind::kMinRemoval},
           {"experiment1.json", PlannerKind::kRrtConnect}}) {
    INFO(name);
    const Planned p = planned(example(name), planner);
    const PlanCheckReport report = checkPlan(p.request, p.plan);
    INFO(describe(report));
    CHECK(report.ok());
    CHECK(report.collision_checks > 100);
    // The document states the durations the checker replayed.
    double total = 0.0;
    for (const auto& step : p.result["sequence"]) total += step["duration_s"].get<double>();
    CHECK(p.result["stats"]["sequence_duration_s"].get<double>() == Approx(total));
    CHECK(total == Approx(p.plan.duration()));
    // Every point on a whole UR control cycle (8 ms), so both arms'
    // programs add up on the controller exactly as planned.
    for (const PlanStep& step : p.plan.steps)
      for (const auto& action : step.arms)
        if (action)
          for (const auto& segment : action->segments)
            for (const auto& point : segment.points) {
              const double cycles = point.t / 0.008;
              CHECK(std::abs(cycles - std::round(cycles)) < 1e-6);
            }
    // Removals run all six segments, grasps three (four when carried home).
    for (const PlanStep& step : p.plan.steps)
      for (const auto& action : step.arms) {
        if (!action) continue;
        if (action->kind == ActionKind::kRemove)
          CHECK(action->segments.size() == 6u);
        else
          CHECK((action->segments.size() == 3u || action->segments.size() == 4u));
      }
  }
}

TEST_CASE("three targets delivered to a tray: each at a free slot, checked, in the fewest steps",
          "[verify][place]") {
  const Planned p = planned(example("tray.json"));
  const PlanCheckReport report = checkPlan(p.request, p.plan);
  INFO(describe(report));
  CHECK(report.ok());
  // Each part goes to a slot of its own (let go just above it, to drop onto
  // it); the first slot holds a part already.
  const std::vector<Pose>& slots = p.request.targets[0].places;
  std::set<int> used;
  int deliveries = 0;
  for (const auto& step : p.result["sequence"])
    for (const auto& [robot, action] : step.items()) {
      if (!action.is_object() || action["action"] != "deliver") continue;
      ++deliveries;
      CHECK(action["trajectory"]["segments"].size() == 6u);
    }
  CHECK(deliveries == 3);
  for (const PlanStep& step : p.plan.steps)
    for (std::size_t r = 0; r < step.arms.size(); ++r) {
      const auto& action = step.arms[r];
      if (!action || action->kind != ActionKind::kDeliver) continue;
      const RobotModel& robot = p.request.cell->robots[r];
      const SceneObject& part = p.request.objects[action->object];
      const Pose X_WT_grasp = robot.X_WB * robot.chain.tipPose(action->segments[1].points.back().q);
      const Pose X_WT_release =
          robot.X_WB * robot.chain.tipPose(action->segments[4].points.front().q);
      const Pose X_WO = X_WT_release * X_WT_grasp.inverse() * part.X_WO;
      int slot = -1;
      for (std::size_t s = 0; s < slots.size(); ++s)
        if (translationDistance(X_WO, releasePoseAbove(slots[s])) < 1e-3)
          slot = static_cast<int>(s);
      CHECK(slot > 0);
      CHECK(used.insert(slot).second);
    }
  // The scheduler proves its steps the fewest: the two blockers, then the parts.
  CHECK(p.result["stats"]["scheduler_optimal"] == true);
  CHECK(p.plan.steps.size() == 3u);

  SECTION("a part let go away from every slot is caught") {
    ExecutablePlan bad = p.plan;
    ArmAction* delivery = firstDelivery(&bad);
    // Let go where the transport began: far from the tray.
    delivery->segments[4].points.front().q = delivery->segments[3].points.front().q;
    CHECK(find(checkPlan(p.request, bad), "wrong_place") != nullptr);
  }
  SECTION("a hand that sweeps sideways through the part it let go is caught") {
    ExecutablePlan bad = p.plan;
    ArmAction* delivery = firstDelivery(&bad);
    // Right after the release, the wrist swings the hand aside instead of
    // backing it off: it may touch the part only on its way back out.
    auto& retreat = delivery->segments[5].points;
    REQUIRE(retreat.size() >= 2);
    TrajectoryPoint swung = retreat[0];
    swung.q[4] += 0.3;
    TrajectoryPoint back = retreat[0];
    swung.t = retreat[0].t + 0.5;
    back.t = retreat[0].t + 1.0;
    for (std::size_t i = 1; i < retreat.size(); ++i) retreat[i].t += 1.0;
    retreat.insert(retreat.begin() + 1, {swung, back});
    for (std::size_t s = 0; s < bad.steps.size(); ++s) bad.steps[s].duration_s += 1.0;
    const PlanCheckReport report = checkPlan(p.request, bad);
    INFO(describe(report));
    bool hit = false;
    for (const PlanViolation& v : report.violations)
      hit = hit || (v.kind == ViolationKind::kObject &&
                    v.message.find("where it was put down") != std::string::npos &&
                    std::count(v.objects.begin(), v.objects.end(),
                               p.request.objects[delivery->object].id));
    CHECK(hit);
  }
  SECTION("a part that is never put down is caught") {
    ExecutablePlan bad = p.plan;
    bad.steps.pop_back();
    const PlanCheckReport short_of_one = checkPlan(p.request, bad);
    const PlanViolation* v = find(short_of_one, "target_not_held");
    REQUIRE(v != nullptr);
    CHECK(v->message.find("not at its place") != std::string::npos);
  }
}

TEST_CASE("a target whose every place is taken is told so, and the rest still plan",
          "[verify][place]") {
  nlohmann::json body = nlohmann::json::parse(example("tray.json"));
  // P1 may only go where "done" stands already.
  body["targets"][0]["place"] = body["targets"][0]["place"][0];
  PlanRequest request = api::parsePlanRequest(body.dump()).request;
  const PlanResult result = solvePlan(request, Termination::after(900));
  REQUIRE(result.tasks.targets.size() == 3u);
  CHECK(result.tasks.targets[0].reason == TargetFailure::kNoFreePlace);
  CHECK_FALSE(result.solved());
  const nlohmann::json document = api::resultJson(request, result);
  CHECK(document["unsolved"][0]["reason"] == "no_free_place");
  CHECK(document["sequence"].size() >= 1u);
}

TEST_CASE("a 7-joint arm plans, verifies and is timed on its own control cycle", "[verify]") {
  // Two arms laid out as the Franka Panda is published, solved by numeric
  // IK, with a 1 ms cycle and a 2 rad/s² acceleration limit of their own.
  const Planned p = planned(example("panda_cell.json"));
  REQUIRE(p.request.cell->robots[0].chain.dof() == 7);
  CHECK_FALSE(p.request.cell->robots[0].universal_robot);
  const PlanCheckReport report = checkPlan(p.request, p.plan);
  INFO(describe(report));
  CHECK(report.ok());
  bool off_ur_cycle = false;  // some point between two of a UR's 8 ms cycles
  for (const PlanStep& step : p.plan.steps)
    for (const auto& action : step.arms)
      if (action)
        for (const auto& segment : action->segments)
          for (const auto& point : segment.points) {
            const double cycles = point.t / 0.001;
            CHECK(std::abs(cycles - std::round(cycles)) < 1e-6);
            off_ur_cycle =
                off_ur_cycle || std::abs(point.t / 0.008 - std::round(point.t / 0.008)) > 1e-6;
          }
  CHECK(off_ur_cycle);
  // The result says what the controllers need, and no URScript is made.
  CHECK(p.result["robots"]["left"]["control_period_s"] == 0.001);
  CHECK(p.result["robots"]["left"]["acceleration_limit"] == 2.0);
  CHECK(p.result["robots"]["left"]["universal_robot"] == false);
  CHECK_THROWS_AS(api::urscriptProgram(p.result, "left"), api::NotAUniversalRobot);
  // Timed within its own acceleration limit: the same plan checked against a
  // tighter one is not.
  PlanRequest tighter = p.request;
  auto cell = std::make_shared<Cell>(*p.request.cell);
  for (RobotModel& robot : cell->robots) robot.max_joint_acceleration = 0.5;
  tighter.cell = cell;
  const PlanCheckReport tight = checkPlan(tighter, p.plan);
  CHECK(find(tight, "acceleration_limit") != nullptr);
}

TEST_CASE("two arms whose paths cross in the middle of the table: one waits, and the plan verifies",
          "[verify]") {
  // R1 (at y = +0.35) must take A on R2's side, R2 must take B far out on
  // R1's side: both reach across the middle at once.
  const Planned p = planned(pinnedPair(0.30, -0.10, 0.80, 0.10));
  REQUIRE(p.plan.steps.size() == 1);
  const PlanStep& step = p.plan.steps[0];
  REQUIRE(step.arms[0]);
  REQUIRE(step.arms[1]);
  // Without the delay they would collide; with it they do not.
  const double delay = std::max(step.arms[0]->startTime(), step.arms[1]->startTime());
  CHECK(delay > 0.0);
  CHECK(std::min(step.arms[0]->startTime(), step.arms[1]->startTime()) == 0.0);
  const PlanCheckReport report = checkPlan(p.request, p.plan);
  INFO(describe(report));
  CHECK(report.ok());
  ExecutablePlan together = p.plan;
  const int late = step.arms[0]->startTime() > 0.0 ? 0 : 1;
  for (auto& segment : together.steps[0].arms[late]->segments)
    for (auto& point : segment.points) point.t -= delay;
  CHECK(find(checkPlan(p.request, together), "arms") != nullptr);
}

TEST_CASE(
    "targets whose holding arms would lie across each other are carried home, and the plan "
    "verifies",
    "[verify]") {
  // Each arm must end holding an object on the other's side: held where
  // they were lifted, the two arms would lie across each other.
  const Planned p = planned(pinnedPair(0.45, -0.15, 0.45, 0.15));
  int carried = 0;
  for (const PlanStep& step : p.plan.steps)
    for (const auto& action : step.arms)
      if (action && action->kind == ActionKind::kGrasp && action->segments.size() == 4) {
        CHECK(action->segments.back().kind == SegmentKind::kTransport);
        ++carried;
      }
  CHECK(carried >= 1);
  const PlanCheckReport report = checkPlan(p.request, p.plan);
  INFO(describe(report));
  CHECK(report.ok());
}

TEST_CASE(
    "an arm that runs into the other holding its target gives that grasp up: clutter25 planned "
    "with another seed is solved",
    "[verify]") {
  // At this seed the checker first sends back a graze of R2's way to C13,
  // R1 is given C13 instead, and R2 then runs into R1 holding it, at its
  // lift and carried home alike. Giving up R2's grasps of the object it was
  // taking left the table unsolved after six rounds; giving up R1's grasp
  // of the target it holds solves it.
  nlohmann::json request = nlohmann::json::parse(example("clutter25.json"));
  request["options"]["seed"] = request["options"].value("seed", 0) + 7000;
  const PlanRequest read = api::parsePlanRequest(request.dump()).request;
  const PlanResult result = solvePlan(read, Termination::after(900));
  REQUIRE(result.solved());
  const ExecutablePlan plan = api::readExecutablePlan(api::resultJson(read, result), read);
  const PlanCheckReport report = checkPlan(read, plan);
  INFO(describe(report));
  CHECK(report.ok());
}

TEST_CASE("verify catches corrupted plans", "[verify]") {
  const Planned p = planned(example("experiment1.json"));
  REQUIRE(checkPlan(p.request, p.plan).ok());
  const CollisionWorld world(*p.request.cell, p.request.objects);

  SECTION("a point moved into a fixed object") {
    ExecutablePlan bad = p.plan;
    auto [step, action] = firstAction(&bad, 1);
    auto& points = action->segments[0].points;  // the approach
    Eigen::VectorXd into_table = points[points.size() / 2].q;
    // Lower the shoulder until the arm is in the table or a pedestal.
    for (int k = 1; k <= 30 && !world.checkRobot(1, into_table).fixed; ++k) into_table[1] += 0.1;
    REQUIRE(world.checkRobot(1, into_table).fixed);
    points[points.size() / 2].q = into_table;
    const PlanCheckReport report = checkPlan(p.request, bad);
    const PlanViolation* v = find(report, "fixed");
    REQUIRE(v != nullptr);
    CHECK(v->step == step + 1);
    CHECK(v->robot == "R2");
    CHECK_FALSE(v->objects.empty());
  }

  SECTION("a point between two control cycles") {
    ExecutablePlan bad = p.plan;
    auto [step, action] = firstAction(&bad, 0);
    auto& points = action->segments[0].points;
    points[points.size() / 2].t += 0.003;
    const PlanCheckReport report = checkPlan(p.request, bad);
    const PlanViolation* v = find(report, "off_control_period");
    REQUIRE(v != nullptr);
    CHECK(v->step == step + 1);
    CHECK(v->robot == "R1");
    CHECK(v->message.find("8.000 ms control cycle") != std::string::npos);
  }

  SECTION("two steps swapped: an obstacle is passed before it is removed") {
    ExecutablePlan bad = p.plan;
    REQUIRE(bad.steps.size() == 2);
    std::swap(bad.steps[0], bad.steps[1]);
    std::string cleared;
    for (const auto& action : bad.steps[0].arms)
      if (action && !action->obstacles_cleared.empty())
        cleared = p.request.objects[action->obstacles_cleared[0]].id;
    REQUIRE_FALSE(cleared.empty());
    const PlanCheckReport report = checkPlan(p.request, bad);
    bool passes_it = false;
    for (const PlanViolation& v : report.violations)
      if (v.step == 1 && v.kind == ViolationKind::kObject &&
          std::count(v.objects.begin(), v.objects.end(), cleared))
        passes_it = true;
    INFO(describe(report));
    CHECK(passes_it);
    CHECK(find(report, "hand_occupied") !=
          nullptr);  // R2, holding its target, is sent to remove an obstacle
  }

  SECTION("a segment sped up past its limits") {
    ExecutablePlan bad = p.plan;
    auto [step, action] = firstAction(&bad, 1);
    for (auto& segment : action->segments)
      for (auto& point : segment.points) point.t *= 0.5;
    const PlanCheckReport report = checkPlan(p.request, bad);
    INFO(describe(report));
    CHECK(find(report, "acceleration_limit") != nullptr);
    CHECK(find(report, "not_at_rest") != nullptr);
  }

  SECTION("both arms put into each other") {
    ExecutablePlan bad = p.plan;
    auto [step, action] = firstAction(&bad, 0);
    auto& points = action->segments[0].points;
    const Eigen::VectorXd other = bad.steps[step].arms[1]
                                      ? bad.steps[step].arms[1]->segments[0].points.front().q
                                      : p.request.cell->robots[1].home;
    // R1's base turned towards R2, the arm stretched out over it.
    Eigen::VectorXd reach = p.request.cell->robots[0].home;
    bool found = false;
    for (int i = 0; i <= 16 && !found; ++i) {
      for (int j = 0; j <= 10 && !found; ++j) {
        reach[0] = -1.0 - 0.05 * i;
        reach[2] = 1.5 - 0.15 * j;
        found = world.robotsCollide(reach, other) && !world.checkRobot(0, reach).fixed;
      }
    }
    REQUIRE(found);
    points.front().q = reach;  // held at the start of the step, when R2 stands at `other`
    const PlanCheckReport report = checkPlan(p.request, bad);
    INFO(describe(report));
    const PlanViolation* v = find(report, "arms");
    REQUIRE(v != nullptr);
    CHECK(v->step == step + 1);
  }

  SECTION("a point far outside the joint limits is reported, not sampled for ever") {
    ExecutablePlan bad = p.plan;
    auto [step, action] = firstAction(&bad, 1);
    action->segments[3].points[1].q[0] = 1e9;
    const PlanCheckReport report = checkPlan(p.request, bad);
    const PlanViolation* v = find(report, "joint_limit");
    REQUIRE(v != nullptr);
    CHECK(v->step == step + 1);
  }

  SECTION("a lift that does not rise, a transport with its points thinned out") {
    ExecutablePlan bad = p.plan;
    auto [step, action] = firstAction(&bad, 1);
    for (auto& point : action->segments[2].points) point.q = action->segments[2].points.front().q;
    auto& transport = action->segments[3].points;
    transport = {transport.front(), transport.back()};
    const PlanCheckReport report = checkPlan(p.request, bad);
    INFO(describe(report));
    CHECK(find(report, "not_lifted") != nullptr);
    CHECK(find(report, "sparse_points") != nullptr);
    CHECK(find(report, "discontinuity") !=
          nullptr);  // the lift no longer ends where the transport begins
  }

  SECTION("a target never grasped, an object removed twice") {
    ExecutablePlan bad = p.plan;
    bad.steps.pop_back();
    bad.steps.push_back(p.plan.steps[0]);
    const PlanCheckReport report = checkPlan(p.request, bad);
    CHECK(find(report, "target_not_held") != nullptr);
    CHECK(find(report, "absent_object") != nullptr);
  }

  SECTION("released somewhere else than the disposal pose") {
    PlanRequest moved = p.request;
    moved.options.disposal["R2"] = makePose(Eigen::Vector3d(0.3, -0.9, 0.4));
    const PlanCheckReport report = checkPlan(moved, p.plan);
    const PlanViolation* v = find(report, "wrong_disposal");
    REQUIRE(v != nullptr);
    CHECK(v->robot == "R2");
  }
}

TEST_CASE("a malformed result is refused with the pointer of each broken field", "[verify]") {
  const Planned p = planned(example("experiment1.json"));
  nlohmann::json broken = p.result;
  broken["sequence"][0]["R2"]["trajectory"]["segments"][0]["kind"] = "fly";
  broken["sequence"][0]["R2"]["trajectory"]["segments"][1]["points"][0]["q"] = {1, 2};
  broken["sequence"][0]["R3"] = nullptr;
  try {
    api::readExecutablePlan(broken, p.request);
    FAIL("accepted");
  } catch (const api::RequestError& error) {
    std::vector<std::string> pointers;
    for (const auto& e : error.errors()) pointers.push_back(e.pointer);
    CHECK(
        std::count(pointers.begin(), pointers.end(), "/sequence/0/R2/trajectory/segments/0/kind"));
    CHECK(std::count(pointers.begin(), pointers.end(),
                     "/sequence/0/R2/trajectory/segments/1/points/0"));
    CHECK(std::count(pointers.begin(), pointers.end(), "/sequence/0/R3"));
  }
}

// The time a URScript program takes: its servo times and waits.
double programSeconds(const std::string& program, int* servos, int* grips, int* releases) {
  double total = 0.0;
  std::istringstream lines(program);
  std::string line;
  const std::regex servo(R"(^  servoj\(\[[^\]]*\], t=([0-9.]+), lookahead_time)"),
      wait(R"(^  sleep\(([0-9.]+)\))");
  std::smatch match;
  while (std::getline(lines, line)) {
    double seconds = -1.0;
    if (std::regex_search(line, match, servo))
      seconds = std::stod(match[1]), ++*servos;
    else if (std::regex_search(line, match, wait))
      seconds = std::stod(match[1]);
    if (seconds >= 0) {
      total += seconds;
      const double cycles = seconds / 0.008;  // whole controller cycles, or the arms drift apart
      CHECK(std::abs(cycles - std::round(cycles)) < 1e-6);
    }
    if (line == "  reachgraph_grip()") ++*grips;
    if (line == "  reachgraph_release()") ++*releases;
  }
  return total;
}

TEST_CASE("URScript programs follow each arm's points and stay in step at every boundary",
          "[urscript]") {
  const Planned p = planned(example("experiment1.json"));
  const double total = p.result["stats"]["sequence_duration_s"].get<double>();
  for (int robot = 0; robot < 2; ++robot) {
    const std::string& name = p.request.cell->robots[robot].name;
    const auto program = api::urscriptProgram(p.result, name);
    REQUIRE(program);
    CHECK(program->find("def reachgraph_" + name + "():") != std::string::npos);
    CHECK(program->rfind("reachgraph_" + name + "()\n") == program->size() - name.size() - 14);
    int servos = 0, grips = 0, releases = 0, actions = 0, removals = 0;
    std::size_t moving_intervals = 0;
    for (const PlanStep& step : p.plan.steps) {
      if (!step.arms[robot]) continue;
      ++actions;
      removals += step.arms[robot]->kind == ActionKind::kRemove;
      std::vector<TrajectoryPoint> all;
      for (const auto& segment : step.arms[robot]->segments)
        all.insert(all.end(), segment.points.begin(), segment.points.end());
      for (std::size_t i = 1; i < all.size(); ++i)
        if (all[i].t > all[i - 1].t && all[i].q != all[i - 1].q) ++moving_intervals;
    }
    // Both programs last the whole sequence, to the 0.1 ms they are written in.
    CHECK(programSeconds(*program, &servos, &grips, &releases) == Approx(total).margin(1e-3));
    CHECK(servos == static_cast<int>(moving_intervals));
    CHECK(grips == actions);
    CHECK(releases == removals);
  }
  CHECK_FALSE(api::urscriptProgram(p.result, "R9"));
}

}  // namespace
}  // namespace reachgraph
