#pragma once

#include <vector>

#include "planning/motion/detail/search_graph.h"
#include "planning/motion/motion_planner.h"
#include "planning/motion/termination.h"

#include <Eigen/Core>

namespace reachgraph::detail {

// Adds RRT-Connect paths (clear of fixed geometry, never touching the
// target) from the start to the goals nearest it as chains of local
// vertices: completeness where the roadmap has a gap the growth missed.
void bridgeToGoals(SearchGraph& graph, int start, const std::vector<int>& anchors,
                   const std::vector<Eigen::VectorXd>& goals, const MotionRequest& request,
                   const Termination& termination, ContactMemo& memo, const KinematicChain& chain,
                   const RobotCheckOptions& options, MotionResult* result);

}  // namespace reachgraph::detail
