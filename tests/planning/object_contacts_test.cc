#include "planning/motion/object_contacts.h"

#include "tests/support/test_scenes.h"

#include <Eigen/Core>
#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

Eigen::VectorXd joints(double first) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[0] = first;
  return q;
}

TEST_CASE("segment names are the same either way, and apart for midpoints and lifts", "[motion]") {
  ObjectContactCache dut(/*vertices=*/10, /*edges=*/20, /*max_objects=*/8);
  const std::uint64_t epoch = dut.epoch();
  const int ab = dut.segment(epoch, joints(0.1), joints(0.2));
  CHECK(ab == 30);  // after the edges and the vertices
  CHECK(dut.segment(epoch, joints(0.2), joints(0.1)) == ab);
  CHECK(dut.namedSegment(epoch, joints(0.1), joints(0.2)) == ab);
  CHECK(dut.namedSegment(epoch, joints(0.1), joints(0.3)) == -1);  // never named: stays unnamed
  CHECK(dut.segment(epoch, joints(0.1), joints(0.3)) == 31);
  const int midpoints = dut.segment(epoch, joints(0.1), joints(0.2), 0.05);
  CHECK(midpoints != ab);
  const SceneObject target = testing::standingCylinder("T", 0.5, 0.1);
  const int lift = dut.liftSegment(epoch, {joints(0.1), joints(0.2)}, target, 0.05);
  CHECK(lift != ab);
  CHECK(dut.liftSegment(epoch, {joints(0.1), joints(0.2)}, target, 0.05) == lift);
  CHECK(dut.liftSegment(epoch, {joints(0.1), joints(0.2)}, target, 0.025) != lift);
  CHECK_FALSE(dut.liftValid(epoch, lift));
  dut.setLiftValid(epoch, lift, false);
  CHECK(dut.liftValid(epoch, lift) == false);
}

TEST_CASE("past its names the contact cache starts over, and old tables never meet new numbers",
          "[motion]") {
  ObjectContactCache dut(/*vertices=*/10, /*edges=*/20, /*max_objects=*/8);
  const SceneObject object = testing::standingCylinder("C", 0.5, 0.1);
  const std::shared_ptr<ObjectContacts> old_table = dut.contactsOf(object);
  const std::uint64_t old_epoch = dut.epoch();
  const int lift = dut.liftSegment(old_epoch, {joints(0.0)}, object, 0.05);
  dut.setLiftValid(old_epoch, lift, true);
  int last = -1;
  std::size_t named = 1;  // the lift
  for (int i = 0;; ++i) {
    const int number = dut.segment(old_epoch, joints(1e-6 * i), joints(1.0));
    if (number < 0) break;
    last = number;
    ++named;
  }
  CHECK(named == ObjectContactCache::kMaxNames);
  CHECK(last == 30 + static_cast<int>(ObjectContactCache::kMaxNames) - 1);
  CHECK(dut.epoch() == old_epoch + 1);
  // The old epoch is refused everything; the new one starts from the first number.
  CHECK(dut.segment(old_epoch, joints(5.0), joints(6.0)) == -1);
  CHECK_FALSE(dut.liftValid(old_epoch, lift));
  dut.setLiftValid(old_epoch, lift, false);
  CHECK_FALSE(dut.liftValid(dut.epoch(), lift));
  CHECK(dut.segment(dut.epoch(), joints(5.0), joints(6.0)) == 30);
  // A new table: what the old one learnt under the old numbers is not in it.
  old_table->setEntry(30, ObjectContacts::kSwept);
  const std::shared_ptr<ObjectContacts> new_table = dut.contactsOf(object);
  CHECK(new_table != old_table);
  CHECK(new_table->entry(30) == 0);
}

}  // namespace
}  // namespace reachgraph
