#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planning/geometry/object_set.h"
#include "planning/geometry/pose.h"
#include "planning/robot/cell.h"
#include "planning/scene/scene_object.h"

#include <Eigen/Core>

namespace reachgraph {

/// An object carried in a hand: which scene object, and where it sits in the
/// tip frame.
class SelfCollisionMemory;

struct HeldObject {
  int object = -1;
  Pose X_TO = Pose::Identity();
};

/// An object put down somewhere else than where it stood: a target
/// delivered to its place. It counts as fixed there; the hand that let it go
/// may touch it while it leaves it.
struct PlacedObject {
  int object = -1;
  Pose X_WO = Pose::Identity();
  bool hand_may_touch = false;
};

/// What one robot check asks.
struct RobotCheckOptions {
  /// Which scene objects are still on the table; nullptr: all of them.
  const ObjectSet* present = nullptr;
  /// The object being grasped: reported apart (by hand or by arm) and never
  /// added to the removable set. -1: none.
  int grasp_object = -1;
  /// Removable objects this check must treat as fixed: a question that may
  /// not pass through them (they cannot be taken away first). Touching one
  /// sets `fixed`; they are never listed as removable. nullptr: none.
  const ObjectSet* forbidden = nullptr;
  /// An object in this robot's hand, moving with it.
  std::optional<HeldObject> held;
  /// Objects put down at their places (see PlacedObject); nullptr: none.
  const std::vector<PlacedObject>* placed = nullptr;
  bool check_self = true;
  /// Whether to check fixed geometry (and parked robots). Off only where q
  /// is known clear of them, as a roadmap vertex is: `fixed` is then false.
  bool check_fixed = true;
  /// Whether to list the removable objects touched. Off, only the grasp
  /// object is asked (its by-hand and by-arm flags): all a caller needs that
  /// only wants to know whether a configuration may be used. Ignored when
  /// something is held.
  bool list_removable = true;
  /// Keep looking after the first fixed contact and list every fixed object
  /// hit (slower; for reports). Otherwise a fixed contact ends the check, and
  /// `self` and `removable` are left unset: the configuration is invalid anyway.
  bool collect_fixed = false;
  /// Only whether anything removable is touched, as a motion that must touch
  /// nothing asks: the first removable contact ends the check, and the
  /// removable sets hold that one object alone.
  bool first_removable_ends = false;
};

/// What one robot touches in one configuration.
struct RobotContacts {
  bool fixed = false;                 ///< the robot (or what it holds) touches something fixed
  bool self = false;                  ///< two of its non-adjacent bodies touch
  ObjectSet removable;                ///< every removable object touched (scene indices)
  ObjectSet removable_by_hand;        ///< those touched by a hand body
  ObjectSet removable_by_arm;         ///< those touched by any other body (or a held object)
  bool grasp_object_by_hand = false;  ///< the hand touches the object being grasped
  bool grasp_object_by_arm = false;   ///< another body touches it
  std::vector<int> fixed_hits;        ///< with collect_fixed: fixed indices (see fixedId)
  std::vector<int> placed_hits;  ///< with collect_fixed: placed objects touched (scene indices)

  /// Free of fixed geometry and of itself: a configuration the planners may use.
  bool valid() const { return !fixed && !self; }
};

struct CollisionWorldOptions {
  /// Each robot is checked against the others standing at home, as if they
  /// were fixed: what the planners use, so that an arm's paths leave room
  /// for the other arm where it waits. (Arm against arm in motion is
  /// robotsCollide's question.)
  bool park_other_robots = false;
  /// Where each robot's pairs proven never to touch are kept between worlds
  /// (PlanningCaches::self_collision); nullptr proves them for this world
  /// alone, tens of milliseconds a robot.
  SelfCollisionMemory* self_collision = nullptr;
};

/// The collision model of a cell with a table of objects, built on FCL with a
/// broad phase over the scene. Const after construction and safe to query
/// from several threads at once: each thread poses the robots' bodies in
/// buffers of its own (thread_local, one set per robot, reused while the
/// same world is checked; a thread that checks many worlds keeps one set,
/// rebuilt at each change of world), so a check allocates nothing and
/// shares nothing it writes.
class CollisionWorld {
 public:
  /// `objects` are the request's objects; the movable ones are indexed 0..n-1
  /// in that order (their index is their bit in ObjectSet), the fixed ones
  /// join the cell's fixed furniture.
  CollisionWorld(const Cell& cell, const std::vector<SceneObject>& objects,
                 const CollisionWorldOptions& options = {});
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  int robotCount() const;
  /// Whether the other robots at home count as fixed (CollisionWorldOptions).
  bool parksOtherRobots() const;
  int objectCount() const;  ///< the request's objects, fixed and movable
  /// The request's object with this index.
  const SceneObject& object(int index) const;
  const std::string& fixedId(int fixed_index) const;

  /// Checks robot `robot` at joint values `q`.
  RobotContacts checkRobot(int robot, const Eigen::VectorXd& q,
                           const RobotCheckOptions& options = {}) const;

  /// Whether object `object` at X_WO touches nothing fixed, no other
  /// object where it stands on the table, and none of `placed`: a place it
  /// may be put down. It is tried where it is let go, kPlaceClearance above
  /// X_WO: resting on a surface (the table, a tray) is no contact.
  bool objectFitsAt(int object, const Pose& X_WO, const std::vector<PlacedObject>& placed) const;

  /// Whether robot `robot`, moving straight in joint space from qa to qb
  /// (holding nothing), keeps clear of object `object` all the way: proven,
  /// not sampled. Each body's distance to the object at the two ends of a
  /// stretch, against how far the joints' motion can carry that body over
  /// it, clears the stretch or splits it; a contact found, or a stretch
  /// shorter than 1e-4 rad still unproven, says no. True for an object that
  /// is not removable (fixed geometry is checkRobot's). `distances` counts
  /// the configurations measured.
  bool segmentClearOf(int robot, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, int object,
                      long* distances = nullptr) const;

  /// Where a robot is at q, as a bound for sweeping it: the world box around
  /// all its bodies (with what it holds), and the farthest any point of that
  /// box is from any of its chain's frame origins (each joint's axis passes
  /// through one).
  struct RobotBound {
    Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
    double reach = 0.0;
  };
  RobotBound robotBound(int robot, const Eigen::VectorXd& q,
                        const std::optional<HeldObject>& held) const;

  /// True when the two robots (with what they hold) touch each other.
  bool robotsCollide(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                     const std::optional<HeldObject>& held0 = std::nullopt,
                     const std::optional<HeldObject>& held1 = std::nullopt) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reachgraph
