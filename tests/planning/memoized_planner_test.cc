#include "planning/motion/memoized_planner.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

// Object 0 is reached through object 1, or else through 2, or not at all:
// each way is a wall the question may forbid.
class WalledPlanner : public MotionPlanner {
 public:
  void checkRequest(const MotionRequest&) const override {}
  MotionResult planChecked(const MotionRequest& request, const Termination&) override {
    ++calls;
    MotionResult result;
    result.obstacles = ObjectSet(8);
    for (int way : {1, 2}) {
      if (request.forbidden && request.forbidden->contains(way)) continue;
      result.status = MotionStatus::kFound;
      result.obstacles.insert(way);
      result.stats.paths = 1;
      return result;
    }
    result.status = MotionStatus::kBlockedByFixed;
    return result;
  }
  std::string name() const override { return "walled"; }
  int calls = 0;
};

ObjectSet setOf(std::initializer_list<int> objects) {
  ObjectSet set(8);
  for (int o : objects) set.insert(o);
  return set;
}

MotionRequest question(const ObjectSet* forbidden) {
  MotionRequest request;
  request.start = Eigen::VectorXd::Zero(6);
  request.object = 0;
  request.forbidden = forbidden;
  return request;
}

TEST_CASE("the memo answers again, and what follows from fewer walls, without asking", "[motion]") {
  WalledPlanner planner;
  MemoizedPlanner memo(planner);
  const Termination forever;
  REQUIRE(memo.plan(question(nullptr), forever).obstacles.contains(1));
  CHECK(planner.calls == 1);

  const MotionResult again = memo.plan(question(nullptr), forever);
  CHECK(again.stats.from_memory);
  CHECK(again.obstacles.contains(1));
  CHECK(planner.calls == 1);

  // Forbidding an object the way does not pass: the same way, still the fewest.
  const ObjectSet off_the_way = setOf({3});
  const MotionResult clear = memo.plan(question(&off_the_way), forever);
  CHECK(clear.stats.from_memory);
  CHECK(clear.obstacles.contains(1));
  CHECK(planner.calls == 1);
  CHECK(memo.inferred() == 1);

  // Forbidding the way itself must be asked.
  const ObjectSet first_way = setOf({1});
  const MotionResult around = memo.plan(question(&first_way), forever);
  CHECK_FALSE(around.stats.from_memory);
  CHECK(around.obstacles.contains(2));
  CHECK(planner.calls == 2);

  // No way with both walls is asked again with more: a planner's bridges
  // are sampled, and more walls sample differently.
  const ObjectSet both = setOf({1, 2});
  CHECK(memo.plan(question(&both), forever).status == MotionStatus::kBlockedByFixed);
  CHECK(planner.calls == 3);
  const ObjectSet more = setOf({1, 2, 5});
  const MotionResult walled = memo.plan(question(&more), forever);
  CHECK(walled.status == MotionStatus::kBlockedByFixed);
  CHECK_FALSE(walled.stats.from_memory);
  CHECK(planner.calls == 4);

  // Forbidding the second way: the first still holds.
  const ObjectSet second_way = setOf({2});
  CHECK(memo.plan(question(&second_way), forever).obstacles.contains(1));
  CHECK(planner.calls == 4);

  // Another set of excluded grasps is another question.
  MotionRequest other = question(nullptr);
  other.excluded_grasps = {0};
  CHECK_FALSE(memo.plan(other, forever).stats.from_memory);
  CHECK(planner.calls == 5);
  CHECK(memo.hits() == 3);
  CHECK(memo.inferred() == 2);
}

}  // namespace
}  // namespace reachgraph
