#include "planning/collision/collision_world.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "planning/robot/builtin_cells.h"
#include "tests/support/test_scenes.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

// A point on the centre line of the forearm tube of `robot` at configuration q.
Eigen::Vector3d forearmMidpoint(const RobotModel& robot, const Eigen::VectorXd& q) {
  std::vector<Pose> X_BF;
  robot.chain.framePoses(q, &X_BF);
  return robot.X_WB * X_BF[3] * Eigen::Vector3d(0, 0, 0.2);
}

SceneObject cylinderAt(const std::string& id, const Eigen::Vector3d& centre, double radius = 0.01,
                       double height = 0.05, bool movable = true) {
  SceneObject object;
  object.id = id;
  object.shape = Cylinder{radius, height};
  object.X_WO = makePose(centre);
  object.movable = movable;
  return object;
}

TEST_CASE("home and zero are free for both built-in arms") {
  const auto cell = builtinCell("dual_ur5");
  const CollisionWorld dut(*cell, {});
  for (int r = 0; r < 2; ++r) {
    RobotCheckOptions options;
    options.collect_fixed = true;
    const RobotContacts home = dut.checkRobot(r, cell->robots[r].home, options);
    CHECK_FALSE(home.fixed);
    CHECK_FALSE(home.self);
    CHECK_FALSE(dut.checkRobot(r, Eigen::VectorXd::Zero(6)).self);
  }
  CHECK_FALSE(dut.robotsCollide(cell->robots[0].home, cell->robots[1].home));
}

TEST_CASE("a cylinder through a link is touched, one 10 cm away is not") {
  const auto cell = builtinCell("dual_ur5");
  const RobotModel& r1 = cell->robots[0];
  const Eigen::Vector3d through = forearmMidpoint(r1, r1.home);
  // The forearm is horizontal at home: step sideways, horizontally, off its axis.
  std::vector<Pose> X_BF;
  r1.chain.framePoses(r1.home, &X_BF);
  const Eigen::Vector3d axis = (r1.X_WB * X_BF[3]).linear().col(2);
  const Eigen::Vector3d sideways = axis.cross(Eigen::Vector3d::UnitZ()).normalized();
  // 10 cm of clearance from the tube's surface (radius 4 cm) to the probe's (1 cm).
  const Eigen::Vector3d away = through + (0.10 + 0.04 + 0.01) * sideways;
  const CollisionWorld dut(*cell, {cylinderAt("through", through), cylinderAt("away", away)});
  const RobotContacts contacts = dut.checkRobot(0, r1.home);
  CHECK(contacts.valid());
  CHECK(contacts.removable.elements() == std::vector<int>{0});
  // The other arm touches neither.
  CHECK(dut.checkRobot(1, cell->robots[1].home).removable.empty());
}

TEST_CASE("an object put down at its place counts as fixed there, its hand may leave it") {
  const auto cell = builtinCell("dual_ur5");
  const RobotModel& r1 = cell->robots[0];
  const Eigen::Vector3d at_forearm = forearmMidpoint(r1, r1.home);
  // "part" stands on the table; put down, it stands at the forearm.
  const CollisionWorld dut(*cell, {cylinderAt("part", {0.5, 0.0, 0.025})});
  ObjectSet gone(1);  // it left the table
  RobotCheckOptions options;
  options.present = &gone;
  CHECK(dut.checkRobot(0, r1.home, options).valid());
  const std::vector<PlacedObject> placed = {{0, makePose(at_forearm), false}};
  options.placed = &placed;
  CHECK(dut.checkRobot(0, r1.home, options).fixed);
  options.collect_fixed = true;
  const RobotContacts named = dut.checkRobot(0, r1.home, options);
  CHECK(named.placed_hits == std::vector<int>{0});
  CHECK(named.fixed_hits.empty());
  // The forearm is no hand: leaving it is no excuse.
  const std::vector<PlacedObject> leaving = {{0, makePose(at_forearm), true}};
  options.placed = &leaving;
  CHECK(dut.checkRobot(0, r1.home, options).fixed);
  // Where it may be put down: resting on the table, not in it, not on another object.
  CHECK(dut.objectFitsAt(0, makePose({0.6, 0.2, 0.025}), {}));
  CHECK_FALSE(dut.objectFitsAt(0, makePose({0.6, 0.2, 0.0}), {}));
  CHECK(dut.objectFitsAt(0, makePose({0.5, 0.0, 0.025}), {}));  // where it stands itself
  CHECK_FALSE(
      dut.objectFitsAt(0, makePose({0.6, 0.2, 0.025}), {{0, makePose({0.6, 0.21, 0.025})}}));
}

TEST_CASE("the touched set holds every removable object, not the first one found") {
  const auto cell = builtinCell("dual_ur5");
  const RobotModel& r1 = cell->robots[0];
  std::vector<Pose> X_BF;
  r1.chain.framePoses(r1.home, &X_BF);
  const Eigen::Vector3d upper_arm = r1.X_WB * X_BF[2] * Eigen::Vector3d(0, 0, 0.2);
  const Eigen::Vector3d wrist = r1.X_WB * X_BF[5] * Eigen::Vector3d(0, 0, 0);
  std::vector<SceneObject> objects = {
      cylinderAt("O1", upper_arm), cylinderAt("O2", forearmMidpoint(r1, r1.home)),
      cylinderAt("O3", wrist), cylinderAt("O4", Eigen::Vector3d(0.9, 0.0, 0.05))};
  const CollisionWorld dut(*cell, objects);
  CHECK(dut.checkRobot(0, r1.home).removable.elements() == std::vector<int>{0, 1, 2});

  SECTION("objects no longer present are not touched") {
    ObjectSet present(4);
    present.insert(1);
    present.insert(3);
    RobotCheckOptions options;
    options.present = &present;
    CHECK(dut.checkRobot(0, r1.home, options).removable.elements() == std::vector<int>{1});
  }
  SECTION("the object being grasped is reported apart") {
    RobotCheckOptions options;
    options.grasp_object = 1;
    const RobotContacts contacts = dut.checkRobot(0, r1.home, options);
    CHECK(contacts.removable.elements() == std::vector<int>{0, 2});
    CHECK(contacts.grasp_object_by_arm);
    CHECK_FALSE(contacts.grasp_object_by_hand);
  }
  SECTION("a check asked only whether anything is touched stops at one of them") {
    RobotCheckOptions options;
    options.first_removable_ends = true;
    const RobotContacts contacts = dut.checkRobot(0, r1.home, options);
    REQUIRE(contacts.removable.elements().size() == 1);
    CHECK(contacts.removable.elements()[0] <= 2);
    ObjectSet by_either = contacts.removable_by_hand;
    by_either |= contacts.removable_by_arm;
    CHECK(by_either == contacts.removable);
    CHECK(contacts.valid());
  }
}

TEST_CASE("fixed objects make a configuration invalid and are named") {
  const auto cell = builtinCell("dual_ur5");
  const RobotModel& r1 = cell->robots[0];
  const CollisionWorld dut(*cell,
                           {cylinderAt("post", forearmMidpoint(r1, r1.home), 0.01, 0.05, false)});
  RobotCheckOptions options;
  options.collect_fixed = true;
  const RobotContacts contacts = dut.checkRobot(0, r1.home, options);
  CHECK(contacts.fixed);
  CHECK_FALSE(contacts.valid());
  REQUIRE(contacts.fixed_hits.size() == 1);
  CHECK(dut.fixedId(contacts.fixed_hits[0]) == "post");
  // The arm straight down through the table.
  Eigen::VectorXd down = Eigen::VectorXd::Zero(6);
  down[0] = 0.0;
  down[1] = 1.2;
  CHECK(dut.checkRobot(0, down).fixed);
}

TEST_CASE(
    "with the other arms parked, reaching into the other arm's home is a fixed contact that names "
    "it") {
  const auto cell = builtinCell("dual_ur5");
  const CollisionWorld plain(*cell, {});
  CollisionWorldOptions options;
  options.park_other_robots = true;
  const CollisionWorld parked(*cell, {}, options);
  CHECK(parked.parksOtherRobots());
  CHECK_FALSE(plain.parksOtherRobots());
  // R1 turned towards R2 until its arm meets R2 standing at home.
  Eigen::VectorXd q = cell->robots[0].home;
  while (q[0] > -2.0 && !plain.robotsCollide(q, cell->robots[1].home)) q[0] -= 0.05;
  REQUIRE(plain.robotsCollide(q, cell->robots[1].home));
  REQUIRE_FALSE(plain.checkRobot(0, q).fixed);
  RobotCheckOptions collect;
  collect.collect_fixed = true;
  const RobotContacts contacts = parked.checkRobot(0, q, collect);
  CHECK(contacts.fixed);
  REQUIRE(contacts.fixed_hits.size() == 1);
  CHECK(parked.fixedId(contacts.fixed_hits[0]) == "R2 at home");
  // Home itself stays free for both.
  CHECK(parked.checkRobot(0, cell->robots[0].home).valid());
  CHECK(parked.checkRobot(1, cell->robots[1].home).valid());
}

TEST_CASE("self-collision: the forearm folded onto the shoulder") {
  const auto cell = builtinCell("dual_ur5");
  const CollisionWorld dut(*cell, {});
  Eigen::VectorXd folded = cell->robots[0].home;
  folded[2] = M_PI;  // elbow fully folded
  RobotCheckOptions options;
  options.collect_fixed = true;  // else a fixed contact ends the check before self
  CHECK(dut.checkRobot(0, folded, options).self);
}

TEST_CASE("a held object collides with what the hand alone clears") {
  const auto cell = builtinCell("dual_ur5");
  const RobotModel& r1 = cell->robots[0];
  SceneObject long_bar = cylinderAt("bar", Eigen::Vector3d(2, 2, 2), 0.02, 2.0);
  const CollisionWorld dut(*cell, {long_bar});
  HeldObject held{
      0, Pose::Identity()};  // a 2 m bar through the TCP, along the tip's z: reaches the table
  RobotCheckOptions options;
  options.held = held;
  CHECK_FALSE(dut.checkRobot(0, r1.home).fixed);
  CHECK(dut.checkRobot(0, r1.home, options).fixed);
}

TEST_CASE("the two arms against each other") {
  const auto cell = builtinCell("dual_ur5");
  const CollisionWorld dut(*cell, {});
  // R1 stretched out horizontally across to R2's side passes through R2's shoulder.
  Eigen::VectorXd across = Eigen::VectorXd::Zero(6);
  across[0] = -M_PI / 2;
  CHECK(dut.robotsCollide(across, cell->robots[1].home));
  CHECK_FALSE(dut.robotsCollide(cell->robots[0].home, cell->robots[1].home));
}

}  // namespace
}  // namespace reachgraph

namespace reachgraph {
namespace {

// Whether any sample of qa -> qb, `step` rad apart at most, has the arm touch object 0.
bool sampledTouch(const CollisionWorld& world, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                  double step) {
  RobotCheckOptions target_only;
  target_only.grasp_object = 0;
  target_only.check_fixed = false;
  target_only.check_self = false;
  target_only.list_removable = false;
  const int steps =
      std::max(1, static_cast<int>(std::ceil((qb - qa).cwiseAbs().maxCoeff() / step)));
  for (int i = 0; i <= steps; ++i) {
    const RobotContacts contacts =
        world.checkRobot(0, qa + (qb - qa) * (double(i) / steps), target_only);
    if (contacts.grasp_object_by_arm || contacts.grasp_object_by_hand) return true;
  }
  return false;
}

TEST_CASE("a segment is proven clear of an object, or not, whatever sampling misses") {
  // A pin-thin cylinder where the forearm passes at home, and short random
  // segments around home: some go through it, most miss it. Never proven
  // clear where fine sampling finds a touch; proven clear where it does not,
  // mostly (the proof may be cautious, never wrong).
  const auto cell = builtinCell("dual_ur5");
  const RobotModel& arm = cell->robots[0];
  const CollisionWorld world(
      *cell,
      {cylinderAt("T", forearmMidpoint(arm, arm.home) + Eigen::Vector3d(0, 0, 0.08), 0.003, 0.01)});
  std::mt19937 rng(3);
  std::normal_distribution<double> around(0.0, 0.15);
  int touching = 0, clear = 0, proven = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::VectorXd middle = arm.home, direction(6);
    for (int i = 0; i < 6; ++i) middle[i] += around(rng), direction[i] = around(rng);
    const Eigen::VectorXd qa = middle - direction, qb = middle + direction;
    const bool fine = sampledTouch(world, qa, qb, 0.0005);
    const bool clear_proven = world.segmentClearOf(0, qa, qb, 0);
    INFO("trial " << trial);
    if (fine) CHECK_FALSE(clear_proven);
    touching += fine ? 1 : 0;
    clear += fine ? 0 : 1;
    proven += clear_proven ? 1 : 0;
  }
  CHECK(touching > 20);
  CHECK(proven >= 0.9 * clear);
  CHECK(world.segmentClearOf(0, arm.home, arm.home,
                             5));  // not an object of the scene: nothing to keep clear of
  CHECK_THROWS_AS(world.segmentClearOf(7, arm.home, arm.home, 0),
                  std::out_of_range);  // no such robot
  CHECK_THROWS_AS(world.segmentClearOf(0, Eigen::VectorXd::Zero(3), arm.home, 0),
                  std::invalid_argument);
}

TEST_CASE("a graze that samples 0.01 rad apart step over is no proof of clearance") {
  // The arm swings by the shoulder past a pin moved out until the swing only
  // just touches it: the touch lasts less than a 0.01 rad step. (The
  // fine step shares no samples with the coarse one but the ends.)
  constexpr double kFine = 0.00031;
  const auto cell = builtinCell("dual_ur5");
  const RobotModel& arm = cell->robots[0];
  Eigen::VectorXd qa = arm.home, qb = arm.home;
  qa[0] -= 0.3;
  qb[0] += 0.3;
  // Outward from the shoulder's axis, level with the forearm: the swing
  // sweeps an arc whose outer edge a pin there meets for ever shorter.
  const Eigen::Vector3d middle = forearmMidpoint(arm, arm.home);
  Eigen::Vector3d outward = middle - arm.X_WB.translation();
  outward.z() = 0.0;
  outward.normalize();
  auto worldWithPinAt = [&](double raised) {
    return CollisionWorld(*cell, {cylinderAt("T", middle + raised * outward, 0.003, 0.01)});
  };
  double touches = 0.0, misses = 1.0;
  REQUIRE(sampledTouch(worldWithPinAt(touches), qa, qb, kFine));
  REQUIRE_FALSE(sampledTouch(worldWithPinAt(misses), qa, qb, kFine));
  while (misses - touches > 1e-6) {
    const double mid = 0.5 * (touches + misses);
    (sampledTouch(worldWithPinAt(mid), qa, qb, kFine) ? touches : misses) = mid;
  }
  const CollisionWorld grazed = worldWithPinAt(touches);
  REQUIRE(sampledTouch(grazed, qa, qb, kFine));
  CHECK_FALSE(
      sampledTouch(grazed, qa, qb, 0.01));  // what a sweep at the planners' dense step would say
  CHECK_FALSE(grazed.segmentClearOf(0, qa, qb, 0));
  CHECK(worldWithPinAt(touches + 0.01)
            .segmentClearOf(0, qa, qb, 0));  // a centimetre out, proven clear
}

}  // namespace
}  // namespace reachgraph
