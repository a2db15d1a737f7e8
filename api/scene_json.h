#pragma once

#include "planning/geometry/pose.h"
#include "planning/geometry/shape.h"
#include "planning/scene/scene_object.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace reachgraph::api {

/// A number, or null when it is not finite (JSON has no NaN); -0 is written as 0.
nlohmann::json numberJson(double value);

/// A vector as an array of numberJson values.
nlohmann::json vectorJson(const Eigen::VectorXd& values);

/// A pose as the contract writes it: position {x, y, z}, orientation {x, y, z, w} with w >= 0.
nlohmann::json poseJson(const Pose& X);

/// A shape as the request gives it; a mesh as its type with vertex and triangle counts.
nlohmann::json shapeJson(const Shape& shape);

/// An object as a request gives it: id, movable, shape, pose and grasps ("auto" or tip poses).
nlohmann::json objectJson(const SceneObject& object);

}  // namespace reachgraph::api
