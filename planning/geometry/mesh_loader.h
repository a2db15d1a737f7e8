#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "planning/geometry/shape.h"

namespace reachgraph {

enum class MeshFormat { kStl, kObj, kPly, kCollada };

/// "stl", "obj", "ply" or "dae" to a format; false if the name is none of them.
bool parseMeshFormat(std::string_view name, MeshFormat* format);

/// Thrown when bytes that claim to be a mesh are not one.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown when every importer slot is taken and none freed within the
/// wait the caller allowed: the bytes were not judged, try again later.
class MeshImporterBusy : public MeshError {
 public:
  using MeshError::MeshError;
};

/// What one mesh may cost to read. Mesh bytes come from clients and the
/// importer (assimp 5.2) has a record of endless loops and overflows on
/// malformed files, so the bytes are parsed in a child process that is
/// killed past these limits; the server only ever sees checked triangles.
struct MeshLimits {
  std::size_t max_bytes = 16u << 20;  ///< of the mesh file itself
  std::size_t max_vertices = 250000;
  std::size_t max_triangles = 250000;
  double cpu_seconds = 2.0;                         ///< the child's CPU time
  double wall_seconds = 5.0;                        ///< and its time by the clock
  std::size_t memory_bytes = std::size_t{1} << 30;  ///< address space the child may add
  /// How long to wait for one of the process's importer children when all
  /// are busy; 0 refuses at once (MeshImporterBusy). A thread that reads
  /// requests for many clients passes 0; a worker that owns its job waits.
  double slot_wait_seconds = 60.0;
};

/// The process's importer children at once, and how many bytes of
/// triangles it keeps of meshes already imported.
inline constexpr std::size_t kMeshImportSlots = 2;
inline constexpr std::size_t kMeshCacheBytes = std::size_t{128} << 20;

/// What the outcome cache of loadMesh holds and has done.
struct MeshCacheStats {
  std::size_t entries = 0;
  std::size_t bytes = 0;
  std::uint64_t hits = 0;
  std::uint64_t misses = 0;
  std::uint64_t busy = 0;  ///< imports refused because every slot was taken
};
MeshCacheStats meshCacheStats();

/// Reads a triangle mesh from bytes in memory (never a path: the bytes are all
/// the reader sees, so a mesh cannot make us open a file), in a child process
/// held to `limits`. Vertices are multiplied by `scale`. Throws MeshError when
/// the bytes hold no triangles, pass a limit, or make the importer fail, loop
/// or crash; the message says which; MeshImporterBusy when no child could be
/// had in time. The outcome for the same bytes is kept (by SHA-256) and
/// given again without a child.
Mesh loadMesh(std::string_view bytes, MeshFormat format, double scale = 1.0,
              const MeshLimits& limits = {});

}  // namespace reachgraph
