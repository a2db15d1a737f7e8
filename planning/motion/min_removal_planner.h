#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "planning/kinematics/arm_kinematics.h"
#include "planning/motion/grasp_goals.h"
#include "planning/motion/motion_planner.h"
#include "planning/motion/roadmap.h"
#include "planning/planning_caches.h"

namespace reachgraph {

namespace detail {
class ContactMemo;
class SearchGraph;
class RoadmapEdgeLabels;
struct LabelStorage;
}  // namespace detail

struct MinRemovalOptions {
  RoadmapOptions roadmap;
  int start_neighbours = 10;  ///< roadmap vertices the start (and each grown sample) links to
  /// Roadmap vertices each goal's pre-grasp links to: its ways in, among the
  /// clutter. With ten, one query of motion_bench's 306 needed more
  /// removals than rrt_connect found; with 15, 20 or 30, none.
  int goal_neighbours = 15;
  std::size_t max_labels = 200000;  ///< beyond this the exact search gives way to greedy
  int removable_limit = 256;        ///< more removable objects than this: greedy from the start
  int grow_rounds =
      3;  ///< rounds of extra samples around goals the roadmap misses (sigma 0.1, 0.2, 0.4 rad)
  /// Samples per goal per round. 40 cost twice the time for the same
  /// answers: motion_bench's |SO| tallies (306 and 587 queries) and all 24
  /// clutter_bench tables gave the same with 20.
  int grow_samples = 20;
  /// Grown samples each link to their nearest this many others of their
  /// round (within 1 rad), as each anchor (the start, the pre-grasps) does
  /// to them. Every pair within 1 rad made cliques around each goal that
  /// the label search had to cross edge by edge.
  int grow_neighbours = 10;
  /// After a round whose path touched more than the search knew, repair that
  /// search (only what crossed the changed edges is searched again) rather
  /// than start it over. Exact searches only: they find as few removals
  /// either way, though not always by the same path.
  bool repair_search = true;
};

/// The fewest-removals planner: a lazy roadmap of the arm against fixed
/// geometry, cached across requests by digest; per request its edges are
/// labelled (lazily) with the removable objects they touch, and a
/// label-setting search over obstacle sets with dominance pruning finds the
/// goal reachable with the fewest removed objects — exactly over the
/// roadmap (Hauser's minimum constraint removal) — ties broken by length.
class MinRemovalPlanner : public MotionPlanner {
 public:
  /// Roadmaps and kinematics answers come from, and go to, `caches`.
  MinRemovalPlanner(const Cell& cell, const CollisionWorld& world, MinRemovalOptions options = {},
                    PlanningCaches& caches = PlanningCaches::process());
  std::string name() const override { return "min_removal"; }
  /// What a question changes is its robot's own (edge labels, sweeps,
  /// goals, growth) or shared behind locks (the roadmaps' memos, the
  /// kinematics memory): questions of different robots may run at once.
  bool answersRobotsConcurrently() const override { return true; }

  /// The roadmap `robot` plans on (built or taken from the cache on first use).
  std::shared_ptr<const Roadmap> roadmap(int robot, bool* built = nullptr);

 protected:
  void checkRequest(const MotionRequest& request) const override;
  MotionResult planChecked(const MotionRequest& request, const Termination& termination) override;
  /// The question's grasp goals as far as shared memory keeps them: each
  /// grasp's IK solutions and pre-grasps, whether each is clear of fixed
  /// geometry and of the arm, what each clear one touches of the removable
  /// objects (the roadmap's per-object tables), and the pre-grasps' roadmap
  /// neighbours. What only its robot's own question may touch (its memo,
  /// its goals) waits for that question. Nothing before the robot's first question, whose
  /// roadmap it needs.
  std::optional<long> prepareChecked(const MotionRequest& request,
                                     const std::function<bool()>& stop) override;

 private:
  const Cell& cell_;
  const CollisionWorld& world_;
  MinRemovalOptions options_;
  PlanningCaches& caches_;
  std::vector<ArmKinematics> kinematics_;
  std::vector<std::shared_ptr<const Roadmap>> roadmaps_;
  // Guards roadmaps_ where prepare() reads it beside the robot's own
  // questions, the only ones that set it.
  mutable std::mutex roadmaps_mutex_;
  // Goals depend on the arm, the object and its grasps, never on which
  // removable objects are left: Algorithm 1 asks again after each removal.
  struct CachedGoals {
    std::vector<Grasp> grasps;
    GraspGoalSet set;
    /// Per goal: its approach was asked for and cannot be made.
    std::vector<char> no_approach;
    /// Per goal, once asked: what its lift touches (nullopt: it cannot lift).
    std::vector<std::optional<std::optional<ObjectSet>>> lifts;
    /// Per goal: the lift was also checked at kDenseResolution (and `lifts` holds both).
    std::vector<char> lift_dense;
    /// Per goal: the roadmap vertices its pre-grasp links to (found once: a
    /// warm query spent half its time finding them again).
    std::vector<std::vector<int>> pre_neighbours;
  };
  // Per robot, by object: each robot's questions touch only its own, so two
  // robots may be asked at once.
  std::vector<std::map<int, CachedGoals>> goal_cache_;
  // Whether a goal configuration is clear of fixed geometry and of the arm,
  // as the roadmap keeps it, else checked (counted in `checks`) and kept:
  // one answer for goalsFor and for prepare, which fills it ahead.
  bool keptGoalValidity(const Roadmap& map, int robot, const Eigen::VectorXd& q,
                        long* checks) const;
  // The question's goals, from the cache or computed now (their checks
  // added to `validity_checks`).
  CachedGoals& goalsFor(const MotionRequest& request, const Roadmap& map, detail::ContactMemo& memo,
                        long* validity_checks);
  // What each round of growth around an object's goals added: its samples
  // (valid against fixed geometry, which is all they depend on) and the
  // links it made, in order. A later question about the same object from
  // the same start with the same grasps builds the same graph up to there,
  // so it replays them instead of drawing, checking and linking again —
  // the bulk of a question around dead ends that has no way.
  struct GrowthRound {
    std::mt19937_64 rng_before, rng_after;
    int first_vertex = 0;
    std::vector<Eigen::VectorXd> samples;
    std::vector<std::pair<int, int>> links;
  };
  struct Growth {
    Eigen::VectorXd start;
    std::vector<int> excluded_grasps;
    std::vector<GrowthRound> rounds;
  };
  std::vector<std::map<int, Growth>> growth_;  // per robot, by object
  // One round of growth around the question's goals and start (replayed
  // when the same question grew so before): min_removal_growth.cc.
  void grow(const MotionRequest& request, int round,
            const std::vector<Eigen::VectorXd>& goal_configurations,
            const std::vector<int>& anchors, const Roadmap& map, detail::ContactMemo& memo,
            detail::SearchGraph* graph, std::mt19937_64* rng);

 public:
  ~MinRemovalPlanner() override;

 private:
  // Per robot: its sweeps, kept across requests; its roadmap's edge labels
  // for one query, reused by the next.
  std::vector<std::unique_ptr<detail::ContactMemo>> memos_;
  std::vector<std::unique_ptr<detail::RoadmapEdgeLabels>> edge_labels_;
  // Per robot: the memory its label searches work in, one at a time.
  std::vector<std::unique_ptr<detail::LabelStorage>> label_storage_;
};

}  // namespace reachgraph
