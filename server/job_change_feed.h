#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "server/job_status.h"

namespace reachgraph::server {

/// The changes of jobs' statuses a store has seen, as a count that waiters
/// watch and one listener that hears each change: its own writes (SQLite)
/// or the database's notifications of every process's (PostgreSQL).
class JobChangeFeed {
 public:
  /// Called for each change, outside every lock of the store; an empty id
  /// means "anything may have changed" (notifications were missed).
  using Listener = std::function<void(const std::string& id, std::optional<JobStatus> status)>;

  /// Changes seen so far: read it, look at the store, then waitPast it.
  std::uint64_t count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }
  /// Waits until the count is past `seen` or `deadline` comes; true if it moved.
  bool waitPast(std::uint64_t seen, std::chrono::steady_clock::time_point deadline) const {
    std::unique_lock<std::mutex> lock(mutex_);
    return moved_.wait_until(lock, deadline, [&] { return count_ != seen; });
  }
  /// The one listener (the worker pool); an empty function removes it.
  void setListener(Listener listener) {
    std::lock_guard<std::mutex> lock(listener_mutex_);
    listener_ = std::move(listener);
  }
  /// Counts a change and tells the listener; the stores call it.
  void publish(const std::string& id, std::optional<JobStatus> status) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++count_;
    }
    moved_.notify_all();
    std::lock_guard<std::mutex> lock(listener_mutex_);
    if (listener_) listener_(id, status);
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable moved_;
  std::uint64_t count_ = 0;
  std::mutex listener_mutex_;  // held while the listener runs: setListener({}) waits it out
  Listener listener_;
};

}  // namespace reachgraph::server
