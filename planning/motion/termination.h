#pragma once

#include <atomic>
#include <chrono>
#include <optional>

namespace reachgraph {

/// When a long call must stop: a deadline, a cancel flag, both or neither.
/// A job's time limit and its cancel request combine into one of these
/// (cancellation as a value, as OMPL's PlannerTerminationCondition).
class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never stops.
  Termination() = default;

  /// Stops `seconds` from now.
  static Termination after(double seconds) {
    Termination termination;
    termination.deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                               std::chrono::duration<double>(seconds));
    return termination;
  }

  /// The same, also stopping once `*flag` is true. The flag must outlive it.
  Termination withCancelFlag(const std::atomic<bool>* flag) const {
    Termination termination = *this;
    termination.cancel_ = flag;
    return termination;
  }

  bool shouldStop() const {
    if (cancel_ && cancel_->load(std::memory_order_relaxed)) return true;
    return deadline_ && Clock::now() >= *deadline_;
  }

  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }

  /// Seconds left, or a large number without a deadline.
  double secondsLeft() const {
    if (!deadline_) return 1e9;
    return std::chrono::duration<double>(*deadline_ - Clock::now()).count();
  }

 private:
  std::optional<Clock::time_point> deadline_;
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace reachgraph
