#include "planning/motion/detail/contact_memo.h"

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/motion/path_checks.h"
#include "planning/motion/roadmap.h"
#include "planning/robot/builtin_cells.h"
#include "tests/planning/probe_scene.h"

#include <Eigen/Core>
#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

using detail::Contact;
using detail::ContactMemo;

using testing::setOf;
using Scene = testing::ProbeScene;

// The arm straight down through the table: fixed geometry.
Eigen::VectorXd intoTable() {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[1] = 1.2;
  return q;
}

void checkSame(const Contact& contact, const SegmentCheck& swept) {
  CHECK(contact.valid == swept.valid);
  if (!swept.valid) return;
  CHECK(contact.by_hand == swept.by_hand);
  CHECK(contact.by_arm == swept.by_arm);
}

TEST_CASE("a memoised contact is what the collision world says of a configuration or a segment",
          "[contact_memo]") {
  const Scene scene;
  scene.requireContacts();
  ContactMemo memo(scene.world, 0, *scene.roadmap);
  ContactMemo proven(scene.world, 0, *scene.roadmap);
  for (const Eigen::VectorXd& q :
       {scene.at(0.0), scene.at(1.2), scene.at(0.6), scene.at(-0.6), scene.at(0.3), intoTable()}) {
    const RobotContacts contacts = scene.world.checkRobot(0, q);
    const Contact& memoised = memo.configuration(q);
    CHECK(memoised.valid == contacts.valid());
    if (!contacts.valid()) continue;
    CHECK(memoised.by_hand == contacts.removable_by_hand);
    CHECK(memoised.by_arm == contacts.removable_by_arm);
    // Known clear of fixed geometry, only the removable objects are asked.
    const Contact& removable = proven.configuration(q, /*proven_valid=*/true);
    CHECK(removable.by_hand == contacts.removable_by_hand);
    CHECK(removable.by_arm == contacts.removable_by_arm);
  }
  const std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> segments = {
      {scene.at(-0.3), scene.at(0.3)},   // over A
      {scene.at(0.0), scene.at(1.2)},    // A, C, B
      {scene.at(-0.3), scene.at(-0.6)},  // into T with the hand
      {scene.at(0.3), intoTable()}};
  for (const auto& [a, b] : segments) {
    checkSame(memo.segment(a, b, kMotionResolution), scene.sweep(a, b));
    // Dense: the search's samples and those halfway between them.
    SegmentCheck both = scene.sweep(a, b);
    if (both.valid) {
      const SegmentCheck between =
          checkSegmentMidpoints(scene.world, 0, a, b, RobotCheckOptions{},
                                GraspObjectRule::kUntouchable, kMotionResolution);
      both.valid = between.valid;
      both.by_hand |= between.by_hand;
      both.by_arm |= between.by_arm;
    }
    checkSame(memo.segment(a, b, kDenseResolution), both);
  }
  CHECK(memo.segment(scene.at(0.0), scene.at(1.2), kMotionResolution).by_arm ==
        setOf({Scene::kA, Scene::kB, Scene::kC}));
}

TEST_CASE("a segment swept once is known both ways and asking again costs no check",
          "[contact_memo]") {
  const Scene scene;
  scene.requireContacts();
  ContactMemo memo(scene.world, 0, *scene.roadmap);
  const Eigen::VectorXd a = scene.at(0.3), b = scene.at(1.2);
  const int steps = segmentSteps(a, b, kMotionResolution);
  CHECK(memo.knownSegment(a, b, kMotionResolution) == nullptr);
  const Contact& swept = memo.segment(a, b, kMotionResolution);
  CHECK(memo.checks() == steps + 1);  // each sample once, both ends included
  CHECK(memo.knownSegment(a, b, kMotionResolution) == &swept);
  CHECK(memo.knownSegment(b, a, kMotionResolution) == &swept);
  CHECK(memo.knownSegment(a, b, kDenseResolution) == nullptr);
  CHECK(&memo.segment(b, a, kMotionResolution) == &swept);
  CHECK(memo.sweepFromEnd(b, a, nullptr, nullptr, [](const Contact&) { return false; }));
  CHECK(memo.checks() == steps + 1);
  // The dense sweep adds only the midpoints of the search's samples.
  const Contact& dense = memo.segment(b, a, kDenseResolution);
  CHECK(memo.checks() == 2 * steps + 1);
  CHECK(memo.knownSegment(a, b, kDenseResolution) == &dense);
  CHECK(swept.by_arm.isSubsetOf(dense.by_arm));
  // Given its ends' contacts, a sweep checks only the samples between them.
  const Eigen::VectorXd c = scene.at(-0.3);
  const Contact& at_c = memo.configuration(c);
  const Contact& at_a = memo.configuration(a);
  const long before = memo.checks();
  memo.segment(c, a, kMotionResolution, &at_c, &at_a);
  CHECK(memo.checks() - before == segmentSteps(c, a, kMotionResolution) - 1);
}

TEST_CASE("a roadmap edge's sweep is recorded on the roadmap as free or blocked",
          "[contact_memo]") {
  const Scene scene;
  const Roadmap& roadmap = *scene.roadmap;
  ContactMemo memo(scene.world, 0, roadmap);
  for (int v = 0; v < 3; ++v) {
    const RobotContacts contacts = scene.world.checkRobot(0, roadmap.vertex(v));
    CHECK(memo.roadmapVertex(v).by_arm == contacts.removable_by_arm);
    CHECK(memo.roadmapVertex(v).by_hand == contacts.removable_by_hand);
  }
  bool free_seen = false, blocked_seen = false;
  for (int v = 0; v < roadmap.vertexCount() && !(free_seen && blocked_seen); ++v) {
    for (const RoadmapEdge& edge : roadmap.edges(v)) {
      if (edge.to < v) continue;  // each edge once
      const Eigen::VectorXd& a = roadmap.vertex(v);
      const Eigen::VectorXd& b = roadmap.vertex(edge.to);
      CHECK(roadmap.edgeState(edge.id) == Roadmap::EdgeState::kUnknown);
      CHECK(memo.knownRoadmapEdge(edge.id) == nullptr);
      const Contact& contact = memo.roadmapEdge(edge.id, v, edge.to);
      checkSame(contact, scene.sweep(a, b));
      CHECK(roadmap.edgeState(edge.id) ==
            (contact.valid ? Roadmap::EdgeState::kFree : Roadmap::EdgeState::kBlocked));
      CHECK(memo.knownRoadmapEdge(edge.id) == &contact);
      CHECK(memo.knownSegment(b, a, kMotionResolution) != nullptr);  // a segment as well
      const long checks = memo.checks();
      CHECK(&memo.roadmapEdge(edge.id, v, edge.to) == &contact);
      CHECK(memo.checks() == checks);
      (contact.valid ? free_seen : blocked_seen) = true;
    }
  }
  CHECK(free_seen);
  CHECK(blocked_seen);
}

TEST_CASE("a partial sweep resumes where it stopped and ends as a whole sweep does",
          "[contact_memo]") {
  const Scene scene;
  scene.requireContacts();
  ContactMemo memo(scene.world, 0, *scene.roadmap);
  const Eigen::VectorXd a = scene.at(0.3), b = scene.at(1.2);
  const int steps = segmentSteps(a, b, kMotionResolution);
  // Sample i from b's end, as the world sees it.
  auto sample = [&](int i) {
    return scene.world.checkRobot(0, segmentSample(a, b, steps - i, steps));
  };
  int seen = 0;
  CHECK_FALSE(
      memo.sweepFromEnd(a, b, nullptr, nullptr, [&](const Contact&) { return ++seen == 5; }));
  CHECK(memo.checks() == 5);
  CHECK(memo.knownSegment(a, b, kMotionResolution) == nullptr);
  ObjectSet first_five = setOf({});
  for (int i = 0; i < 5; ++i) first_five |= sample(i).removable_by_arm;
  const Contact* partial = memo.partialSegment(b, a);  // either way
  REQUIRE(partial != nullptr);
  CHECK(partial->by_arm == first_five);
  CHECK(partial->by_arm == setOf({Scene::kB}));
  // On to the first sample that touches C, which the world finds too.
  int first_c = 5;
  while (!sample(first_c).removable_by_arm.contains(Scene::kC)) ++first_c;
  CHECK_FALSE(memo.sweepFromEnd(a, b, nullptr, nullptr,
                                [](const Contact& at) { return at.by_arm.contains(Scene::kC); }));
  CHECK(memo.checks() == first_c + 1);
  REQUIRE(memo.partialSegment(a, b) != nullptr);
  CHECK(memo.partialSegment(a, b)->by_arm == setOf({Scene::kB, Scene::kC}));
  // The rest, asked the other way round: each sample was checked once.
  CHECK(memo.sweepFromEnd(b, a, nullptr, nullptr, [](const Contact&) { return false; }));
  CHECK(memo.checks() == steps + 1);
  CHECK(memo.partialSegment(a, b) == nullptr);
  const Contact* whole = memo.knownSegment(a, b, kMotionResolution);
  REQUIRE(whole != nullptr);
  checkSame(*whole, scene.sweep(a, b));
  CHECK(whole->by_arm == setOf({Scene::kB, Scene::kC}));
}

TEST_CASE("a second memo on the same roadmap and table takes the first one's sweeps from it",
          "[contact_memo]") {
  const Scene scene;
  scene.requireContacts();
  const Roadmap& roadmap = *scene.roadmap;
  const Eigen::VectorXd a = scene.at(0.3), b = scene.at(1.2), grasp = scene.at(-0.6);
  int free_edge = -1, from = 0, to = 0;
  for (int v = 0; v < roadmap.vertexCount() && free_edge < 0; ++v)
    for (const RoadmapEdge& edge : roadmap.edges(v))
      if (free_edge < 0 && scene.sweep(roadmap.vertex(v), roadmap.vertex(edge.to)).valid)
        free_edge = edge.id, from = v, to = edge.to;
  REQUIRE(free_edge >= 0);
  const std::vector<Eigen::VectorXd> lift = {grasp, scene.at(-0.3)};
  const std::vector<Eigen::VectorXd> no_lift = {grasp, scene.at(-0.7)};
  int lift_checks = 0;
  auto liftTouches = [&] {
    ++lift_checks;
    return std::optional<ObjectSet>(setOf({Scene::kA}));
  };
  auto liftFails = [&] {
    ++lift_checks;
    return std::optional<ObjectSet>();
  };
  auto ask = [&](ContactMemo& memo) {
    std::vector<Contact> answers = {
        memo.segment(a, b, kMotionResolution), memo.segment(a, b, kDenseResolution),
        memo.configuration(grasp, /*proven_valid=*/true), memo.roadmapVertex(from),
        memo.roadmapEdge(free_edge, from, to)};
    CHECK(memo.lift(lift, Scene::kT, kMotionResolution, liftTouches) == setOf({Scene::kA}));
    CHECK_FALSE(memo.lift(no_lift, Scene::kT, kMotionResolution, liftFails).has_value());
    return answers;
  };
  ContactMemo first(scene.world, 0, roadmap);
  const std::vector<Contact> swept = ask(first);
  CHECK(first.checks() > 0);
  CHECK(lift_checks == 2);
  first.configuration(scene.at(0.9));
  ContactMemo second(scene.world, 0, roadmap);
  const std::vector<Contact> kept = ask(second);
  CHECK(second.checks() == 0);
  CHECK(lift_checks == 2);  // neither lift checked again
  REQUIRE(kept.size() == swept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    INFO("answer " << i);
    CHECK(kept[i].valid == swept[i].valid);
    CHECK(kept[i].by_hand == swept[i].by_hand);
    CHECK(kept[i].by_arm == swept[i].by_arm);
  }
  // A configuration not proven valid is one check again: never kept on the roadmap.
  second.configuration(scene.at(0.9));
  CHECK(second.checks() == 1);

  // Another table, B moved off the segment: B's part was never swept there.
  Scene moved(1.8);
  moved.roadmap = scene.roadmap;
  ContactMemo third(moved.world, 0, roadmap);
  const Contact& elsewhere = third.segment(a, b, kMotionResolution);
  CHECK(third.checks() == segmentSteps(a, b, kMotionResolution) + 1);
  checkSame(elsewhere, moved.sweep(a, b));
  CHECK(elsewhere.by_arm == setOf({Scene::kC}));
}

TEST_CASE("a goal configuration prepared ahead is answered as a check would, without one",
          "[contact_memo]") {
  // Work ahead gives a configuration's contacts to the roadmap's tables
  // while the arm's own question may be running; the question's memo then
  // assembles them. Each configuration touches a different part of the
  // table: A by the arm, C and B, nothing.
  const Scene scene;
  scene.requireContacts();
  const ContactMemo ahead(scene.world, 0, *scene.roadmap);
  ContactMemo asking(scene.world, 0, *scene.roadmap);
  for (const Eigen::VectorXd& q : {scene.at(0.0), scene.at(1.2), scene.at(0.6), scene.at(0.3)}) {
    const RobotContacts contacts = scene.world.checkRobot(0, q);
    REQUIRE(contacts.valid());
    CHECK(ahead.prepareConfiguration(q) == 1);
    CHECK(ahead.prepareConfiguration(q) == 0);  // kept: nothing left to do
    const long before = asking.checks();
    const Contact& answer = asking.configuration(q, /*proven_valid=*/true);
    CHECK(asking.checks() == before);
    CHECK(answer.valid);
    CHECK(answer.by_hand == contacts.removable_by_hand);
    CHECK(answer.by_arm == contacts.removable_by_arm);
  }
  // The checks made ahead are the caller's to count (work ahead's), not
  // the memo's, whose count is its own questions'.
  CHECK(ahead.checks() == 0);
}

}  // namespace
}  // namespace reachgraph
