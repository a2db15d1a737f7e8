#include "api/scene_json.h"

#include <cmath>
#include <variant>

#include "planning/detail/overloaded.h"

namespace reachgraph::api {

nlohmann::json numberJson(double value) {
  if (!std::isfinite(value)) return nullptr;
  // -0.0 would print as "-0.0": the same pose must print the same bytes.
  return value == 0.0 ? 0.0 : value;
}

nlohmann::json vectorJson(const Eigen::VectorXd& values) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < values.size(); ++i) out.push_back(numberJson(values[i]));
  return out;
}

nlohmann::json poseJson(const Pose& X) {
  Eigen::Quaterniond q(X.linear());
  // q and -q are the same rotation; pick one so output is deterministic.
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d p = X.translation();
  return {
      {"position", {{"x", numberJson(p.x())}, {"y", numberJson(p.y())}, {"z", numberJson(p.z())}}},
      {"orientation",
       {{"x", numberJson(q.x())},
        {"y", numberJson(q.y())},
        {"z", numberJson(q.z())},
        {"w", numberJson(q.w())}}},
  };
}

nlohmann::json shapeJson(const Shape& shape) {
  return std::visit(
      reachgraph::detail::Overloaded{
          [](const Cylinder& c) -> nlohmann::json {
            return {{"type", "cylinder"},
                    {"radius", numberJson(c.radius)},
                    {"height", numberJson(c.height)}};
          },
          [](const Box& b) -> nlohmann::json {
            return {
                {"type", "box"},
                {"size", {numberJson(b.size.x()), numberJson(b.size.y()), numberJson(b.size.z())}}};
          },
          [](const Sphere& s) -> nlohmann::json {
            return {{"type", "sphere"}, {"radius", numberJson(s.radius)}};
          },
          [](const Mesh& m) -> nlohmann::json {
            // The bytes are not written back: they can be megabytes, and the request has them.
            const std::size_t vertices = m.triangles ? m.triangles->vertices.size() : 0;
            const std::size_t triangles = m.triangles ? m.triangles->triangles.size() : 0;
            return {{"type", "mesh"}, {"vertex_count", vertices}, {"triangle_count", triangles}};
          },
      },
      shape);
}

nlohmann::json objectJson(const SceneObject& object) {
  nlohmann::json grasps = "auto";
  if (object.grasps) {
    grasps = nlohmann::json::array();
    for (const Grasp& grasp : *object.grasps) grasps.push_back({{"pose", poseJson(grasp.X_OG)}});
  }
  return {
      {"id", object.id},
      {"movable", object.movable},
      {"shape", shapeJson(object.shape)},
      {"pose", poseJson(object.X_WO)},
      {"grasps", std::move(grasps)},
  };
}

}  // namespace reachgraph::api
