#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planning/robot/cell.h"

namespace reachgraph {

/// Names of the cells compiled into the program ("dual_ur5").
std::vector<std::string> builtinCellNames();

/// The built-in cell with this name, built once and shared; nullptr if unknown.
std::shared_ptr<const Cell> builtinCell(const std::string& name);

/// The URDF text of one UR5 arm with its hand, as the dual_ur5 cell uses it:
/// base link "base_link", flange "tool0", TCP "tcp". Exposed for tests and for
/// users who want to start an inline cell from it.
std::string ur5Urdf(const std::string& prefix = "");

}  // namespace reachgraph
