#pragma once

#include <chrono>

namespace reachgraph::detail {

/// Seconds of the steady clock since `start`: what the planners report as time spent.
inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace reachgraph::detail
