#pragma once

// Scenes and files the benchmarks share; header-only, benchmarks only.

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "planning/scene/scene_object.h"

namespace reachgraph::bench {

/// `count` standing cylinders (r 3 cm, h 12 cm) uniform over a rectangle of
/// the table, named C0, C1, ...; overlaps are allowed, as in real clutter.
inline std::vector<SceneObject> randomClutter(int count, std::mt19937_64& rng, double x_min, double x_max,
                                              double y_half_width) {
  std::uniform_real_distribution<double> x(x_min, x_max), y(-y_half_width, y_half_width);
  std::vector<SceneObject> objects;
  for (int i = 0; i < count; ++i) {
    SceneObject object;
    object.id = "C" + std::to_string(i);
    object.shape = Cylinder{0.03, 0.12};
    object.X_WO = makePose(Eigen::Vector3d(x(rng), y(rng), 0.06));
    objects.push_back(object);
  }
  return objects;
}

/// The same without overlaps, as objects stand on a real table: centres at
/// least `spacing` apart (rejection sampling; fewer objects if the area is full).
inline std::vector<SceneObject> spacedClutter(int count, std::mt19937_64& rng, double x_min, double x_max,
                                              double y_half_width, double spacing) {
  std::uniform_real_distribution<double> x(x_min, x_max), y(-y_half_width, y_half_width);
  std::vector<SceneObject> objects;
  for (int tries = 0; static_cast<int>(objects.size()) < count && tries < 100 * count; ++tries) {
    const Eigen::Vector3d at(x(rng), y(rng), 0.06);
    bool clear = true;
    for (const SceneObject& other : objects)
      clear = clear && (other.X_WO.translation() - at).head<2>().norm() >= spacing;
    if (!clear) continue;
    SceneObject object;
    object.id = "C" + std::to_string(objects.size());
    object.shape = Cylinder{0.03, 0.12};
    object.X_WO = makePose(at);
    objects.push_back(object);
  }
  return objects;
}

/// A whole file's bytes ("" when it cannot be read).
inline std::string readFile(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream out;
  out << file.rdbuf();
  return out.str();
}

}  // namespace reachgraph::bench
