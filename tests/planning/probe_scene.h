#pragma once

// The scene the ContactMemo and SearchGraph tests share: arm R1 of dual_ur5
// at home, turned only at its base, and four small movable cylinders placed
// by forward kinematics where that arm's forearm or hand passes, so that
// which configuration touches which object is known, and checked against
// the collision world before a test relies on it.

#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/motion/path_checks.h"
#include "planning/motion/roadmap.h"
#include "planning/robot/builtin_cells.h"

#include <Eigen/Core>
#include <catch2/catch.hpp>

namespace reachgraph::testing {

// Arm R1 at home, its base turned by `pan`: the forearm sweeps a level circle.
inline Eigen::VectorXd panned(const RobotModel& arm, double pan) {
  Eigen::VectorXd q = arm.home;
  q[0] = pan;
  return q;
}

// A small movable cylinder on the forearm's tube, or in the middle finger,
// of the arm at that pan: touched by that body there.
inline SceneObject probe(const std::string& id, const RobotModel& arm, double pan,
                         bool finger = false) {
  std::vector<Pose> X_BF;
  arm.chain.framePoses(panned(arm, pan), &X_BF);
  const Eigen::Vector3d centre =
      finger ? arm.X_WB * arm.chain.tipPose(panned(arm, pan)) * Eigen::Vector3d(0.055, 0, 0.02)
             : arm.X_WB * X_BF[3] * Eigen::Vector3d(0, 0, 0.3);
  return SceneObject{id, Cylinder{0.01, 0.05}, makePose(centre), /*movable=*/true, std::nullopt};
}

inline ObjectSet setOf(std::initializer_list<int> members) {
  ObjectSet set(4);
  for (int m : members) set.insert(m);
  return set;
}

// Probes on the forearm's circle at pans 0 (A), `b_pan` (B, 1.2 unless
// moved) and 0.6 (C), and one at the middle finger at pan -0.6 (T); pans
// -0.3, 0.3 and 0.9 touch none. A 30-vertex roadmap of R1 on it.
struct ProbeScene {
  enum { kA, kB, kC, kT };
  explicit ProbeScene(double b_pan = 1.2)
      : objects{probe("A", arm, 0.0), probe("B", arm, b_pan), probe("C", arm, 0.6),
                probe("T", arm, -0.6, /*finger=*/true)},
        world(*cell, objects),
        roadmap(Roadmap::build(world, 0, arm, RoadmapOptions{30, 4})) {}

  Eigen::VectorXd at(double pan) const { return panned(arm, pan); }
  // What each named configuration touches, asked of the world here (the
  // table as built with B at 1.2).
  void requireContacts() const {
    const std::vector<std::pair<double, std::pair<ObjectSet, ObjectSet>>> expected = {
        {0.0, {setOf({}), setOf({kA})}}, {1.2, {setOf({}), setOf({kB})}},
        {0.6, {setOf({}), setOf({kC})}}, {-0.6, {setOf({kT}), setOf({})}},
        {-0.3, {setOf({}), setOf({})}},  {0.3, {setOf({}), setOf({})}},
        {0.9, {setOf({}), setOf({})}}};
    for (const auto& [pan, touched] : expected) {
      const RobotContacts contacts = world.checkRobot(0, at(pan));
      INFO("pan " << pan);
      REQUIRE(contacts.valid());
      REQUIRE(contacts.removable_by_hand == touched.first);
      REQUIRE(contacts.removable_by_arm == touched.second);
    }
  }
  // The world's own sweep of a -> b, every object present, the target untouchable.
  SegmentCheck sweep(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                     double resolution = kMotionResolution) const {
    return checkSegment(world, 0, a, b, RobotCheckOptions{}, GraspObjectRule::kUntouchable,
                        resolution);
  }

  std::shared_ptr<const Cell> cell = builtinCell("dual_ur5");
  const RobotModel& arm = cell->robots[0];
  std::vector<SceneObject> objects;
  CollisionWorld world;
  std::shared_ptr<Roadmap> roadmap;
};

}  // namespace reachgraph::testing
