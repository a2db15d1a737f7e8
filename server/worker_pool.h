#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/job_store.h"

namespace reachgraph::server {

/// What running one job gives: kSucceeded with a result document or
/// kFailed with a problem document.
struct JobOutcome {
  JobStatus status = JobStatus::kFailed;
  std::string result_json;
  std::string error_json;
};

/// Runs one job; must return soon after `*cancel` turns true.
using JobRunner = std::function<JobOutcome(const JobRecord& job, const std::atomic<bool>* cancel)>;

/// Worker threads, apart from the HTTP threads, over a bounded queue of
/// jobs already stored: the queue only holds ids, the store holds the jobs,
/// so nothing accepted lives only in memory.
class WorkerPool {
 public:
  WorkerPool(JobStore& store, JobRunner runner, int workers, std::size_t capacity);
  /// Stops at once: running jobs are cancelled and go back to the queue.
  ~WorkerPool();

  /// Queues a stored job; false when the queue is full (the caller answers
  /// 429). `over_capacity` is for jobs recovered at start: they were
  /// accepted once and must run, however many there are.
  bool enqueue(const std::string& id, bool over_capacity = false);
  /// Cancels a queued or running job (a running one through its flag); false
  /// when the job was not queued or running.
  bool cancel(const std::string& id);
  /// Waits up to `seconds` for the job to reach a final state; true if it did.
  bool waitFor(const std::string& id, double seconds);

  std::size_t depth() const;
  std::size_t capacity() const { return capacity_; }
  int running() const;
  int workers() const { return static_cast<int>(threads_.size()); }
  bool stopping() const { return stopping_.load(); }

  /// Takes no more jobs, lets running ones finish for up to `grace_seconds`,
  /// then cancels the rest and leaves them queued in the store for the next
  /// start; queued jobs stay queued.
  void shutdown(double grace_seconds);

 private:
  struct Running {
    std::atomic<bool> cancel{false};
    bool cancelled_by_user = false;
    bool stopped_by_shutdown = false;
  };

  void work();

  JobStore& store_;
  JobRunner runner_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;      // workers: a job or a stop
  std::condition_variable finished_;  // waiters: some job finished
  std::uint64_t finishes_ = 0;        // jobs finished or cancelled so far
  std::deque<std::string> queue_;
  std::map<std::string, std::shared_ptr<Running>> running_;
  std::atomic<bool> stopping_{false};
  std::vector<std::thread> threads_;
};

}  // namespace reachgraph::server
