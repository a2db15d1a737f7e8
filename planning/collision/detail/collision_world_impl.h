#pragma once

// What CollisionWorld holds, shared by the files that implement it (the
// checks, the posed bodies, segmentClearOf); nothing outside
// planning/collision includes it.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planning/collision/collision_world.h"

#include <fcl/fcl.h>

namespace reachgraph {

namespace detail {

using fcl::CollisionObjectd;

struct BodyGeometry {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  int frame = 0;
  Pose X_FS = Pose::Identity();
  bool is_hand = false;
  // What a thread's posed bodies are copied from: constructing an FCL object
  // recomputes its geometry's local box, which other threads read (the arm
  // parked at home is made of the same geometry).
  std::shared_ptr<const fcl::CollisionObjectd> posed_template;
};

struct RobotGeometry {
  KinematicChain chain;
  Pose X_WB = Pose::Identity();
  std::vector<BodyGeometry> bodies;
  std::vector<std::vector<char>> allowed;  // allowed[i][j]: never checked
  // reach[b][i]: how far a point of body b can move per unit of joint i's
  // motion, whatever the other joints do: its farthest distance from joint
  // i's axis for a revolute joint (the links between, end to end), 1 for a
  // prismatic one, 0 for a joint the body does not follow.
  std::vector<std::vector<double>> reach;
};

// Scene objects carry their identity in FCL's user data: an index into
// either the fixed list or the request's object list.
struct ObjectTag {
  bool fixed = false;
  int index = 0;
};

// A world-axis box, as FCL's broad phase compares them (touching counts).
// Made empty, it overlaps nothing and grows to what it is made to hold.
struct WorldBox {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

  static WorldBox of(const CollisionObjectd& posed) {
    return {posed.getAABB().min_, posed.getAABB().max_};
  }
  bool overlaps(const WorldBox& other) const {
    return (min.array() <= other.max.array()).all() && (other.min.array() <= max.array()).all();
  }
  void include(const WorldBox& other) {
    min = min.cwiseMin(other.min);
    max = max.cwiseMax(other.max);
  }
};

// A scene object (or a parked arm's body) as the broad phase scans it.
struct BroadPhaseEntry {
  WorldBox box;
  int index = 0;  // its tag's: a request object's, or fixed
  const CollisionObjectd* object = nullptr;

  explicit BroadPhaseEntry(const CollisionObjectd& posed)
      : box(WorldBox::of(posed)),
        index(static_cast<const ObjectTag*>(posed.getUserData())->index),
        object(&posed) {}
};

// Entries, and the box around them all: a body outside it is asked nothing.
struct BroadPhaseList {
  WorldBox around;
  std::vector<BroadPhaseEntry> entries;

  void add(const CollisionObjectd& posed) {
    entries.emplace_back(posed);
    around.include(entries.back().box);
  }
};

// A posed robot body for one query.
struct PosedBody {
  CollisionObjectd object;
  bool is_hand;
  bool is_held;
  int frame;
  // The world box, copied out of FCL after posing: the self, arm-to-arm and
  // broad-phase loops test it inline, hundreds of times a check.
  WorldBox box;

  void pose(const Pose& X_WS) {
    object.setTransform(X_WS);
    object.computeAABB();
    box = WorldBox::of(object);
  }
};

}  // namespace detail

struct CollisionWorld::Impl {
  std::vector<detail::RobotGeometry> robots;
  std::vector<std::string> fixed_ids;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> fixed_objects;
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> object_geometry;  // per request object
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> removable_objects;
  std::vector<const fcl::CollisionObjectd*>
      removable_by_index;  // per request object; nullptr for fixed ones
  std::vector<std::unique_ptr<fcl::CollisionObjectd>>
      held_templates;  // per request object, as a hand would hold it
  std::vector<detail::ObjectTag> fixed_tags;
  std::vector<detail::ObjectTag> object_tags;
  fcl::DynamicAABBTreeCollisionManagerd fixed_manager;
  // The objects in flat lists, for the checks: a few dozen boxes compared
  // inline cost less than FCL's tree walked from the root for every body.
  // A robot's check scans the removable ones once against the box around
  // all its bodies, then each body against the few left. (The fixed ones
  // are in fixed_manager too, for reports that list every hit in its order.)
  detail::BroadPhaseList fixed_entries;
  detail::BroadPhaseList removable_entries;
  // Per robot: the other robots' bodies at home, when they count as fixed.
  bool parked = false;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> parked_objects;
  std::vector<detail::ObjectTag> parked_tags;
  std::vector<std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd>> parked_managers;
  std::vector<detail::BroadPhaseList> parked_entries;  // per robot, as its manager
  int object_count = 0;
  std::vector<SceneObject> objects;

  // Posed bodies are kept per thread and reused while the same world and
  // robot are checked: only their transforms and boxes change, so a check
  // constructs no FCL object and touches no shared_ptr count.
  struct PosedCache {
    std::uint64_t generation = 0;
    int robot = -1;
    std::vector<detail::PosedBody> bodies;
    std::vector<Pose> X_WF;        // the chain's frames in the world, for placeBody
    Pose X_WH = Pose::Identity();  // the held object, where it is
    int held_object = -1;          // whose body follows the arm's, if any
    // What the frames were posed for, and whether every body has been
    // placed there since: an arm standing still while the other moves (the
    // checker, the coordination) is then posed once, not at every check.
    Eigen::VectorXd q;
    Pose X_TH = Pose::Identity();  // the held object in the tip frame
    bool all_placed = false;

    bool posedFor(const Eigen::VectorXd& q_now, const std::optional<HeldObject>& held) const {
      if (q.size() != q_now.size() || q != q_now) return false;
      if (!held) return held_object < 0;
      return held_object == held->object && X_TH.matrix() == held->X_TO.matrix();
    }
  };

  // Every body where q puts it.
  void poseBodies(int robot, const Eigen::VectorXd& q, const std::optional<HeldObject>& held,
                  PosedCache* cache) const;
  bool alreadyPosed(int robot, const Eigen::VectorXd& q, const std::optional<HeldObject>& held,
                    const PosedCache& cache) const;
  // The frames now, each body when placeBody is asked: a check that meets
  // something fixed early (most goal candidates do, the arm in the table)
  // never places the bodies after it.
  void placeBody(int robot, std::size_t i, PosedCache* cache) const;
  void poseFrames(int robot, const Eigen::VectorXd& q, const std::optional<HeldObject>& held,
                  PosedCache* cache) const;

  // The calling thread's posed bodies of `robot`, one set per robot: with
  // one set for all, a check that alternates arms (the plan checker's, the
  // coordination's) built every body again at each switch, and that was a
  // quarter of the checker's time.
  PosedCache& threadCache(int robot) const;

  const std::uint64_t generation = nextGeneration();
  static std::uint64_t nextGeneration();
};

}  // namespace reachgraph
