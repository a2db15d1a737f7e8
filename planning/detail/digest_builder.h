#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>

#include <Eigen/Core>

#include "planning/detail/fnv1a.h"
#include "planning/geometry/pose.h"
#include "planning/geometry/shape.h"

namespace reachgraph::detail {

/// A digest of typed fields, each added with its size so that field
/// boundaries count: "ab" + "c" and "a" + "bc" differ.
class DigestBuilder {
 public:
  void add(const void* data, std::size_t size) { hash_.add(data, size); }
  void add(double value) { hash_.add(&value, sizeof value); }
  void add(std::uint64_t value) { hash_.add(&value, sizeof value); }
  void add(const std::string& text) {
    hash_.add(text);
    add(static_cast<double>(text.size()));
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
  std::uint64_t value() const { return hash_.value(); }

 private:
  Fnv1a hash_;
};

}  // namespace reachgraph::detail
