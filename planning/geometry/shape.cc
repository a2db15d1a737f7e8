#include "planning/geometry/shape.h"

#include "planning/detail/overloaded.h"

namespace reachgraph {

std::string shapeTypeName(const Shape& shape) {
  return std::visit(detail::Overloaded{[](const Cylinder&) { return std::string("cylinder"); },
                                       [](const Box&) { return std::string("box"); },
                                       [](const Sphere&) { return std::string("sphere"); },
                                       [](const Mesh&) { return std::string("mesh"); }},
                    shape);
}

Eigen::Vector3d localHalfExtents(const Shape& shape) {
  return std::visit(
      detail::Overloaded{
          [](const Cylinder& c) { return Eigen::Vector3d(c.radius, c.radius, c.height / 2); },
          [](const Box& b) { return Eigen::Vector3d(b.size / 2); },
          [](const Sphere& s) { return Eigen::Vector3d::Constant(s.radius).eval(); },
          [](const Mesh& m) {
            Eigen::Vector3d extent = Eigen::Vector3d::Zero();
            if (m.triangles) {
              for (const auto& v : m.triangles->vertices) extent = extent.cwiseMax(v.cwiseAbs());
            }
            return extent;
          }},
      shape);
}

}  // namespace reachgraph
