#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/geometry/object_set.h"
#include "planning/motion/termination.h"
#include "planning/plan_request.h"
#include "planning/planning_caches.h"
#include "planning/scene/scene_object.h"

#include <Eigen/Core>

namespace reachgraph {

/// One question the task graph asks: how does `robot` get from `start` to a
/// grasp of `object`, and which removable objects are in the way?
struct MotionRequest {
  int robot = 0;
  Eigen::VectorXd start;
  int object = -1;                     ///< scene index of the object to grasp
  std::vector<Grasp> grasps;           ///< tip poses in the object frame
  const ObjectSet* present = nullptr;  ///< objects still on the table; nullptr: all
  /// Objects this question may not pass through, to be treated as fixed: the
  /// task graph's way around a dead end (an object above the node on its
  /// branch, a target, one no arm can take away). nullptr: none.
  const ObjectSet* forbidden = nullptr;
  /// Indices into `grasps` this question may not end at, sorted: grasps
  /// whose action the cell could not carry out (no clear transport or
  /// retreat from them). The grasp list itself stays whole, so that answers
  /// name grasps by their index in it.
  std::vector<int> excluded_grasps;
  std::uint64_t seed = 0;

  bool graspExcluded(int grasp) const {
    return std::binary_search(excluded_grasps.begin(), excluded_grasps.end(), grasp);
  }
  /// What of `touched` this question counts in the way: the objects still
  /// present. nullopt when it meets a forbidden one, which is a wall.
  std::optional<ObjectSet> obstaclesAmong(ObjectSet touched) const;
};

enum class MotionStatus {
  kFound,           ///< a path, with its obstacle set
  kUnreachable,     ///< no grasp has an IK solution free of fixed collisions
  kBlockedByFixed,  ///< grasps are reachable, but fixed geometry walls them off
  kTimeLimit,       ///< stopped by the termination condition
};

/// "found", "unreachable", "blocked_by_fixed", "time_limit".
const char* motionStatusName(MotionStatus status);

struct MotionStats {
  int paths = 0;             ///< paths computed (the paper's Table I counts these)
  long validity_checks = 0;  ///< collision checks of single configurations
  int goals = 0;             ///< grasp configurations that were usable goals
  int searches = 0;  ///< min_removal: graph searches (one more per path whose labels changed)
  int repaired_searches =
      0;  ///< min_removal: of those, the ones that repaired the last instead of starting over
  double time_s = 0.0;
  bool from_memory = false;  ///< answered by MemoizedPlanner: nothing spent
};

/// How a motion answer was found: the exact label search over the roadmap,
/// its greedy fallback (past its label budget), or RRT-Connect.
enum class SearchMode { kNone, kExact, kGreedy, kRrtConnect };

/// A found path in the parts a cell runs, each joint waypoints: the way in
/// (which must not touch the target), the straight approach (where the hand
/// may touch it) and the lift with the object in hand.
struct MotionPath {
  std::vector<Eigen::VectorXd> way_in;    ///< start ... pre-grasp
  std::vector<Eigen::VectorXd> approach;  ///< pre-grasp ... grasp: begins where way_in ends
  std::vector<Eigen::VectorXd> lift;      ///< grasp ... lifted: the tip straight up

  /// Whether it holds a path: a way in, an approach and a lift.
  /// The way in, then the goal's approach begun where the way in ends (its
  /// pre-grasp, which a shortcut may have moved within tolerance), then the
  /// goal's lift.
  static MotionPath through(std::vector<Eigen::VectorXd> way_in,
                            const std::vector<Eigen::VectorXd>& approach,
                            std::vector<Eigen::VectorXd> lift);

  bool complete() const { return !way_in.empty() && !approach.empty() && !lift.empty(); }
  const Eigen::VectorXd& start() const { return way_in.front(); }
  const Eigen::VectorXd& grasp() const { return approach.back(); }
  bool operator==(const MotionPath& other) const {
    return way_in == other.way_in && approach == other.approach && lift == other.lift;
  }
};

struct MotionResult {
  MotionStatus status = MotionStatus::kUnreachable;
  MotionPath path;                      ///< with kFound
  ObjectSet obstacles;                  ///< SO: removable objects the path passes through
  int grasp = -1;                       ///< index into the request's grasps
  SearchMode mode = SearchMode::kNone;  ///< how the answer was found
  bool optimal = false;                 ///< fewest obstacles proven over what was searched
  MotionStats stats;
};

/// A motion planner whose paths may pass through removable objects, never
/// through fixed ones or the arm itself, and that reports the objects passed.
///
/// plan() is the same for every planner (the non-virtual interface Drake's
/// systems use): it checks the request, answers kTimeLimit at once when the
/// termination is already due, and only then calls the planner's own
/// planChecked().
class MotionPlanner {
 public:
  virtual ~MotionPlanner() = default;
  /// The best path to a grasp of the request's object, or why there is none.
  /// Throws std::invalid_argument on a malformed request.
  MotionResult plan(const MotionRequest& request, const Termination& termination);
  virtual std::string name() const = 0;
  /// Whether questions of different robots may be asked at once, from two
  /// threads (each robot's own questions still one at a time, in order).
  /// Their answers are then what they would be asked one after another.
  virtual bool answersRobotsConcurrently() const { return false; }
  /// Work that a later question like `request` (its robot, object and
  /// grasps) will need, done ahead by a thread that would otherwise wait:
  /// it fills what the planner keeps and changes no answer. May run beside
  /// questions of any robot, its own included (for planners that answer
  /// robots concurrently), and ends soon after `stop` returns true. Returns
  /// the collision checks it made (a planner with nothing to prepare: 0),
  /// or nullopt when it can prepare nothing yet (the question will do it).
  std::optional<long> prepare(const MotionRequest& request, const std::function<bool()>& stop);

 protected:
  /// Throws std::invalid_argument when the request does not fit the cell
  /// and world the planner plans in (validateMotionRequest). A planner that
  /// answers by asking another leaves the check to that one.
  virtual void checkRequest(const MotionRequest& request) const = 0;
  /// The planning itself: the request is well formed and the termination
  /// was not yet due.
  virtual MotionResult planChecked(const MotionRequest& request,
                                   const Termination& termination) = 0;
  /// The preparing itself: the request is well formed.
  virtual std::optional<long> prepareChecked(const MotionRequest& /*request*/,
                                             const std::function<bool()>& /*stop*/) {
    return 0;
  }
};

/// Throws std::invalid_argument when the request names a robot or object
/// the cell and world do not have, or its start has the wrong size.
void validateMotionRequest(const MotionRequest& request, const Cell& cell,
                           const CollisionWorld& world);

/// What a found path really passes through, checked afresh every
/// `resolution` rad, whoever planned it: the way to the pre-grasp (the
/// target untouchable), the approach (the hand may touch it) and the lift
/// (the object in hand). nullopt when a part touches something fixed, the
/// arm itself, or the target where it may not. What tests and benchmarks
/// hold a planner's claimed SO to.
std::optional<ObjectSet> recheckMotion(const CollisionWorld& world, const Cell& cell,
                                       const MotionRequest& request, const MotionResult& result,
                                       double resolution);

/// The planner of `kind` for robots of `cell` over `world`, keeping what it
/// learns across requests in `caches` (all three must outlive it).
std::unique_ptr<MotionPlanner> makeMotionPlanner(
    PlannerKind kind, const Cell& cell, const CollisionWorld& world,
    PlanningCaches& caches = PlanningCaches::process());

}  // namespace reachgraph
