#include "planning/detail/helper_thread.h"

namespace reachgraph::detail {

namespace {

// Runs `work`; what it threw, or nullptr.
std::exception_ptr thrownBy(const std::function<void()>& work) {
  try {
    work();
  } catch (...) {
    return std::current_exception();
  }
  return nullptr;
}

}  // namespace

HelperThread::HelperThread() : thread_([this] { loop(); }) {}

HelperThread::~HelperThread() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void HelperThread::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return stopping_ || (task_ && !done_); });
    if (stopping_) return;
    const std::function<void()>& task = *task_;
    lock.unlock();
    const std::exception_ptr thrown = thrownBy(task);
    lock.lock();
    thrown_ = thrown;
    done_ = true;
    changed_.notify_all();
  }
}

void HelperThread::runBeside(const std::function<void()>& task, const std::function<void()>& here,
                             Stage waiting) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    done_ = false;
    thrown_ = nullptr;
  }
  changed_.notify_all();
  const std::exception_ptr thrown_here = thrownBy(here);
  std::exception_ptr thrown_there;
  {
    const StageScope stage(waiting);
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return done_; });
    task_ = nullptr;
    thrown_there = thrown_;
  }
  if (thrown_here) std::rethrow_exception(thrown_here);
  if (thrown_there) std::rethrow_exception(thrown_there);
}

}  // namespace reachgraph::detail
