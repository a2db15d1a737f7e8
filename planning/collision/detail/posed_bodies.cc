// The posed-body cache of CollisionWorld::Impl: per thread and robot, the
// FCL bodies of the arm (and what it holds), posed for the last
// configuration checked. Only transforms and boxes change between checks,
// so a check constructs no FCL object and touches no shared_ptr count.
#include <atomic>
#include <deque>
#include <stdexcept>

#include "planning/collision/detail/collision_world_impl.h"

namespace reachgraph {

using detail::BodyGeometry;
using detail::PosedBody;
using detail::RobotGeometry;
using fcl::CollisionObjectd;

void CollisionWorld::Impl::poseBodies(int robot, const Eigen::VectorXd& q,
                                      const std::optional<HeldObject>& held,
                                      PosedCache* cache) const {
  if (alreadyPosed(robot, q, held, *cache)) return;
  poseFrames(robot, q, held, cache);
  for (std::size_t i = 0; i < cache->bodies.size(); ++i) placeBody(robot, i, cache);
  cache->all_placed = true;
}

bool CollisionWorld::Impl::alreadyPosed(int robot, const Eigen::VectorXd& q,
                                        const std::optional<HeldObject>& held,
                                        const PosedCache& cache) const {
  return cache.all_placed && cache.generation == generation && cache.robot == robot &&
         cache.posedFor(q, held);
}

void CollisionWorld::Impl::placeBody(int robot, std::size_t i, PosedCache* cache) const {
  const RobotGeometry& geometry = robots[robot];
  if (i < geometry.bodies.size()) {
    const BodyGeometry& body = geometry.bodies[i];
    cache->bodies[i].pose(cache->X_WF[body.frame] * body.X_FS);
  } else {
    cache->bodies[i].pose(cache->X_WH);
  }
}

void CollisionWorld::Impl::poseFrames(int robot, const Eigen::VectorXd& q,
                                      const std::optional<HeldObject>& held,
                                      PosedCache* cache) const {
  const RobotGeometry& geometry = robots.at(robot);
  thread_local std::vector<Pose> X_BF;
  geometry.chain.framePoses(q, &X_BF);
  std::vector<PosedBody>& posed = cache->bodies;
  if (cache->generation != generation || cache->robot != robot) {
    posed.clear();
    posed.reserve(geometry.bodies.size() + 1);
    for (const BodyGeometry& body : geometry.bodies) {
      posed.push_back(PosedBody{*body.posed_template, body.is_hand, false, body.frame, {}});
    }
    cache->generation = generation;
    cache->robot = robot;
    cache->held_object = -1;
  }
  const int held_object = held ? held->object : -1;
  if (cache->held_object != held_object) {
    while (posed.size() > geometry.bodies.size()) posed.pop_back();  // last call's held object
    cache->held_object = -1;
  }
  cache->all_placed = false;
  cache->q = q;
  std::vector<Pose>& X_WF = cache->X_WF;
  X_WF.resize(X_BF.size());
  for (std::size_t f = 0; f < X_BF.size(); ++f) X_WF[f] = geometry.X_WB * X_BF[f];
  if (held) {
    if (held->object < 0 || held->object >= object_count)
      throw std::invalid_argument("held object out of range");
    const Pose X_WT = X_WF.back() * geometry.chain.tipOffset();
    // Copied from a template: constructing one would recompute the shared
    // geometry's local box while other threads read it.
    if (cache->held_object != held->object) {
      posed.push_back(
          PosedBody{*held_templates[held->object], false, true, geometry.chain.dof(), {}});
      cache->held_object = held->object;
    }
    cache->X_WH = X_WT * held->X_TO;
    cache->X_TH = held->X_TO;
  }
}

CollisionWorld::Impl::PosedCache& CollisionWorld::Impl::threadCache(int robot) const {
  if (robot < 0 || robot >= static_cast<int>(robots.size()))
    throw std::out_of_range("robot index out of range");
  thread_local std::deque<PosedCache> caches;
  if (caches.size() <= static_cast<std::size_t>(robot))
    caches.resize(static_cast<std::size_t>(robot) + 1);
  return caches[static_cast<std::size_t>(robot)];
}

std::uint64_t CollisionWorld::Impl::nextGeneration() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

}  // namespace reachgraph
