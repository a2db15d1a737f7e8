// How min_removal reaches goals its roadmap misses: rounds of samples
// drawn around the goals and the start, kept per object and replayed for
// later questions, and, past the last round, RRT-Connect bridges.
#include <algorithm>
#include <cstdint>
#include <random>
#include <unordered_set>

#include "planning/motion/detail/roadmap_growth.h"
#include "planning/motion/min_removal_planner.h"
#include "planning/motion/rrt_connect_bridge.h"
#include "planning/stage_times.h"

namespace reachgraph {

namespace detail {

namespace {

constexpr int kBridgedGoals = 6;      // goals nearest the start that get a bridge
constexpr long kBridgeChecks = 4000;  // validity checks per bridge (about 0.05 s)

}  // namespace

void bridgeToGoals(SearchGraph& graph, int start, const std::vector<int>& anchors,
                   const std::vector<Eigen::VectorXd>& goals, const MotionRequest& request,
                   const Termination& termination, ContactMemo& memo, const KinematicChain& chain,
                   const RobotCheckOptions& options, MotionResult* result) {
  const StageScope stage(Stage::kGrowAndBridge);
  RrtConnectBridge bridge(
      chain,
      [&](const Eigen::VectorXd& q) {
        return labelFor(memo.segment(q, q, kMotionResolution), options, false).has_value();
      },
      request.seed);
  std::vector<std::size_t> order(goals.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (goals[a] - request.start).norm() < (goals[b] - request.start).norm();
  });
  for (std::size_t k = 0; k < order.size() && k < static_cast<std::size_t>(kBridgedGoals); ++k) {
    const auto path = bridge.connect(request.start, goals[order[k]], kBridgeChecks, termination);
    if (!path) continue;
    int previous = start;
    for (std::size_t i = 1; i + 1 < path->size(); ++i) {
      const int v = graph.addVertex((*path)[i]);
      graph.link(previous, v);
      previous = v;
    }
    graph.link(previous, anchors[order[k] + 1]);  // anchors: the start, then each goal's pre-grasp
  }
  result->stats.validity_checks += bridge.checks();
}

}  // namespace detail

namespace {

using detail::SearchGraph;

// One growth round's samples, sorted by their first joint and packed side
// by side, for their nearest neighbours: a scan outward from a vertex's own
// value stops where that joint alone is farther than the k-th nearest so
// far (the samples come in clusters around the goals, so it stops soon;
// GNAT over them cost as much as the plain scan, through its distance
// calls).
class GrownSamples {
 public:
  GrownSamples(const SearchGraph& graph, std::vector<int> samples)
      : graph_(graph), by_first_(std::move(samples)) {
    std::sort(by_first_.begin(), by_first_.end(), [&](int a, int b) {
      return std::make_pair(graph.vertex(a)[0], a) < std::make_pair(graph.vertex(b)[0], b);
    });
    dof_ = by_first_.empty() ? 0 : static_cast<std::size_t>(graph.vertex(by_first_.front()).size());
    packed_.resize(by_first_.size() * dof_);
    for (std::size_t i = 0; i < by_first_.size(); ++i)
      std::copy(graph.vertex(by_first_[i]).data(), graph.vertex(by_first_[i]).data() + dof_,
                packed_.begin() + i * dof_);
  }

  /// The `k` samples nearest vertex `v` within 1 rad, nearest first (ties
  /// by vertex), `v` itself left out.
  std::vector<int> nearest(int v, std::size_t k) const {
    std::vector<std::pair<double, int>>
        near;  // a max-heap of the k nearest so far: (squared distance, vertex)
    if (k == 0 || by_first_.empty()) return {};
    const double* q = graph_.vertex(v).data();
    auto limit = [&] { return near.size() < k ? 1.0 : near.front().first; };  // squared
    auto consider = [&](std::size_t i) {
      const double* p = packed_.data() + i * dof_;
      double squared = 0.0;
      for (std::size_t j = 0; j < dof_; ++j) squared += (p[j] - q[j]) * (p[j] - q[j]);
      const std::pair<double, int> candidate{squared, by_first_[i]};
      if (squared >= 1.0 || candidate.second == v) return;
      if (near.size() < k) {
        near.push_back(candidate);
        std::push_heap(near.begin(), near.end());
      } else if (candidate < near.front()) {
        std::pop_heap(near.begin(), near.end());
        near.back() = candidate;
        std::push_heap(near.begin(), near.end());
      }
    };
    std::size_t up = static_cast<std::size_t>(
        std::lower_bound(by_first_.begin(), by_first_.end(), q[0],
                         [&](int a, double value) { return graph_.vertex(a)[0] < value; }) -
        by_first_.begin());
    std::size_t down = up;
    while (true) {
      const double up_gap = up < by_first_.size() ? packed_[up * dof_] - q[0] : 2.0;
      const double down_gap = down > 0 ? q[0] - packed_[(down - 1) * dof_] : 2.0;
      const double gap = std::min(up_gap, down_gap);
      if (gap >= 1.0 || gap * gap > limit()) break;
      if (up_gap <= down_gap)
        consider(up++);
      else
        consider(--down);
    }
    std::sort_heap(near.begin(), near.end());
    std::vector<int> out;
    out.reserve(near.size());
    for (const auto& [squared, sample] : near) out.push_back(sample);
    return out;
  }

 private:
  const SearchGraph& graph_;
  std::vector<int> by_first_;
  std::size_t dof_ = 0;
  std::vector<double> packed_;
};

}  // namespace

void MinRemovalPlanner::grow(const MotionRequest& request, int round,
                             const std::vector<Eigen::VectorXd>& goal_configurations,
                             const std::vector<int>& anchors, const Roadmap& map,
                             detail::ContactMemo& memo, detail::SearchGraph* graph,
                             std::mt19937_64* rng_state) {
  const RobotModel& model = cell_.robots[request.robot];
  std::mt19937_64& rng = *rng_state;
  // Narrow passages first: the valid neighbourhood of a goal in a slot is
  // small, so start close and widen each round.
  const StageScope stage(Stage::kGrowAndBridge);
  Growth& growth = growth_[request.robot][request.object];
  if (growth.start.size() != request.start.size() || growth.start != request.start ||
      growth.excluded_grasps != request.excluded_grasps) {
    growth = Growth{request.start, request.excluded_grasps, {}};
  }
  const std::size_t this_round = static_cast<std::size_t>(round);
  if (this_round < growth.rounds.size() &&
      growth.rounds[this_round].first_vertex == graph->vertexCount() &&
      growth.rounds[this_round].rng_before == rng) {
    // Asked before: the same samples and links, in the same order.
    const GrowthRound& kept = growth.rounds[this_round];
    for (const Eigen::VectorXd& q : kept.samples) graph->addVertex(q);
    for (const auto& [a, b] : kept.links) graph->link(a, b);
    rng = kept.rng_after;
    return;
  }
  growth.rounds.resize(this_round);  // what follows a round not replayed is made anew
  GrowthRound made;
  made.rng_before = rng;
  made.first_vertex = graph->vertexCount();
  std::normal_distribution<double> offset(0.0, 0.1 * (1 << round));
  const auto& joints = model.chain.joints();
  std::vector<Eigen::VectorXd> centres = goal_configurations;
  centres.push_back(request.start);
  std::vector<int> added;
  for (const auto& centre : centres) {
    for (int s = 0; s < options_.grow_samples; ++s) {
      Eigen::VectorXd q = centre;
      for (int i = 0; i < q.size(); ++i)
        q[i] = std::clamp(q[i] + offset(rng), joints[i].lower, joints[i].upper);
      if (memo.segment(q, q, kMotionResolution).valid) {
        added.push_back(graph->addVertex(q));
        made.samples.push_back(q);
      }
    }
  }
  auto link = [&](int a, int b) {
    graph->link(a, b);
    made.links.emplace_back(a, b);
  };
  // Each vertex to its nearest grown samples within 1 rad, each pair
  // linked once.
  const GrownSamples grown(*graph, added);
  std::unordered_set<std::uint64_t> linked;
  auto linkNearest = [&](int v) {
    for (const int a :
         grown.nearest(v, static_cast<std::size_t>(std::max(0, options_.grow_neighbours)))) {
      const std::uint64_t pair = (static_cast<std::uint64_t>(std::min(v, a)) << 32) |
                                 static_cast<std::uint32_t>(std::max(v, a));
      if (linked.insert(pair).second) link(v, a);
    }
  };
  for (int a : added) {
    for (int v : map.nearest(graph->vertex(a), options_.start_neighbours)) link(a, v);
    linkNearest(a);
  }
  for (int anchor : anchors) linkNearest(anchor);
  made.rng_after = rng;
  growth.rounds.push_back(std::move(made));
}

}  // namespace reachgraph
