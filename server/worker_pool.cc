#include "server/worker_pool.h"

#include <algorithm>
#include <chrono>
#include <unistd.h>

#include "api/json_text.h"
#include "api/problem.h"

namespace reachgraph::server {

namespace {

std::string madeUpOwner() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return std::string(host) + "-" + std::to_string(getpid()) + "-" + newJobId().substr(0, 8);
}

}  // namespace

WorkerPool::WorkerPool(JobStore& store, JobRunner runner, int workers, std::size_t capacity,
                       WorkerOptions options)
    : store_(store),
      runner_(std::move(runner)),
      capacity_(capacity),
      workers_(std::max(1, workers)),
      options_(std::move(options)) {
  if (options_.owner.empty()) options_.owner = madeUpOwner();
  store_.changes().setListener(
      [this](const std::string& id, std::optional<JobStatus> status) { heard(id, status); });
  for (int i = 0; i < workers_; ++i) threads_.emplace_back([this] { work(); });
  lease_keeper_ = std::thread([this] { keepLeases(); });
}

WorkerPool::~WorkerPool() {
  shutdown(0.0);
}

void WorkerPool::heard(const std::string& id, std::optional<JobStatus> status) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (id.empty() || status == JobStatus::kQueued) {
    ++wakes_;
    wake_.notify_all();
  }
  if (status == JobStatus::kCancelled) {
    const auto running = running_.find(id);
    if (running != running_.end()) {
      running->second->cancelled_by_user = true;
      running->second->cancel = true;  // the planner's termination condition sees it
    }
  }
}

bool WorkerPool::cancel(const std::string& id) {
  const bool changed = store_.cancel(id);
  // The feed tells this pool too, but perhaps later (through the database).
  if (changed) heard(id, JobStatus::kCancelled);
  return changed;
}

bool WorkerPool::waitFor(const std::string& id, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(seconds));
  JobChangeFeed& changes = store_.changes();
  while (true) {
    // A job that finishes between the read below and the wait moves the
    // count on: the wait sees it, instead of sleeping to the deadline.
    const std::uint64_t seen = changes.count();
    const auto job = store_.get(id);
    if (!job) return false;
    if (isFinal(job->status)) return true;
    if (!changes.waitPast(seen, deadline)) {
      const auto last = store_.get(id);
      return last && isFinal(last->status);
    }
  }
}

void WorkerPool::holdClaims(bool hold) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    holding_ = hold;
    ++wakes_;
  }
  wake_.notify_all();
}

int WorkerPool::running() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(running_.size());
}

void WorkerPool::shutdown(double grace_seconds) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (stopping_ && threads_.empty()) return;
    stopping_ = true;
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(std::max(0.0, grace_seconds)));
    while (!running_.empty() && idle_.wait_until(lock, deadline) != std::cv_status::timeout) {
    }
    for (auto& [id, running] : running_) {
      running->stopped_by_shutdown = true;
      running->cancel = true;
    }
  }
  wake_.notify_all();
  for (std::thread& thread : threads_) thread.join();
  threads_.clear();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    leases_stopping_ = true;
  }
  stop_leases_.notify_all();
  if (lease_keeper_.joinable()) lease_keeper_.join();
  store_.changes().setListener({});
}

void WorkerPool::work() {
  while (true) {
    std::uint64_t wakes = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !holding_; });
      if (stopping_) return;
      wakes = wakes_;  // before the claim: a job queued after it still wakes this worker
    }
    std::optional<JobRecord> job;
    try {
      job = store_.claim(options_.owner, options_.lease);
    } catch (const StoreError&) {
      // The database is away: look again soon (the wait below is bounded).
    }
    if (!job) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, options_.idle_poll, [&] { return stopping_ || wakes_ != wakes; });
      continue;
    }
    auto running = std::make_shared<Running>();
    running->token = job->lease_token;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      running->stopped_by_shutdown = stopping_.load();
      running->cancel = stopping_.load();
      running_[job->id] = running;
    }
    JobOutcome outcome;
    if (!running->stopped_by_shutdown) {
      try {
        outcome = runner_(*job, &running->cancel);
      } catch (const std::exception&) {
        // The detail stays generic: exception text is for the log, not clients.
        outcome = {
            JobStatus::kFailed, "",
            api::jsonText(api::problemDocument(
                "internal", "Internal error", 500,
                "the planner failed on this job; its seed and request digest reproduce it"))};
      }
    }
    writeOutcome(*job, *running, outcome);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      running_.erase(job->id);
    }
    idle_.notify_all();
  }
}

void WorkerPool::writeOutcome(const JobRecord& job, const Running& running,
                              const JobOutcome& outcome) {
  bool cancelled = false, shutting_down = false, lost = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cancelled = running.cancelled_by_user;
    shutting_down = running.stopped_by_shutdown;
    lost = running.lease_lost;
  }
  if (cancelled) return;  // the store has it cancelled already
  const JobStatus status =
      outcome.status == JobStatus::kSucceeded ? JobStatus::kSucceeded : JobStatus::kFailed;
  // While the database is away, try again for as long as the lease would
  // hold: past it, the job is another worker's to run.
  const auto give_up = std::chrono::steady_clock::now() + options_.lease;
  while (true) {
    try {
      if (shutting_down && !lost) {
        store_.release(job.id, running.token);
        return;
      }
      const bool stored = !lost && store_.finish(job.id, running.token, status, outcome.result_json,
                                                 outcome.error_json);
      if (options_.on_result) options_.on_result(job, status, stored);
      return;
    } catch (const StoreError&) {
      if (std::chrono::steady_clock::now() > give_up) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }
}

void WorkerPool::keepLeases() {
  const auto every = std::max(std::chrono::milliseconds(10), options_.lease / 3);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_leases_.wait_for(lock, every, [this] { return leases_stopping_; })) {
    std::vector<std::pair<std::string, std::shared_ptr<Running>>> held(running_.begin(),
                                                                       running_.end());
    lock.unlock();
    for (const auto& [id, running] : held) {
      try {
        if (store_.renew(id, running->token, options_.lease)) continue;
        // Cancelled, or lapsed and taken back: either way no longer ours to write.
        std::lock_guard<std::mutex> guard(mutex_);
        running->lease_lost = true;
        running->cancel = true;
      } catch (const StoreError&) {
        // The database is away; the lease may lapse, and then the token fences us.
      }
    }
    try {
      store_.requeueExpired(options_.max_attempts);
    } catch (const StoreError&) {
    }
    lock.lock();
  }
}

}  // namespace reachgraph::server
