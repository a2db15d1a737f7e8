#pragma once

#include "planning/robot/cell.h"

#include <nlohmann/json.hpp>

namespace reachgraph::api {

/// A cell as `reachgraph cells` and `GET /v1/cells/{name}` print it: its name, each robot's
/// links, joints and limits, base pose, home, disposal pose and collision body counts (and its
/// URDF text when include_urdf), and the fixed objects.
nlohmann::json cellJson(const Cell& cell, bool include_urdf);

/// {"cells": [...]}: every built-in cell, without URDFs.
nlohmann::json cellsJson();

}  // namespace reachgraph::api
