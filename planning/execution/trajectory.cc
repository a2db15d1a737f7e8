#include "planning/execution/trajectory.h"

#include <array>
#include <utility>

namespace reachgraph {

namespace {

constexpr std::array<std::pair<SegmentKind, const char*>, 6> kSegmentNames = {{
    {SegmentKind::kApproach, "approach"},
    {SegmentKind::kGrasp, "grasp"},
    {SegmentKind::kLift, "lift"},
    {SegmentKind::kTransport, "transport"},
    {SegmentKind::kRelease, "release"},
    {SegmentKind::kRetreat, "retreat"},
}};

}  // namespace

const char* segmentKindName(SegmentKind kind) {
  for (const auto& [k, name] : kSegmentNames)
    if (k == kind) return name;
  return "approach";
}

std::optional<SegmentKind> segmentKindFromName(const std::string& name) {
  for (const auto& [k, n] : kSegmentNames)
    if (name == n) return k;
  return std::nullopt;
}

}  // namespace reachgraph
