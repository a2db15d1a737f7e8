#pragma once

// Scenes and files the benchmarks share; header-only, benchmarks only.

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "planning/scene/scene_object.h"

namespace reachgraph::bench {

/// A removable cylinder (r 3 cm, h 12 cm) standing on the table at (x, y).
inline SceneObject standingCylinder(const std::string& id, double x, double y) {
  SceneObject object;
  object.id = id;
  object.shape = Cylinder{0.03, 0.12};
  object.X_WO = makePose(Eigen::Vector3d(x, y, 0.06));
  return object;
}

/// `count` standing cylinders (r 3 cm, h 12 cm) uniform over a rectangle of
/// the table, named C0, C1, ...; overlaps are allowed, as in real clutter.
inline std::vector<SceneObject> randomClutter(int count, std::mt19937_64& rng, double x_min,
                                              double x_max, double y_half_width) {
  std::uniform_real_distribution<double> x(x_min, x_max), y(-y_half_width, y_half_width);
  std::vector<SceneObject> objects;
  for (int i = 0; i < count; ++i) {
    // y is drawn first: the order GCC gave the arguments of the call this
    // was once, so the benchmark scenes stay the ones measured before.
    const double at_y = y(rng);
    const double at_x = x(rng);
    objects.push_back(standingCylinder("C" + std::to_string(i), at_x, at_y));
  }
  return objects;
}

/// The same without overlaps, as objects stand on a real table: centres at
/// least `spacing` apart (rejection sampling; fewer objects if the area is full).
inline std::vector<SceneObject> spacedClutter(int count, std::mt19937_64& rng, double x_min,
                                              double x_max, double y_half_width, double spacing) {
  std::uniform_real_distribution<double> x(x_min, x_max), y(-y_half_width, y_half_width);
  std::vector<SceneObject> objects;
  for (int tries = 0; static_cast<int>(objects.size()) < count && tries < 100 * count; ++tries) {
    const Eigen::Vector3d at(x(rng), y(rng), 0.06);
    bool clear = true;
    for (const SceneObject& other : objects)
      clear = clear && (other.X_WO.translation() - at).head<2>().norm() >= spacing;
    if (!clear) continue;
    objects.push_back(standingCylinder("C" + std::to_string(objects.size()), at.x(), at.y()));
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
