#pragma once

#include <string_view>

#include "planning/geometry/mesh_loader.h"

namespace reachgraph::detail {

/// Reads triangles from mesh bytes with assimp, in this process: no limit of
/// time or memory holds here, so only the sandbox of loadMesh (or a fuzzer)
/// calls it. Stops with MeshError as soon as the mesh passes the vertex or
/// triangle counts of `limits`, or holds no triangles.
TriangleMesh importMeshBytes(std::string_view bytes, MeshFormat format, const MeshLimits& limits);

/// "stl", "obj", "ply" or "dae".
const char* meshExtension(MeshFormat format);

}  // namespace reachgraph::detail
