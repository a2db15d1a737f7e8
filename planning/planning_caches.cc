#include "planning/planning_caches.h"

namespace reachgraph {

PlanningCaches& PlanningCaches::process() {
  static PlanningCaches caches;
  return caches;
}

}  // namespace reachgraph
