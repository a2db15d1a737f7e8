#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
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

/// How the workers of one process (one replica) hold the jobs they claim.
struct WorkerOptions {
  /// This replica's name in the leases; empty: the host's name, the
  /// process id and a random suffix, new at every start.
  std::string owner;
  /// How long a claim holds unless renewed; renewed every third of it. A
  /// replica that dies costs its jobs this long before another runs them.
  std::chrono::milliseconds lease{15000};
  /// Claims of one job before it fails with attempts-exhausted.
  int max_attempts = 3;
  /// An idle worker looks at the queue this often besides being woken.
  std::chrono::milliseconds idle_poll{1000};
  /// Told of each outcome a worker wrote (`stored`) or could not write
  /// because its lease was no longer its own; for the log.
  std::function<void(const JobRecord& job, JobStatus status, bool stored)> on_result;
};

/// Worker threads, apart from the HTTP threads, that claim jobs from the
/// store's queue (shared by every replica on the database), keep their
/// leases while they plan, and write outcomes fenced by the lease's token:
/// nothing accepted lives only in memory.
class WorkerPool {
 public:
  WorkerPool(JobStore& store, JobRunner runner, int workers, std::size_t capacity,
             WorkerOptions options = {});
  /// Stops at once: running jobs are cancelled and go back to the queue.
  ~WorkerPool();

  /// Cancels a queued or running job, here or on another replica (which
  /// hears it from the store); false when the job was not queued or running.
  bool cancel(const std::string& id);
  /// Waits up to `seconds` for the job to reach a final state, woken by the
  /// store's change feed; true if it did.
  bool waitFor(const std::string& id, double seconds);

  /// Jobs queued in the store: the shared queue's depth. Throws StoreError.
  std::size_t depth() const { return store_.queuedCount(); }
  /// Queued jobs past which submissions are refused (429).
  std::size_t capacity() const { return capacity_; }
  /// Jobs this process's workers are planning.
  int running() const;
  int workers() const { return workers_; }
  bool stopping() const { return stopping_.load(); }
  const std::string& owner() const { return options_.owner; }

  /// Stops (or resumes) taking jobs from the queue, while running ones go
  /// on and the API still answers: a replica being drained, or a test that
  /// needs a job to stay queued.
  void holdClaims(bool hold);

  /// Takes no more jobs, lets running ones finish for up to `grace_seconds`,
  /// then cancels the rest and leaves them queued in the store for the next
  /// start (or another replica); queued jobs stay queued.
  void shutdown(double grace_seconds);

 private:
  struct Running {
    std::int64_t token = 0;
    std::atomic<bool> cancel{false};
    bool cancelled_by_user = false;
    bool stopped_by_shutdown = false;
    bool lease_lost = false;  // the store no longer has it running under our token
  };

  void work();
  // Renews the leases of running jobs and sends lapsed ones back to the queue.
  void keepLeases();
  // The store's change feed: a job queued wakes a worker, a cancel stops one.
  void heard(const std::string& id, std::optional<JobStatus> status);
  // Writes a run's outcome, again while the database is away.
  void writeOutcome(const JobRecord& job, const Running& running, const JobOutcome& outcome);

  JobStore& store_;
  JobRunner runner_;
  std::size_t capacity_;
  int workers_;
  WorkerOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;  // workers: a job queued or a stop
  std::uint64_t wakes_ = 0;       // jobs queued so far, as heard
  std::condition_variable idle_;  // shutdown: a running job ended
  std::condition_variable stop_leases_;
  bool leases_stopping_ = false;
  std::map<std::string, std::shared_ptr<Running>> running_;
  std::atomic<bool> stopping_{false};
  bool holding_ = false;
  std::vector<std::thread> threads_;
  std::thread lease_keeper_;
};

}  // namespace reachgraph::server
