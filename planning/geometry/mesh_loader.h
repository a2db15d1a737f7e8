#pragma once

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

/// Reads a triangle mesh from bytes in memory (never a path: the bytes are all
/// the reader sees, so a mesh cannot make us open a file). Vertices are
/// multiplied by `scale`. Throws MeshError when the bytes hold no triangles.
Mesh loadMesh(std::string_view bytes, MeshFormat format, double scale = 1.0);

}  // namespace reachgraph
