#pragma once

#include "planning/execution/executable_plan_builder.h"
#include "planning/motion/motion_planner.h"
#include "planning/task/task_planner.h"
#include "planning/verify/plan_checker.h"

namespace reachgraph::api {

/// The contract's words for the planning layer's outcome codes (the
/// `reason` of an unsolved target, a violation's `kind`): planning decides
/// with the enums, and only here do they become text.
const char* reasonName(TargetFailure failure);
const char* reasonName(ExecutionFailure failure);
const char* violationKindName(ViolationKind kind);
const char* searchModeName(SearchMode mode);

}  // namespace reachgraph::api
