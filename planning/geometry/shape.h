#pragma once

#include <array>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace reachgraph {

/// A cylinder whose axis is its frame's z axis, with the frame at its centre.
struct Cylinder {
  double radius = 0.0;
  double height = 0.0;
};

/// A box centred on its frame, with edge lengths along x, y and z.
struct Box {
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

/// A sphere centred on its frame.
struct Sphere {
  double radius = 0.0;
};

/// Triangles in the shape's frame, already scaled. Shared because meshes are
/// large and never change once read.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// A mesh shape holds its triangles by shared pointer so copying a scene is cheap.
struct Mesh {
  std::shared_ptr<const TriangleMesh> triangles;
};

using Shape = std::variant<Cylinder, Box, Sphere, Mesh>;

/// "cylinder", "box", "sphere" or "mesh".
std::string shapeTypeName(const Shape& shape);

/// Half-extents of the shape's axis-aligned box in its own frame.
Eigen::Vector3d localHalfExtents(const Shape& shape);

}  // namespace reachgraph
