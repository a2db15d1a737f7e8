#include "planning/motion/motion_planner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "planning/motion/min_removal_planner.h"
#include "planning/motion/object_contacts.h"
#include "planning/motion/path_checks.h"
#include "planning/robot/builtin_cells.h"
#include "planning/scene/grasps.h"
#include "tests/support/test_scenes.h"

#include <catch2/catch.hpp>
// The benchmark's clutter generator, for a scene where a regression was found.
#include "bench/bench_scenes.h"

namespace reachgraph {
namespace {

// Far beyond what a query takes, so that a machine 10x slower (the sanitizer
// build) still answers: these tests assert answers, not speed.
constexpr double kTimeLimit = 900;

using testing::fixedBox;
using testing::standingCylinder;

// A fixed box open towards the arms (-x): walls on both sides and at the
// back, a roof, so a side grasp can only come in through the front.
void addEnclosure(std::vector<SceneObject>* objects, double x, double y, double front_x) {
  const double back = x + 0.12;
  const double depth = back - front_x;
  const double centre = 0.5 * (back + front_x);
  // The roof leaves room to lift a 12 cm object by kLiftHeight, no more.
  objects->push_back(fixedBox("wall_left", {centre, y + 0.12, 0.13}, {depth, 0.02, 0.26}));
  objects->push_back(fixedBox("wall_right", {centre, y - 0.12, 0.13}, {depth, 0.02, 0.26}));
  objects->push_back(fixedBox("wall_back", {back + 0.01, y, 0.13}, {0.02, 0.26, 0.26}));
  objects->push_back(fixedBox("roof", {centre, y, 0.27}, {depth + 0.02, 0.26, 0.02}));
}

struct Fixture {
  explicit Fixture(std::vector<SceneObject> scene)
      : objects(std::move(scene)), world(*cell, objects) {}
  MotionRequest request(int robot, const std::string& object_id, std::uint64_t seed = 7) const {
    MotionRequest request;
    request.robot = robot;
    request.start = cell->robots[robot].home;
    for (std::size_t i = 0; i < objects.size(); ++i)
      if (objects[i].id == object_id) request.object = static_cast<int>(i);
    request.grasps = graspsOf(objects[request.object]);
    request.seed = seed;
    return request;
  }
  std::vector<std::string> ids(const ObjectSet& set) const {
    std::vector<std::string> out;
    for (int i : set.elements()) out.push_back(objects[i].id);
    return out;
  }
  std::shared_ptr<const Cell> cell = builtinCell("dual_ur5");
  std::vector<SceneObject> objects;
  CollisionWorld world;
};

// Every returned path is checked densely here, independently of the planner.
void checkPathIsHonest(const Fixture& fixture, const MotionRequest& request,
                       const MotionResult& result) {
  REQUIRE(result.status == MotionStatus::kFound);
  REQUIRE(result.path.complete());
  CHECK((result.path.start() - request.start).norm() < 1e-12);
  // Twice as finely as the planners' own final check.
  const std::optional<ObjectSet> touched =
      recheckMotion(fixture.world, *fixture.cell, request, result, 0.005);
  REQUIRE(touched.has_value());
  CHECK(touched->isSubsetOf(result.obstacles));
  CHECK_FALSE(result.obstacles.contains(request.object));
}

// Both planners, arm R1, grasping `target`: an honest path whose SO is `expected`.
void checkBothPlannersFind(const Fixture& fixture, const std::string& target,
                           const std::vector<std::string>& expected) {
  for (PlannerKind kind : {PlannerKind::kMinRemoval, PlannerKind::kRrtConnect}) {
    auto dut = makeMotionPlanner(kind, *fixture.cell, fixture.world);
    const MotionRequest request = fixture.request(0, target);
    const MotionResult result = dut->plan(request, Termination::after(kTimeLimit));
    INFO(dut->name());
    checkPathIsHonest(fixture, request, result);
    CHECK(fixture.ids(result.obstacles) == expected);
  }
}

TEST_CASE("a target in the open: SO is empty for both planners", "[motion]") {
  const Fixture fixture({standingCylinder("T", 0.55, 0.0)});
  for (PlannerKind kind : {PlannerKind::kMinRemoval, PlannerKind::kRrtConnect}) {
    auto dut = makeMotionPlanner(kind, *fixture.cell, fixture.world);
    for (int robot : {0, 1}) {
      const MotionRequest request = fixture.request(robot, "T");
      const MotionResult result = dut->plan(request, Termination::after(kTimeLimit));
      INFO(dut->name() << " robot " << robot);
      checkPathIsHonest(fixture, request, result);
      CHECK(result.obstacles.empty());
    }
  }
}

TEST_CASE("excluded grasps are never the answer's, and with all excluded, no way", "[motion]") {
  const Fixture fixture({standingCylinder("T", 0.55, 0.0)});
  for (PlannerKind kind : {PlannerKind::kMinRemoval, PlannerKind::kRrtConnect}) {
    auto dut = makeMotionPlanner(kind, *fixture.cell, fixture.world);
    INFO(dut->name());
    MotionRequest request = fixture.request(0, "T");
    const MotionResult first = dut->plan(request, Termination::after(kTimeLimit));
    REQUIRE(first.status == MotionStatus::kFound);
    request.excluded_grasps = {first.grasp};
    const MotionResult second = dut->plan(request, Termination::after(kTimeLimit));
    checkPathIsHonest(fixture, request, second);
    CHECK(second.grasp != first.grasp);
    request.excluded_grasps.clear();
    for (std::size_t g = 0; g < request.grasps.size(); ++g)
      request.excluded_grasps.push_back(static_cast<int>(g));
    CHECK(dut->plan(request, Termination::after(kTimeLimit)).status != MotionStatus::kFound);
  }
}

TEST_CASE("a target behind one removable cylinder inside fixed walls: SO is that cylinder",
          "[motion]") {
  std::vector<SceneObject> scene = {standingCylinder("T", 0.55, 0.10),
                                    standingCylinder("B", 0.45, 0.10)};
  addEnclosure(&scene, 0.55, 0.10, 0.42);
  const Fixture fixture(scene);
  checkBothPlannersFind(fixture, "T", {"B"});
}

TEST_CASE("a corridor of k removable cylinders in front of a walled target: SO is all k",
          "[motion]") {
  // A slot 16 cm wide (the fingers span 13 cm) between tall walls around the
  // target and K1, closed at the back: only near-straight approaches along
  // x fit, and on those the palm sweeps K1, the palm at the pre-grasp
  // touches K2 and the wrist behind it K3, whatever the path to it.
  std::vector<SceneObject> scene = {
      standingCylinder("T", 0.55, 0.10), standingCylinder("K1", 0.45, 0.10),
      standingCylinder("K2", 0.39, 0.10), standingCylinder("K3", 0.33, 0.10)};
  scene.push_back(fixedBox("wall_left", {0.535, 0.19, 0.225}, {0.27, 0.02, 0.45}));
  scene.push_back(fixedBox("wall_right", {0.535, 0.01, 0.225}, {0.27, 0.02, 0.45}));
  scene.push_back(fixedBox("wall_back", {0.68, 0.10, 0.225}, {0.02, 0.20, 0.45}));
  const Fixture fixture(scene);
  checkBothPlannersFind(fixture, "T", {"K1", "K2", "K3"});
}

TEST_CASE("two ways in, through 1 object or through 3: min_removal takes the one", "[motion]") {
  // Walls at the back and on R2's side, too tall to reach over: open at the
  // front, where three cylinders stand across the opening, and on R1's side,
  // where one does. (A roof would also shut the side: the wrist needs the height.)
  std::vector<SceneObject> scene = {
      standingCylinder("T", 0.55, 0.0), standingCylinder("F1", 0.45, -0.065),
      standingCylinder("F2", 0.45, 0.0), standingCylinder("F3", 0.45, 0.065),
      standingCylinder("S", 0.56, 0.10)};
  scene.push_back(fixedBox("wall_right", {0.55, -0.12, 0.225}, {0.26, 0.02, 0.45}));
  scene.push_back(fixedBox("wall_back", {0.68, 0.0, 0.225}, {0.02, 0.26, 0.45}));
  const Fixture fixture(scene);
  MinRemovalPlanner dut(*fixture.cell, fixture.world);
  const MotionRequest request = fixture.request(0, "T");
  const MotionResult result = dut.plan(request, Termination::after(kTimeLimit));
  checkPathIsHonest(fixture, request, result);
  CHECK(fixture.ids(result.obstacles) == std::vector<std::string>{"S"});
  CHECK(result.mode == SearchMode::kExact);
  CHECK(result.optimal);
  const MotionResult baseline =
      makeMotionPlanner(PlannerKind::kRrtConnect, *fixture.cell, fixture.world)
          ->plan(request, Termination::after(kTimeLimit));
  INFO("min_removal " << result.obstacles.size() << ", rrt_connect " << baseline.obstacles.size());
  CHECK(result.obstacles.size() <= baseline.obstacles.size());
}

// One grasp of T (from the arm's side, approach along +x) with two IK
// solutions: the one nearest home approaches over F1-F3, the other (the
// shoulder turned the other way) over S alone.
std::vector<SceneObject> oneGraspTwoWays() {
  SceneObject target = standingCylinder("T", 0.55, 0.35);
  Eigen::Matrix3d R_OG;
  R_OG.col(2) = Eigen::Vector3d::UnitX();  // approach
  R_OG.col(1) = Eigen::Vector3d::UnitZ();  // along the cylinder's axis
  R_OG.col(0) = R_OG.col(1).cross(R_OG.col(2));
  target.grasps = std::vector<Grasp>{
      graspWithPreGrasp(makePose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(R_OG)), 0.10)};
  return {target, standingCylinder("F1", 0.20, 0.20), standingCylinder("F2", 0.30, 0.20),
          standingCylinder("F3", 0.35, 0.27), standingCylinder("S", 0.30, 0.50)};
}

TEST_CASE(
    "two ways to one grasp, through 3 objects or 1: min_removal takes the one, the paper's planner "
    "the three",
    "[motion]") {
  const Fixture fixture(oneGraspTwoWays());
  const MotionRequest request = fixture.request(0, "T");
  MinRemovalPlanner fewest(*fixture.cell, fixture.world);
  const MotionResult best = fewest.plan(request, Termination::after(kTimeLimit));
  checkPathIsHonest(fixture, request, best);
  CHECK(fixture.ids(best.obstacles) == std::vector<std::string>{"S"});
  // rrt_connect plans to one IK solution per grasp, as the paper does: the
  // one nearest the start.
  auto paper = makeMotionPlanner(PlannerKind::kRrtConnect, *fixture.cell, fixture.world);
  const MotionResult baseline = paper->plan(request, Termination::after(kTimeLimit));
  checkPathIsHonest(fixture, request, baseline);
  const std::vector<std::string> swept = fixture.ids(baseline.obstacles);
  for (const char* id : {"F1", "F2", "F3"}) CHECK(std::count(swept.begin(), swept.end(), id) == 1);
}

TEST_CASE("a contact the search steps over, found by the final check, sends the search another way",
          "[motion]") {
  // motion_bench's clutter of 10: R2's direct move to the pre-grasp nearest
  // home grazes C7 between the search's 0.02 rad steps. The dense check
  // used to add C7 and return; now the denser label goes back into the
  // search, which finds the neighbouring grasp's clear way in.
  std::mt19937_64 rng(110);
  const Fixture fixture(bench::randomClutter(10, rng, 0.35, 0.85, 0.35));
  const MotionRequest request = fixture.request(1, "C8", 1);
  MinRemovalPlanner fewest(*fixture.cell, fixture.world);
  const MotionResult result = fewest.plan(request, Termination::after(kTimeLimit));
  checkPathIsHonest(fixture, request, result);
  CHECK(result.obstacles.empty());
  CHECK(result.optimal);
  // Asked again (Algorithm 1 does, after removals), the memo's dense sweep
  // is part of the label at once.
  const MotionResult again = fewest.plan(request, Termination::after(kTimeLimit));
  CHECK(again.obstacles.empty());
  CHECK(again.path == result.path);
}

TEST_CASE("min_removal's answer does not depend on what it was asked before", "[motion]") {
  // One planner keeps every sweep across questions, some of them only begun
  // (swept from the goal's end until the path's set grew). Asked in a row,
  // it must find as few removals as a new planner asked each question alone.
  std::mt19937_64 rng(120);
  const Fixture fixture(bench::randomClutter(20, rng, 0.35, 0.85, 0.35));
  MinRemovalPlanner asked_in_a_row(*fixture.cell, fixture.world);
  int compared = 0;
  for (const char* id : {"C3", "C7", "C11", "C15", "C19"}) {
    for (int robot : {0, 1}) {
      const MotionRequest request = fixture.request(robot, id, 1);
      const MotionResult in_a_row = asked_in_a_row.plan(request, Termination::after(kTimeLimit));
      MinRemovalPlanner alone(*fixture.cell, fixture.world);
      const MotionResult fresh = alone.plan(request, Termination::after(kTimeLimit));
      INFO(id << " for robot " << robot);
      REQUIRE(in_a_row.status == fresh.status);
      if (fresh.status != MotionStatus::kFound) continue;
      checkPathIsHonest(fixture, request, in_a_row);
      CHECK(in_a_row.obstacles.size() == fresh.obstacles.size());
      ++compared;
    }
  }
  CHECK(compared >= 6);
}

TEST_CASE("work prepared ahead leaves min_removal's answers as they were, at fewer checks",
          "[motion]") {
  // Prepared while another arm is asked, a question's grasp goals (IK,
  // validity against fixed geometry and the arm) are in shared memory when
  // it comes: its answer is the one a planner without them gives, and the
  // checks were made ahead. Caches of their own, so that neither planner
  // finds what the other kept.
  std::mt19937_64 rng(120);
  const Fixture fixture(bench::randomClutter(20, rng, 0.35, 0.85, 0.35));
  PlanningCaches plain_caches, prepared_caches;
  MinRemovalPlanner plain(*fixture.cell, fixture.world, {}, plain_caches);
  MinRemovalPlanner prepared(*fixture.cell, fixture.world, {}, prepared_caches);
  const auto never = [] { return false; };
  // Before the arm's first question there is no roadmap to keep anything with.
  CHECK_FALSE(prepared.prepare(fixture.request(0, "C3", 1), never).has_value());
  for (MinRemovalPlanner* planner : {&plain, &prepared})
    REQUIRE(planner->plan(fixture.request(0, "C1", 1), Termination::after(kTimeLimit)).status !=
            MotionStatus::kTimeLimit);
  // Stopped before its first grasp, it makes nothing.
  CHECK(prepared.prepare(fixture.request(0, "C5", 1), [] { return true; }) == 0L);
  // Stopped partway (after a few grasps), what it made is as good as none.
  {
    const MotionRequest request = fixture.request(0, "C9", 1);
    int asked = 0;
    REQUIRE(prepared.prepare(request, [&] { return ++asked > 3; }).has_value());
    const MotionResult with = prepared.plan(request, Termination::after(kTimeLimit));
    const MotionResult without = plain.plan(request, Termination::after(kTimeLimit));
    REQUIRE(with.status == without.status);
    CHECK(with.obstacles == without.obstacles);
    CHECK(with.path == without.path);
  }
  int compared = 0;
  for (const char* id : {"C3", "C7", "C11", "C15", "C19"}) {
    const MotionRequest request = fixture.request(0, id, 1);
    const long ahead = prepared.prepare(request, never).value_or(-1);
    const MotionResult with = prepared.plan(request, Termination::after(kTimeLimit));
    const MotionResult without = plain.plan(request, Termination::after(kTimeLimit));
    INFO(id);
    REQUIRE(with.status == without.status);
    CHECK(with.obstacles == without.obstacles);
    CHECK(with.path == without.path);
    CHECK(with.grasp == without.grasp);
    if (without.stats.goals == 0) continue;
    CHECK(ahead > 0);
    CHECK(with.stats.validity_checks < without.stats.validity_checks);
    ++compared;
  }
  CHECK(compared >= 3);
}

TEST_CASE("questions about one object around ever more walls answer as a new planner would",
          "[motion]") {
  // Asked again with what the last answer passed through forbidden, one
  // planner replays the growth it made for that object and skips searches
  // no terminal can be reached in: the answers are a new planner's.
  std::mt19937_64 rng(120);
  const Fixture fixture(bench::randomClutter(30, rng, 0.35, 0.85, 0.35));
  MinRemovalPlanner asked_in_a_row(*fixture.cell, fixture.world);
  int walled = 0, compared = 0;
  for (const char* id : {"C4", "C9", "C14"}) {
    for (int robot : {0, 1}) {
      ObjectSet forbidden(fixture.world.objectCount());
      for (int question = 0; question < 6; ++question) {
        MotionRequest request = fixture.request(robot, id, 1);
        request.forbidden = &forbidden;
        const MotionResult in_a_row = asked_in_a_row.plan(request, Termination::after(kTimeLimit));
        MinRemovalPlanner alone(*fixture.cell, fixture.world);
        const MotionResult fresh = alone.plan(request, Termination::after(kTimeLimit));
        INFO(id << " for robot " << robot << ", question " << question);
        REQUIRE(in_a_row.status == fresh.status);
        ++compared;
        if (fresh.status != MotionStatus::kFound) {
          ++walled;
          break;
        }
        checkPathIsHonest(fixture, request, in_a_row);
        CHECK(in_a_row.obstacles.size() == fresh.obstacles.size());
        CHECK_FALSE(in_a_row.obstacles.intersects(forbidden));
        if (in_a_row.obstacles.empty()) break;
        forbidden |= in_a_row.obstacles;
      }
    }
  }
  CHECK(compared >= 10);
  CHECK(walled >= 1);
}

TEST_CASE(
    "what a request swept of each object, a later request's planner reads instead of sweeping",
    "[motion]") {
  // Each request has a world and a planner of its own; the roadmap, shared,
  // keeps what its edges touch of each object by the object's shape and pose.
  std::mt19937_64 rng(4242);
  const std::vector<SceneObject> table = bench::randomClutter(20, rng, 0.35, 0.85, 0.35);
  const Fixture first(table);
  MinRemovalPlanner first_planner(*first.cell, first.world);
  const MotionRequest asked = first.request(0, "C5", 3);
  const ObjectContactStats before = objectContactStats();
  const MotionResult cold = first_planner.plan(asked, Termination::after(kTimeLimit));
  REQUIRE(cold.status == MotionStatus::kFound);

  const Fixture again(table);  // the same table sent again
  MinRemovalPlanner again_planner(*again.cell, again.world);
  const MotionResult warm =
      again_planner.plan(again.request(0, "C5", 3), Termination::after(kTimeLimit));
  REQUIRE(warm.status == MotionStatus::kFound);
  CHECK(again.ids(warm.obstacles) == first.ids(cold.obstacles));
  CHECK(warm.path == cold.path);
  CHECK(warm.stats.validity_checks < cold.stats.validity_checks);

  // One object gone that the answer did not need: what is known of the
  // others still holds, and the answer is honest on the new table.
  const std::vector<std::string> so = first.ids(cold.obstacles);
  std::string gone;
  for (const SceneObject& object : table)
    if (object.id != "C5" && std::find(so.begin(), so.end(), object.id) == so.end())
      gone = object.id;
  REQUIRE_FALSE(gone.empty());
  std::vector<SceneObject> fewer;
  for (const SceneObject& object : table)
    if (object.id != gone) fewer.push_back(object);
  const Fixture smaller(fewer);
  MinRemovalPlanner smaller_planner(*smaller.cell, smaller.world);
  const MotionRequest asked_smaller = smaller.request(0, "C5", 3);
  const MotionResult after_removal =
      smaller_planner.plan(asked_smaller, Termination::after(kTimeLimit));
  REQUIRE(after_removal.status == MotionStatus::kFound);
  checkPathIsHonest(smaller, asked_smaller, after_removal);
  CHECK(after_removal.obstacles.size() <= cold.obstacles.size());
  CHECK(after_removal.stats.validity_checks < cold.stats.validity_checks);
  const ObjectContactStats after = objectContactStats();
  CHECK(after.from_cache > before.from_cache);
  CHECK(after.swept > before.swept);
  CHECK(after.objects >= before.objects + 20);
}

TEST_CASE("min_removal's repaired search answers as one started over", "[motion]") {
  // Each round after the first repairs the last one's search; started over
  // every round, the search must find as few removals. (The way may differ:
  // a subset of obstacles prunes a shorter way with more, whichever the
  // search met first.)
  std::mt19937_64 rng(140);
  const Fixture fixture(bench::randomClutter(40, rng, 0.35, 0.85, 0.35));
  MinRemovalPlanner repaired(*fixture.cell, fixture.world);
  MinRemovalOptions over;
  over.repair_search = false;
  MinRemovalPlanner started_over(*fixture.cell, fixture.world, over);
  int rounds_repaired = 0;
  for (const char* id : {"C1", "C5", "C9", "C13", "C17", "C21", "C25", "C29"}) {
    for (int robot : {0, 1}) {
      const MotionRequest request = fixture.request(robot, id, 1);
      const MotionResult a = repaired.plan(request, Termination::after(kTimeLimit));
      const MotionResult b = started_over.plan(request, Termination::after(kTimeLimit));
      INFO(id << " for robot " << robot);
      REQUIRE(a.status == b.status);
      if (a.status != MotionStatus::kFound) continue;
      checkPathIsHonest(fixture, request, a);
      CHECK(a.obstacles.size() == b.obstacles.size());
      CHECK(b.stats.repaired_searches == 0);
      rounds_repaired += a.stats.repaired_searches;
    }
  }
  CHECK(rounds_repaired >= 10);  // the repair was exercised
}

TEST_CASE("min_removal's way in does not graze the target between samples", "[motion]") {
  // Two queries of motion_bench's 80-cylinder scene whose ways in once
  // brushed the target with the hand between the final check's samples,
  // asked in the benchmark's order (its memo as the benchmark leaves it).
  std::mt19937_64 rng(180);
  const Fixture fixture(bench::randomClutter(80, rng, 0.35, 0.85, 0.35));
  MinRemovalPlanner planner(*fixture.cell, fixture.world);
  for (std::size_t o = 0; o < fixture.objects.size(); ++o) {
    const std::string& id = fixture.objects[o].id;
    if (!fixture.objects[o].movable) continue;
    for (int robot : {0, 1}) {
      const MotionRequest request = fixture.request(robot, id, 1);
      const MotionResult result = planner.plan(request, Termination::after(kTimeLimit));
      if ((id != "C17" && id != "C35") || robot != 0) continue;
      INFO(id);
      checkPathIsHonest(fixture, request, result);
    }
    if (id == "C35") break;
  }
}

TEST_CASE("out of reach and walled in: the right status, fast", "[motion]") {
  std::vector<SceneObject> scene = {standingCylinder("far", 2.0, 0.0),
                                    standingCylinder("boxed", 0.55, 0.0)};
  addEnclosure(&scene, 0.55, 0.0, 0.42);
  scene.push_back(fixedBox("door", {0.41, 0.0, 0.11}, {0.02, 0.26, 0.22}));
  const Fixture fixture(scene);
  for (PlannerKind kind : {PlannerKind::kMinRemoval, PlannerKind::kRrtConnect}) {
    auto dut = makeMotionPlanner(kind, *fixture.cell, fixture.world);
    CHECK(dut->plan(fixture.request(0, "far"), Termination::after(kTimeLimit)).status ==
          MotionStatus::kUnreachable);
    const MotionStatus boxed =
        dut->plan(fixture.request(0, "boxed"), Termination::after(kTimeLimit)).status;
    CHECK((boxed == MotionStatus::kUnreachable || boxed == MotionStatus::kBlockedByFixed));
  }
}

TEST_CASE("every approach into a forbidden object: walled at once, the roadmap not grown",
          "[motion]") {
  // B stands in front of the enclosure's only opening: with B forbidden
  // (the task graph's way around a dead end) every goal's approach runs
  // into a wall, and growing the roadmap towards the pre-grasps, round
  // after round, could not change that.
  std::vector<SceneObject> scene = {standingCylinder("T", 0.55, 0.10),
                                    standingCylinder("B", 0.45, 0.10)};
  addEnclosure(&scene, 0.55, 0.10, 0.42);
  const Fixture fixture(scene);
  MinRemovalOptions options;
  MinRemovalPlanner dut(*fixture.cell, fixture.world, options);
  MotionRequest request = fixture.request(0, "T");
  ObjectSet forbidden(fixture.world.objectCount());
  forbidden.insert(1);
  request.forbidden = &forbidden;
  const MotionResult walled = dut.plan(request, Termination::after(kTimeLimit));
  CHECK(walled.status == MotionStatus::kBlockedByFixed);
  CHECK(walled.stats.searches <= options.grow_rounds);  // each round of growth is a search more
  // Without B forbidden, the same planner goes through it.
  request.forbidden = nullptr;
  const MotionResult through = dut.plan(request, Termination::after(kTimeLimit));
  checkPathIsHonest(fixture, request, through);
  CHECK(fixture.ids(through.obstacles) == std::vector<std::string>{"B"});
}

TEST_CASE("a cancelled call returns promptly", "[motion]") {
  const Fixture fixture({standingCylinder("T", 0.55, 0.0)});
  std::atomic<bool> cancel{true};
  for (PlannerKind kind : {PlannerKind::kMinRemoval, PlannerKind::kRrtConnect}) {
    auto dut = makeMotionPlanner(kind, *fixture.cell, fixture.world);
    const MotionResult result =
        dut->plan(fixture.request(1, "T"), Termination::after(kTimeLimit).withCancelFlag(&cancel));
    CHECK(result.status == MotionStatus::kTimeLimit);
  }
}

TEST_CASE("the same seed twice gives identical paths", "[motion]") {
  std::vector<SceneObject> scene = {standingCylinder("T", 0.55, 0.10),
                                    standingCylinder("B", 0.45, 0.10)};
  addEnclosure(&scene, 0.55, 0.10, 0.42);
  const Fixture fixture(scene);
  for (PlannerKind kind : {PlannerKind::kMinRemoval, PlannerKind::kRrtConnect}) {
    const MotionResult first = makeMotionPlanner(kind, *fixture.cell, fixture.world)
                                   ->plan(fixture.request(0, "T", 3), Termination());
    const MotionResult second = makeMotionPlanner(kind, *fixture.cell, fixture.world)
                                    ->plan(fixture.request(0, "T", 3), Termination());
    CHECK(first.path == second.path);
    CHECK(first.grasp == second.grasp);
  }
}

}  // namespace
}  // namespace reachgraph
