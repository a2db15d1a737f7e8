#include "planning/motion/roadmap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <list>
#include <map>
#include <mutex>
#include <random>
#include <set>

// OMPL 1.5's GNAT header uses std::cout without including <iostream>.
#include <iostream>

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

#include "planning/detail/digest_builder.h"
#include "planning/robot/robot_digest.h"

namespace reachgraph {

Digest256 roadmapDigest(const RobotModel& model, const std::vector<const SceneObject*>& fixed) {
  detail::DigestBuilder hash;
  hash.add(robotDigest(model));
  hash.add(model.X_WB);
  for (const SceneObject* object : fixed) {
    hash.add(object->id);
    hash.add(object->X_WO);
    hash.add(object->shape);
  }
  return hash.value();
}

std::shared_ptr<Roadmap> Roadmap::build(const CollisionWorld& world, int robot, const RobotModel& model,
                                        const RoadmapOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  auto roadmap = std::shared_ptr<Roadmap>(new Roadmap());
  const int dof = model.chain.dof();
  std::mt19937_64 rng(options.seed);
  std::vector<std::uniform_real_distribution<double>> uniform;
  for (const auto& joint : model.chain.joints()) {
    uniform.emplace_back(std::max(joint.lower, -M_PI), std::min(joint.upper, M_PI));
  }
  // Fixed geometry only: a present set with no removable object in it.
  const ObjectSet none(world.objectCount());
  RobotCheckOptions check;
  check.present = &none;
  const int max_attempts = options.vertices * 200;
  for (int attempt = 0; attempt < max_attempts && roadmap->vertexCount() < options.vertices; ++attempt) {
    Eigen::VectorXd q(dof);
    for (int i = 0; i < dof; ++i) q[i] = uniform[i](rng);
    if (world.checkRobot(robot, q, check).valid()) roadmap->vertices_.push_back(q);
  }

  for (int i = 0; i < dof; ++i)
    for (const Eigen::VectorXd& q : roadmap->vertices_) roadmap->packed_.push_back(q[i]);

  ompl::NearestNeighborsGNATNoThreadSafety<int> nn;
  const auto& vertices = roadmap->vertices_;
  nn.setDistanceFunction([&vertices](const int& a, const int& b) { return (vertices[a] - vertices[b]).norm(); });
  roadmap->adjacency_.resize(vertices.size());
  std::set<std::pair<int, int>> linked;
  std::vector<int> found;
  for (int v = 0; v < roadmap->vertexCount(); ++v) {
    if (v > 0) {
      nn.nearestK(v, options.neighbours, found);
      for (int w : found) {
        if (!linked.emplace(std::min(v, w), std::max(v, w)).second) continue;
        const double length = (vertices[v] - vertices[w]).norm();
        roadmap->adjacency_[v].push_back(RoadmapEdge{w, roadmap->edge_count_, length});
        roadmap->adjacency_[w].push_back(RoadmapEdge{v, roadmap->edge_count_, length});
        ++roadmap->edge_count_;
      }
    }
    nn.add(v);
  }
  // Later vertices only looked back: let earlier ones look forward as well.
  for (int v = 0; v < roadmap->vertexCount(); ++v) {
    nn.nearestK(v, options.neighbours + 1, found);
    for (int w : found) {
      if (w == v || !linked.emplace(std::min(v, w), std::max(v, w)).second) continue;
      const double length = (vertices[v] - vertices[w]).norm();
      roadmap->adjacency_[v].push_back(RoadmapEdge{w, roadmap->edge_count_, length});
      roadmap->adjacency_[w].push_back(RoadmapEdge{v, roadmap->edge_count_, length});
      ++roadmap->edge_count_;
    }
  }
  // A table of an object holds blocks of 4 KiB as its segments are swept:
  // some 20-60 KiB for a table's objects here; 512 objects, tens of MiB.
  roadmap->object_contacts_ =
      std::make_unique<ObjectContactCache>(roadmap->vertexCount(), roadmap->edge_count_, 512);
  roadmap->edge_state_ = std::make_unique<std::atomic<std::int8_t>[]>(roadmap->edge_count_);
  for (int e = 0; e < roadmap->edge_count_; ++e) roadmap->edge_state_[e].store(0);
  roadmap->build_seconds_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return roadmap;
}

std::vector<int> Roadmap::nearest(const Eigen::VectorXd& q, int count) const {
  // A linear scan: the distances first, then the best k kept in a heap,
  // which the scan seldom touches once it holds k near ones.
  const int dof = static_cast<int>(q.size());
  const int n = vertexCount();
  const int k = std::min(count, n);
  if (k <= 0) return {};
  thread_local std::vector<double> distances;
  distances.resize(n);
  // Eight vertices at a time, their sums held in registers across the joints.
  constexpr int kBlock = 8;
  int v0 = 0;
  for (; v0 + kBlock <= n; v0 += kBlock) {
    double sum[kBlock] = {};
    for (int i = 0; i < dof; ++i) {
      const double qi = q[i];
      const double* x = packed_.data() + static_cast<std::size_t>(i) * n + v0;
      for (int j = 0; j < kBlock; ++j) sum[j] += (x[j] - qi) * (x[j] - qi);
    }
    for (int j = 0; j < kBlock; ++j) distances[v0 + j] = sum[j];
  }
  for (int v = v0; v < n; ++v) {
    double sum = 0.0;
    for (int i = 0; i < dof; ++i) {
      const double t = packed_[static_cast<std::size_t>(i) * n + v] - q[i];
      sum += t * t;
    }
    distances[v] = sum;
  }
  std::vector<std::pair<double, int>> best;  // a max-heap on distance
  best.reserve(k + 1);
  for (int v = 0; v < k; ++v) best.emplace_back(distances[v], v);
  std::make_heap(best.begin(), best.end());
  // Later vertices have larger indices: one ties the worst kept only by
  // being no nearer, and is not taken.
  double worst = best.front().first;
  for (int v = k; v < n; ++v) {
    if (!(distances[v] < worst)) continue;
    std::pop_heap(best.begin(), best.end());
    best.back() = {distances[v], v};
    std::push_heap(best.begin(), best.end());
    worst = best.front().first;
  }
  std::sort_heap(best.begin(), best.end());
  std::vector<int> out;
  for (const auto& [distance, v] : best) out.push_back(v);
  return out;
}

std::size_t Roadmap::memoryBytes() const {
  std::size_t bytes = sizeof(*this);
  for (const auto& v : vertices_) bytes += sizeof(v) + v.size() * sizeof(double);
  bytes += packed_.capacity() * sizeof(double);
  for (const auto& edges : adjacency_) bytes += sizeof(edges) + edges.capacity() * sizeof(RoadmapEdge);
  return bytes + edge_count_;
}

std::shared_ptr<const Roadmap> cachedRoadmap(const Digest256& digest, const CollisionWorld& world, int robot,
                                             const RobotModel& model, const RoadmapOptions& options, bool* built) {
  constexpr std::size_t kCapacity = 16;
  static std::mutex mutex;
  static std::list<std::pair<Digest256, std::shared_ptr<const Roadmap>>> recent;  // most recent first
  detail::DigestBuilder key;
  key.add(digest);
  key.add(static_cast<double>(options.vertices));
  key.add(static_cast<double>(options.neighbours));
  key.add(options.seed);
  const Digest256 wanted = key.value();
  std::lock_guard<std::mutex> lock(mutex);
  for (auto it = recent.begin(); it != recent.end(); ++it) {
    if (it->first == wanted) {
      recent.splice(recent.begin(), recent, it);
      if (built) *built = false;
      return recent.front().second;
    }
  }
  // Built under the lock: two requests for a new cell wait for one build.
  auto roadmap = Roadmap::build(world, robot, model, options);
  recent.emplace_front(wanted, roadmap);
  if (recent.size() > kCapacity) recent.pop_back();
  if (built) *built = true;
  return roadmap;
}

}  // namespace reachgraph
