#include "planning/geometry/detail/mesh_import_gate.h"

#include <tuple>

#include <Eigen/Core>

namespace reachgraph::detail {

namespace {

std::size_t outcomeBytes(const MeshImportGate::Outcome& outcome) {
  if (const auto* mesh = std::get_if<std::shared_ptr<const TriangleMesh>>(&outcome)) {
    return (*mesh)->vertices.size() * sizeof(Eigen::Vector3d) +
           (*mesh)->triangles.size() * sizeof(std::array<int, 3>) + 64;
  }
  return std::get<std::string>(outcome).size() + 64;
}

}  // namespace

bool MeshImportGate::Key::operator==(const Key& other) const {
  return std::tie(digest, format, max_vertices, max_triangles, memory_bytes, cpu_seconds) ==
         std::tie(other.digest, other.format, other.max_vertices, other.max_triangles,
                  other.memory_bytes, other.cpu_seconds);
}

MeshImportGate::MeshImportGate(std::size_t slots, std::size_t max_cached_bytes)
    : slots_(slots), cache_(max_cached_bytes) {}

MeshImportGate& MeshImportGate::shared() {
  static MeshImportGate gate(kMeshImportSlots, kMeshCacheBytes);
  return gate;
}

MeshImportGate::Outcome MeshImportGate::outcome(std::string_view bytes, MeshFormat format,
                                                const MeshLimits& limits,
                                                std::chrono::milliseconds wait,
                                                const std::function<Imported()>& import) {
  const Key key{sha256(bytes),        static_cast<int>(format), limits.max_vertices,
                limits.max_triangles, limits.memory_bytes,      limits.cpu_seconds};
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (const Outcome* kept = cache_.find(key)) {
      ++stats_.hits;
      return *kept;
    }
    if (!slot_freed_.wait_for(lock, wait, [this] { return running_ < slots_; })) {
      ++stats_.busy;
      throw MeshImporterBusy("every mesh importer is busy with other requests; try again shortly");
    }
    ++stats_.misses;
    ++running_;
  }
  struct Release {
    MeshImportGate* gate;
    ~Release() {
      {
        std::lock_guard<std::mutex> lock(gate->mutex_);
        --gate->running_;
      }
      gate->slot_freed_.notify_one();
    }
  } release{this};
  Imported imported = import();
  if (imported.keep) {
    std::lock_guard<std::mutex> lock(mutex_);
    cache_.insert(key, imported.outcome, outcomeBytes(imported.outcome));
  }
  return std::move(imported.outcome);
}

MeshCacheStats MeshImportGate::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  MeshCacheStats stats = stats_;
  stats.entries = cache_.size();
  stats.bytes = cache_.cost();
  return stats;
}

}  // namespace reachgraph::detail
