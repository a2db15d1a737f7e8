#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace reachgraph::server {

enum class SvgOutcome { kRendered, kUnavailable, kTimedOut };

/// Graphviz's dot turns our own DOT text into SVG. Only our generated text
/// reaches it, never a request, but a large graph can still keep dot busy:
/// it is killed after `limit` or `max_bytes` of output, so an HTTP thread
/// is never held longer. kUnavailable: no dot on the PATH, or it failed.
SvgOutcome renderSvg(const std::string& dot_text, std::string* svg, std::chrono::milliseconds limit,
                     std::size_t max_bytes);

}  // namespace reachgraph::server
