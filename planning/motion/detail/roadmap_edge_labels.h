#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "planning/geometry/object_set.h"

namespace reachgraph::detail {

/// What a query knows of an edge's label so far.
enum class LabelState : char {
  kUnknown,       ///< not derived yet this query
  kCoarse,        ///< from its ends' contacts: a lower bound
  kApproachOnly,  ///< a goal's last edge, its approach swept and its lift not yet: a lower bound
  kFine,          ///< from its sweeps: exact
};

/// What the label search's inner loop needs of a roadmap edge's label,
/// kept in a byte beside it.
enum class EdgeShape : char {
  kUnknown,            ///< read the label
  kNoObjects,          ///< may be crossed, touching nothing
  kSomeObjects,        ///< may be crossed, touching its label's objects
  kCrossingForbidden,  ///< may not be crossed
};

struct EdgeLabel {
  bool valid = false;
  ObjectSet obstacles;
};

/// The labels of a roadmap's edges for one query, kept by the planner for
/// its next: a stamp per edge says which entries the current query wrote,
/// so beginning a query clears nothing, and full labels (an ObjectSet each)
/// are held only for the edges a query touches, in slots reused by the
/// next. Made new for each query, an ObjectSet per edge cost more than the
/// label search in the experiment scenes, most of it page faults.
class RoadmapEdgeLabels {
 public:
  void begin(int edges) {
    if (static_cast<int>(stamps_.size()) != edges) {
      stamps_.assign(static_cast<std::size_t>(edges), 0);
      states_.assign(static_cast<std::size_t>(edges), LabelState::kUnknown);
      shapes_.assign(static_cast<std::size_t>(edges), EdgeShape::kUnknown);
      slots_.assign(static_cast<std::size_t>(edges), 0);
      stamp_ = 0;
    }
    if (++stamp_ == 0) {  // wrapped: every entry is old again
      std::fill(stamps_.begin(), stamps_.end(), 0);
      stamp_ = 1;
    }
    used_ = 0;
  }
  LabelState state(int id) const {
    return stamps_[id] == stamp_ ? states_[id] : LabelState::kUnknown;
  }
  /// The shape of an edge whose state is known.
  EdgeShape shape(int id) const { return shapes_[id]; }
  void setShape(int id, EdgeShape shape) { shapes_[id] = shape; }
  /// Sets the state; an entry new to this query starts with no shape and
  /// an empty label.
  void setState(int id, LabelState state) {
    touch(id);
    states_[id] = state;
  }
  EdgeLabel& label(int id) {
    touch(id);
    return labels_[slots_[id]];
  }

 private:
  void touch(int id) {
    if (stamps_[id] == stamp_) return;
    stamps_[id] = stamp_;
    states_[id] = LabelState::kUnknown;
    shapes_[id] = EdgeShape::kUnknown;
    if (used_ == labels_.size()) labels_.emplace_back();
    labels_[used_] = EdgeLabel{};
    slots_[id] = static_cast<std::uint32_t>(used_++);
  }

  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> stamps_;
  std::vector<LabelState> states_;
  std::vector<EdgeShape> shapes_;
  std::vector<std::uint32_t> slots_;  // where the label of an edge touched this query is
  std::deque<EdgeLabel> labels_;      // a deque: a label's address holds while more are made
  std::size_t used_ = 0;
};

}  // namespace reachgraph::detail
