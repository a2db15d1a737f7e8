// The mesh loader: the first byte picks the format, the rest are the file.
// Any bytes give checked triangles or a MeshError; the importer's own
// crashes and loops stay in its child process. Tight limits keep each input
// short.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "planning/geometry/mesh_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const reachgraph::MeshFormat formats[] = {
      reachgraph::MeshFormat::kStl, reachgraph::MeshFormat::kObj, reachgraph::MeshFormat::kPly,
      reachgraph::MeshFormat::kCollada};
  const reachgraph::MeshFormat format = formats[data[0] % 4];
  reachgraph::MeshLimits limits;
  limits.cpu_seconds = 1.0;
  limits.wall_seconds = 2.0;
  limits.max_vertices = 20000;
  limits.max_triangles = 20000;
  try {
    const reachgraph::Mesh mesh = reachgraph::loadMesh(
        std::string_view(reinterpret_cast<const char*>(data) + 1, size - 1), format, 1.0, limits);
    for (const auto& triangle : mesh.triangles->triangles)
      for (const int index : triangle)
        if (index < 0 || static_cast<std::size_t>(index) >= mesh.triangles->vertices.size())
          __builtin_trap();
  } catch (const reachgraph::MeshError&) {
  }
  return 0;
}
