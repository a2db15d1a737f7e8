#pragma once

#include <utility>
#include <vector>

#include "planning/robot/robot_model.h"

namespace reachgraph {

/// Pairs of a robot's bodies (indices into model.bodies, first < second)
/// that cannot touch at any joint values, proven rather than sampled: bodies
/// on frames two revolute joints apart, where over a whole turn of both
/// joints, cell by cell of a grid refined where needed, the near body misses
/// the far one grown by how far those joints can move it within the cell.
/// A pair is left out unless every cell is proven clear (within a budget).
/// Adjacent bodies (already allowed) are not listed.
std::vector<std::pair<int, int>> pairsThatNeverTouch(const RobotModel& model);

/// The same, computed once per distinct robot in the process and kept.
std::vector<std::pair<int, int>> cachedPairsThatNeverTouch(const RobotModel& model);

}  // namespace reachgraph
