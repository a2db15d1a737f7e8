#include "planning/motion/free_motion_memo.h"

#include <atomic>

#include "planning/robot/builtin_cells.h"
#include "tests/support/test_scenes.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

using testing::standingCylinder;

// R1 from home, its base joint turned, with a cylinder on the table.
struct Scene {
  std::shared_ptr<const Cell> cell = builtinCell("dual_ur5");
  std::vector<SceneObject> objects = {standingCylinder("C", 0.45, 0.0)};
  CollisionWorld world{*cell, objects};

  FreeMotionRequest request() const {
    FreeMotionRequest request;
    request.robot = 0;
    request.start = cell->robots[0].home;
    Eigen::VectorXd goal = request.start;
    goal[0] += 0.6;
    request.goals = {goal};
    request.seed = 5;
    return request;
  }
};

TEST_CASE("a free motion asked again is the first answer, at no check", "[motion]") {
  const Scene scene;
  FreeMotionMemo memo;
  const FreeMotionRequest request = scene.request();
  long checks = 0;
  const auto first = memo.plan(scene.world, scene.cell->robots[0], request, Termination(), &checks);
  REQUIRE(first.has_value());
  const long spent = checks;
  CHECK(spent > 0);
  const auto again = memo.plan(scene.world, scene.cell->robots[0], request, Termination(), &checks);
  REQUIRE(again.has_value());
  CHECK(checks == spent);
  CHECK(memo.hits() == 1);
  CHECK(again->goal == first->goal);
  REQUIRE(again->path.size() == first->path.size());
  for (std::size_t i = 0; i < first->path.size(); ++i) CHECK(again->path[i] == first->path[i]);
  // And it is what planFreeMotion answers.
  long direct_checks = 0;
  const auto direct =
      planFreeMotion(scene.world, scene.cell->robots[0], request, Termination(), &direct_checks);
  REQUIRE(direct.has_value());
  CHECK(direct->path.size() == first->path.size());
  CHECK(direct_checks == spent);
}

TEST_CASE("a free motion memo tells questions apart by every field", "[motion]") {
  const Scene scene;
  FreeMotionMemo memo;
  long checks = 0;
  const RobotModel& model = scene.cell->robots[0];
  FreeMotionRequest request = scene.request();
  memo.plan(scene.world, model, request, Termination(), &checks);

  ObjectSet none(scene.world.objectCount());
  FreeMotionRequest cleared = request;
  cleared.present = &none;  // the cylinder gone
  memo.plan(scene.world, model, cleared, Termination(), &checks);

  FreeMotionRequest reseeded = request;
  reseeded.seed = 6;
  memo.plan(scene.world, model, reseeded, Termination(), &checks);

  FreeMotionRequest holding = request;
  holding.held = HeldObject{0, Pose::Identity()};
  memo.plan(scene.world, model, holding, Termination(), &checks);

  FreeMotionRequest straight_only = request;
  straight_only.search_checks = 0;
  memo.plan(scene.world, model, straight_only, Termination(), &checks);

  CHECK(memo.hits() == 0);
  CHECK(memo.size() == 5);
}

TEST_CASE("an answer cut short by its termination is not kept", "[motion]") {
  const Scene scene;
  FreeMotionMemo memo;
  long checks = 0;
  std::atomic<bool> cancel{true};
  const Termination stopped = Termination().withCancelFlag(&cancel);
  const FreeMotionRequest request = scene.request();
  CHECK_FALSE(memo.plan(scene.world, scene.cell->robots[0], request, stopped, &checks).has_value());
  CHECK(memo.size() == 0);
  const auto planned =
      memo.plan(scene.world, scene.cell->robots[0], request, Termination(), &checks);
  CHECK(planned.has_value());
  CHECK(memo.hits() == 0);
}

}  // namespace
}  // namespace reachgraph
