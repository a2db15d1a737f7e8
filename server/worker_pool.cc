#include "server/worker_pool.h"

#include <algorithm>
#include <chrono>

#include "api/json_text.h"
#include "api/problem.h"

namespace reachgraph::server {

WorkerPool::WorkerPool(JobStore& store, JobRunner runner, int workers, std::size_t capacity)
    : store_(store), runner_(std::move(runner)), capacity_(capacity) {
  for (int i = 0; i < std::max(1, workers); ++i) threads_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  shutdown(0.0);
}

bool WorkerPool::enqueue(const std::string& id, bool over_capacity) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_ || (!over_capacity && queue_.size() >= capacity_)) return false;
    queue_.push_back(id);
  }
  wake_.notify_one();
  return true;
}

bool WorkerPool::cancel(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto running = running_.find(id);
  if (running != running_.end()) {
    running->second->cancelled_by_user = true;
    running->second->cancel = true;  // the planner's termination condition sees it
  } else {
    queue_.erase(std::remove(queue_.begin(), queue_.end(), id), queue_.end());
  }
  const bool changed = store_.cancel(id);
  ++finishes_;
  finished_.notify_all();
  return changed;
}

bool WorkerPool::waitFor(const std::string& id, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(seconds));
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    // A job that finishes between the read below and the wait moves the
    // count on: the wait sees it, instead of sleeping to the deadline.
    const std::uint64_t finishes = finishes_;
    lock.unlock();
    const auto job = store_.get(id);
    lock.lock();
    if (!job) return false;
    if (isFinal(job->status)) return true;
    if (!finished_.wait_until(lock, deadline, [&] { return finishes_ != finishes; })) {
      lock.unlock();
      const auto last = store_.get(id);
      return last && isFinal(last->status);
    }
  }
}

std::size_t WorkerPool::depth() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.size();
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
    queue_.clear();  // still queued in the store: the next start runs them
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(std::max(0.0, grace_seconds)));
    while (!running_.empty() && finished_.wait_until(lock, deadline) != std::cv_status::timeout) {
    }
    for (auto& [id, running] : running_) {
      running->stopped_by_shutdown = true;
      running->cancel = true;
    }
  }
  wake_.notify_all();
  for (std::thread& thread : threads_) thread.join();
  threads_.clear();
}

void WorkerPool::work() {
  while (true) {
    std::string id;
    std::shared_ptr<Running> running;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      id = queue_.front();
      queue_.pop_front();
      running = std::make_shared<Running>();
      running_[id] = running;
    }
    std::optional<JobRecord> job;
    if (store_.markRunning(id)) job = store_.get(id);
    if (job) {
      JobOutcome outcome;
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
      std::lock_guard<std::mutex> lock(mutex_);
      if (running->stopped_by_shutdown && !running->cancelled_by_user) {
        store_.requeue(id);
      } else if (!running->cancelled_by_user) {
        store_.markFinished(
            id,
            outcome.status == JobStatus::kSucceeded ? JobStatus::kSucceeded : JobStatus::kFailed,
            outcome.result_json, outcome.error_json);
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      running_.erase(id);
      ++finishes_;
    }
    finished_.notify_all();
  }
}

}  // namespace reachgraph::server
