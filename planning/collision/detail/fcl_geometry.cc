#include "planning/collision/detail/fcl_geometry.h"

#include <stdexcept>

namespace reachgraph::detail {

std::shared_ptr<fcl::CollisionGeometryd> makeFclGeometry(const Shape& shape) {
  if (const auto* cylinder = std::get_if<Cylinder>(&shape)) {
    return std::make_shared<fcl::Cylinderd>(cylinder->radius, cylinder->height);
  }
  if (const auto* box = std::get_if<Box>(&shape)) {
    return std::make_shared<fcl::Boxd>(box->size);
  }
  if (const auto* sphere = std::get_if<Sphere>(&shape)) {
    return std::make_shared<fcl::Sphered>(sphere->radius);
  }
  const auto& mesh = std::get<Mesh>(shape);
  if (!mesh.triangles || mesh.triangles->triangles.empty()) {
    throw std::invalid_argument("a mesh shape without triangles");
  }
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles->triangles.size());
  for (const auto& t : mesh.triangles->triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(mesh.triangles->vertices, triangles);
  model->endModel();
  return model;
}

}  // namespace reachgraph::detail
