#pragma once
// A small persistent pool of worker threads for a few independent tasks at a time (the
// detectors of one fusion tick): the threads are started once, not per tick, and the
// caller works too, so a pool of n threads starts n - 1. With one thread nothing is
// started and the tasks run on the caller, in order: the single-threaded run.
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace lvdot {

// The threads a pool should have for `requested` (0: one per task up to the hardware's
// cores) and `tasks` independent tasks per call: never more than the tasks, at least 1.
int poolThreads(int requested, int tasks);

class WorkerPool {
 public:
  explicit WorkerPool(int threads = 1);  // threads including the caller's; < 1 counts as 1
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Runs every task and returns when all have ended. Tasks must not share what they write.
  // When tasks throw, the first throwing task's exception (in the order given) is rethrown
  // after all have ended, so a failure is the same whichever thread ran what. Not reentrant:
  // one call at a time, and not from inside a task.
  void run(const std::vector<std::function<void()>>& tasks);

 private:
  void work();
  // Runs tasks off the shared batch until none is left to start.
  void drain();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;  // workers: a new batch, or stop
  std::condition_variable done_;  // the caller: the batch has ended
  const std::vector<std::function<void()>>* tasks_ = nullptr;
  std::vector<std::exception_ptr> errors_;  // per task of the batch
  std::size_t next_ = 0;                    // the next task to start
  std::size_t finished_ = 0;                // tasks ended
  std::size_t batch_ = 0;                   // counts run() calls: a worker's wake-up signal
  bool stop_ = false;
};

}  // namespace lvdot
