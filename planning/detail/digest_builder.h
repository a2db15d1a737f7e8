#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>

#include "planning/detail/sha256.h"
#include "planning/geometry/pose.h"
#include "planning/geometry/shape.h"

#include <Eigen/Core>

namespace reachgraph::detail {

/// The SHA-256 digest of typed fields, each added with its size so that
/// field boundaries count: "ab" + "c" and "a" + "bc" differ. The fields are
/// gathered and hashed once, at value().
class DigestBuilder {
 public:
  void add(const void* data, std::size_t size) {
    bytes_.append(static_cast<const char*>(data), size);
  }
  void add(double value) { add(&value, sizeof value); }
  void add(std::uint64_t value) { add(&value, sizeof value); }
  void add(const Digest256& digest) { add(digest.data(), digest.size()); }
  void add(const std::string& text) {
    add(static_cast<std::uint64_t>(text.size()));
    add(text.data(), text.size());
  }
  void add(const Pose& pose) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) add(pose.matrix()(r, c));
  }
  /// A mesh by its every vertex and triangle, a primitive by its type and size.
  void add(const Shape& shape) {
    add(shapeTypeName(shape));
    if (const auto* mesh = std::get_if<Mesh>(&shape)) {
      for (const auto& v : mesh->triangles->vertices) add(v.data(), 3 * sizeof(double));
      for (const auto& t : mesh->triangles->triangles) add(t.data(), 3 * sizeof(int));
    } else {
      const Eigen::Vector3d extent = localHalfExtents(shape);
      add(extent.data(), 3 * sizeof(double));
    }
  }
  Digest256 value() const { return sha256(bytes_); }

 private:
  std::string bytes_;
};

}  // namespace reachgraph::detail
