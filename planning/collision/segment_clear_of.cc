// CollisionWorld::segmentClearOf: a proof that a straight joint segment
// keeps the arm off one object, by distances and how far the bodies can
// move between them (a certified bisection), rather than by samples.
#include <algorithm>
#include <utility>
#include <vector>

#include "planning/collision/detail/collision_world_impl.h"
#include "planning/collision/detail/narrow_phase.h"

namespace reachgraph {

using detail::narrowPhase;
using detail::RobotGeometry;
using fcl::CollisionObjectd;

namespace {

// Where body and object are within this of each other by their world
// boxes, the exact distance is asked; farther, the boxes' gap bounds it.
constexpr double kNearGap = 0.03;          // m
constexpr double kDistanceSlack = 1e-6;    // m taken off GJK's distance, which it nears from above
constexpr double kShortestStretch = 1e-4;  // rad: shorter and still unproven counts as touching

}  // namespace

bool CollisionWorld::segmentClearOf(int robot, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                                    int object, long* distances) const {
  if (object < 0 || object >= impl_->object_count || !impl_->removable_by_index[object])
    return true;
  const CollisionObjectd* target = impl_->removable_by_index[object];
  const RobotGeometry& geometry = impl_->robots.at(robot);
  const std::size_t bodies = geometry.bodies.size();
  Impl::PosedCache& cache = impl_->threadCache(robot);
  // Per body, a lower bound on its distance to the target at q; false when
  // a body touches it.
  auto measure = [&](const Eigen::VectorXd& q, std::vector<double>* out) {
    if (distances) ++*distances;
    impl_->poseBodies(robot, q, std::nullopt, &cache);
    out->resize(bodies);
    for (std::size_t b = 0; b < bodies; ++b) {
      const CollisionObjectd& body = cache.bodies[b].object;
      double d = body.getAABB().distance(target->getAABB());
      if (d < kNearGap) {
        if (narrowPhase(&body, target)) return false;
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        fcl::distance(&body, target, request, result);
        d = std::max(0.0, result.min_distance - kDistanceSlack);
      }
      (*out)[b] = d;
    }
    return true;
  };
  struct Stretch {
    Eigen::VectorXd a, b;
    std::vector<double> at_a, at_b;
  };
  std::vector<Stretch> open(1);
  open[0].a = qa;
  open[0].b = qb;
  if (!measure(qa, &open[0].at_a) || !measure(qb, &open[0].at_b)) return false;
  while (!open.empty()) {
    Stretch stretch = std::move(open.back());
    open.pop_back();
    const Eigen::VectorXd step = (stretch.b - stretch.a).cwiseAbs();
    bool proven = true;
    for (std::size_t body = 0; body < bodies && proven; ++body) {
      // No point of the body moves farther than this between the ends; a
      // contact between needs it to cover both ends' distances.
      double travel = 0.0;
      for (int i = 0; i < step.size(); ++i) travel += geometry.reach[body][i] * step[i];
      proven = stretch.at_a[body] + stretch.at_b[body] > travel;
    }
    if (proven) continue;
    if (step.maxCoeff() < kShortestStretch) return false;
    Stretch second;
    second.a = 0.5 * (stretch.a + stretch.b);
    if (!measure(second.a, &second.at_a)) return false;
    second.b = std::move(stretch.b);
    second.at_b = std::move(stretch.at_b);
    stretch.b = second.a;
    stretch.at_b = second.at_a;
    open.push_back(std::move(stretch));
    open.push_back(std::move(second));
  }
  return true;
}

}  // namespace reachgraph
