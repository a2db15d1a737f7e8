#pragma once

#include <string>
#include <vector>

#include "planning/robot/robot_model.h"
#include "planning/scene/scene_object.h"

namespace reachgraph {

/// A robot cell: two arms and the fixed furniture they work over.
struct Cell {
  std::string name;  ///< a built-in cell's name, or "inline"
  std::vector<RobotModel> robots;
  std::vector<SceneObject> fixed;  ///< all with movable == false

  /// The index of the robot with this name, or -1.
  int robotIndex(const std::string& robot_name) const {
    for (std::size_t i = 0; i < robots.size(); ++i)
      if (robots[i].name == robot_name) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace reachgraph
