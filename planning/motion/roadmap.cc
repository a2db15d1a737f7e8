#include "planning/motion/roadmap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <random>
#include <set>
#include <string_view>

// OMPL 1.5's GNAT header uses std::cout without including <iostream>.
#include <iostream>

#include "planning/detail/digest_builder.h"
#include "planning/detail/sha256.h"
#include "planning/robot/robot_digest.h"

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

namespace reachgraph {

namespace {

// What a kept answer (nearest vertices, validity) costs besides its
// numbers: the map's node, the age list's node, the vectors' headers.
constexpr std::size_t kKeptOverhead = 128;

}  // namespace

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

std::shared_ptr<Roadmap> Roadmap::build(const CollisionWorld& world, int robot,
                                        const RobotModel& model, const RoadmapOptions& options) {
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
  for (int attempt = 0; attempt < max_attempts && roadmap->vertexCount() < options.vertices;
       ++attempt) {
    Eigen::VectorXd q(dof);
    for (int i = 0; i < dof; ++i) q[i] = uniform[i](rng);
    if (world.checkRobot(robot, q, check).valid()) roadmap->vertices_.push_back(q);
  }

  ompl::NearestNeighborsGNATNoThreadSafety<int> nn;
  const auto& vertices = roadmap->vertices_;
  nn.setDistanceFunction(
      [&vertices](const int& a, const int& b) { return (vertices[a] - vertices[b]).norm(); });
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
  roadmap->finish();
  roadmap->build_seconds_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return roadmap;
}

std::vector<int> Roadmap::keptNearest(const Eigen::VectorXd& q, int count) const {
  std::vector<double> key(q.data(), q.data() + q.size());
  key.push_back(count);
  {
    std::lock_guard<std::mutex> lock(kept_mutex_);
    if (const std::vector<int>* kept = nearest_kept_.find(key)) return *kept;
  }
  std::vector<int> found = nearest(q, count);
  const std::size_t cost = kKeptOverhead + key.size() * sizeof(double) + found.size() * sizeof(int);
  std::lock_guard<std::mutex> lock(kept_mutex_);
  nearest_kept_.insert(std::move(key), found, cost);
  return found;
}

std::optional<bool> Roadmap::keptValidity(const Eigen::VectorXd& q) const {
  const std::vector<double> key(q.data(), q.data() + q.size());
  std::lock_guard<std::mutex> lock(kept_mutex_);
  if (const bool* kept = validity_kept_.find(key)) return *kept;
  return std::nullopt;
}

void Roadmap::keepValidity(const Eigen::VectorXd& q, bool valid) const {
  std::vector<double> key(q.data(), q.data() + q.size());
  const std::size_t cost = kKeptOverhead + key.size() * sizeof(double);
  std::lock_guard<std::mutex> lock(kept_mutex_);
  validity_kept_.insert(std::move(key), valid, cost);
}

std::size_t Roadmap::keptNearestCount() const {
  std::lock_guard<std::mutex> lock(kept_mutex_);
  return nearest_kept_.size();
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
  out.reserve(best.size());
  for (const auto& [distance, v] : best) out.push_back(v);
  return out;
}

void Roadmap::finish() {
  packed_.clear();
  const int dof = vertices_.empty() ? 0 : static_cast<int>(vertices_.front().size());
  for (int i = 0; i < dof; ++i)
    for (const Eigen::VectorXd& q : vertices_) packed_.push_back(q[i]);
  // A table of an object holds blocks of 4 KiB as its segments are swept:
  // some 20-60 KiB for a table's objects here, at most 220 KB before the
  // cache starts over (ObjectContactCache::kMaxNames); 512 objects.
  object_contacts_ = std::make_unique<ObjectContactCache>(vertexCount(), edge_count_, 512);
  edge_state_ = std::make_unique<std::atomic<std::int8_t>[]>(static_cast<std::size_t>(edge_count_));
  for (int e = 0; e < edge_count_; ++e) edge_state_[e].store(0);
}

namespace {

constexpr char kMagic[] = "reachgraph roadmap 1\n";

template <class T>
void put(std::string* out, const T& value) {
  out->append(reinterpret_cast<const char*>(&value), sizeof value);
}

// Reads a T at *at, moving on; false past the end.
template <class T>
bool take(std::string_view bytes, std::size_t* at, T* value) {
  if (bytes.size() < *at + sizeof(T)) return false;
  std::memcpy(value, bytes.data() + *at, sizeof(T));
  *at += sizeof(T);
  return true;
}

}  // namespace

std::string Roadmap::serialized(const Digest256& key) const {
  std::string out(kMagic);
  out.append(reinterpret_cast<const char*>(key.data()), key.size());
  const std::int32_t dof =
      vertices_.empty() ? 0 : static_cast<std::int32_t>(vertices_.front().size());
  put(&out, dof);
  put(&out, static_cast<std::int32_t>(vertices_.size()));
  put(&out, static_cast<std::int32_t>(edge_count_));
  for (const Eigen::VectorXd& q : vertices_)
    for (int i = 0; i < dof; ++i) put(&out, q[i]);
  for (const auto& edges : adjacency_) {
    put(&out, static_cast<std::int32_t>(edges.size()));
    for (const RoadmapEdge& edge : edges) {
      put(&out, static_cast<std::int32_t>(edge.to));
      put(&out, static_cast<std::int32_t>(edge.id));
      put(&out, edge.length);
    }
  }
  const Digest256 sum = detail::sha256(out);
  out.append(reinterpret_cast<const char*>(sum.data()), sum.size());
  return out;
}

std::shared_ptr<Roadmap> Roadmap::deserialized(const std::string& bytes, const Digest256& key,
                                               int dof) {
  const std::size_t magic = sizeof kMagic - 1;
  if (bytes.size() < magic + 2 * key.size() || bytes.compare(0, magic, kMagic) != 0) return nullptr;
  const std::string_view body(bytes.data(), bytes.size() - key.size());
  if (detail::sha256(body) != [&] {
        Digest256 sum;
        std::memcpy(sum.data(), bytes.data() + body.size(), sum.size());
        return sum;
      }()) {
    return nullptr;
  }
  if (std::memcmp(bytes.data() + magic, key.data(), key.size()) != 0) return nullptr;
  std::size_t at = magic + key.size();
  const std::string_view whole = body;  // the checksum not read as data
  std::int32_t stored_dof = 0, vertices = 0, edges = 0;
  if (!take(whole, &at, &stored_dof) || !take(whole, &at, &vertices) || !take(whole, &at, &edges))
    return nullptr;
  if (stored_dof != dof || vertices < 0 || edges < 0 || vertices > 10000000 || edges > 100000000)
    return nullptr;
  auto roadmap = std::shared_ptr<Roadmap>(new Roadmap());
  roadmap->vertices_.assign(static_cast<std::size_t>(vertices), Eigen::VectorXd(dof));
  for (Eigen::VectorXd& q : roadmap->vertices_) {
    for (int i = 0; i < dof; ++i)
      if (!take(whole, &at, &q[i]) || !std::isfinite(q[i])) return nullptr;
  }
  roadmap->adjacency_.resize(static_cast<std::size_t>(vertices));
  for (auto& list : roadmap->adjacency_) {
    std::int32_t count = 0;
    if (!take(whole, &at, &count) || count < 0 || count > vertices) return nullptr;
    for (std::int32_t k = 0; k < count; ++k) {
      std::int32_t to = 0, id = 0;
      double length = 0.0;
      if (!take(whole, &at, &to) || !take(whole, &at, &id) || !take(whole, &at, &length))
        return nullptr;
      if (to < 0 || to >= vertices || id < 0 || id >= edges || !std::isfinite(length))
        return nullptr;
      list.push_back(RoadmapEdge{to, id, length});
    }
  }
  if (at != whole.size()) return nullptr;
  roadmap->edge_count_ = edges;
  roadmap->finish();
  return roadmap;
}

std::size_t Roadmap::memoryBytes() const {
  std::size_t bytes = sizeof(*this);
  for (const auto& v : vertices_) bytes += sizeof(v) + v.size() * sizeof(double);
  bytes += packed_.capacity() * sizeof(double);
  for (const auto& edges : adjacency_) {
    // Each vector's own bytes, then its elements'.
    // NOLINTNEXTLINE(bugprone-sizeof-container)
    bytes += sizeof(edges) + edges.capacity() * sizeof(RoadmapEdge);
  }
  return bytes + edge_count_;
}

}  // namespace reachgraph
