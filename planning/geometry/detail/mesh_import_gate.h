#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "planning/detail/lru_cache.h"
#include "planning/detail/sha256.h"
#include "planning/geometry/mesh_loader.h"

namespace reachgraph::detail {

/// What stands between loadMesh and the importer's child processes: the
/// outcome of bytes already imported, and a bound on the children at once.
///
/// A gateway sends the same cell with every request, and a job is read
/// again by its worker: the same bytes come back, and their triangles (or
/// the reason they have none) are kept under their SHA-256, so the child
/// runs once. A client that sends bytes which spin the importer can hold
/// at most `slots` children, so the threads that read requests stay free
/// for everyone else.
class MeshImportGate {
 public:
  using Outcome =
      std::variant<std::shared_ptr<const TriangleMesh>, std::string>;  // triangles or why not
  struct Imported {
    Outcome outcome;
    /// False for an outcome that says more about the machine than about the
    /// bytes (out of clock time, no child could be started): not kept.
    bool keep = true;
  };

  MeshImportGate(std::size_t slots, std::size_t max_cached_bytes);

  /// The outcome for these bytes and limits: from the cache, or by running
  /// `import` in a slot. Throws MeshImporterBusy when no slot frees within
  /// `wait`.
  Outcome outcome(std::string_view bytes, MeshFormat format, const MeshLimits& limits,
                  std::chrono::milliseconds wait, const std::function<Imported()>& import);

  MeshCacheStats stats() const;

  /// The one gate of the process. Process-wide on purpose: its slots bound
  /// the importer children of the whole process (each a fork, its memory
  /// and CPU limited), whoever reads the request, and the outcomes are
  /// facts about bytes, true for every caller.
  static MeshImportGate& shared();

 private:
  struct Key {
    Digest256 digest;
    int format;
    std::size_t max_vertices, max_triangles, memory_bytes;
    double cpu_seconds;
    bool operator==(const Key& other) const;
  };
  struct KeyHash {
    std::size_t operator()(const Key& key) const { return Digest256Hash()(key.digest); }
  };

  std::size_t slots_;
  mutable std::mutex mutex_;
  std::condition_variable slot_freed_;
  std::size_t running_ = 0;
  LruCache<Key, Outcome, KeyHash> cache_;  // cost: bytes of triangles or of the reason
  MeshCacheStats stats_;
};

}  // namespace reachgraph::detail
