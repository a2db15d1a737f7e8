#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "planning/stage_times.h"

namespace reachgraph::detail {

/// One thread kept for work run beside the caller's, a task at a time. A
/// task that comes often (an arm's questions at each node of a task graph)
/// then pays neither a thread's start nor the first growth of its
/// thread_local buffers each time.
class HelperThread {
 public:
  HelperThread();
  ~HelperThread();  ///< waits for nothing: runBeside has returned before
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

  /// Runs `task` on the helper while `here` runs on the calling thread, and
  /// returns once both are done, rethrowing what either threw (`here`'s
  /// first). The calling thread's wait for the helper goes to `waiting`.
  void runBeside(const std::function<void()>& task, const std::function<void()>& here,
                 Stage waiting);

 private:
  void loop();

  std::mutex mutex_;
  std::condition_variable changed_;
  const std::function<void()>* task_ = nullptr;  // set while one is to run or running
  bool done_ = false;
  bool stopping_ = false;
  std::exception_ptr thrown_;
  std::thread thread_;  // last: started once the rest is made
};

}  // namespace reachgraph::detail
