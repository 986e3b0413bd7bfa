#include "lvdot/core/worker_pool.hpp"

#include <algorithm>

namespace lvdot {

namespace {

std::exception_ptr runCaught(const std::function<void()>& task) {
  try {
    task();
  } catch (...) {
    return std::current_exception();
  }
  return nullptr;
}

}  // namespace

int poolThreads(int requested, int tasks) {
  int n = requested;
  if (n <= 0) {
    const unsigned cores = std::thread::hardware_concurrency();  // 0 when unknown
    n = cores == 0 ? 1 : static_cast<int>(cores);
  }
  return std::clamp(n, 1, std::max(1, tasks));
}

WorkerPool::WorkerPool(int threads) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::run(const std::vector<std::function<void()>>& tasks) {
  if (tasks.empty()) return;
  std::vector<std::exception_ptr> errors;
  if (workers_.empty() || tasks.size() == 1) {  // in order, on this thread
    for (const std::function<void()>& task : tasks) errors.push_back(runCaught(task));
  } else {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      tasks_ = &tasks;
      errors_.assign(tasks.size(), nullptr);
      next_ = finished_ = 0;
      ++batch_;
    }
    wake_.notify_all();
    drain();
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return finished_ == tasks.size(); });
    tasks_ = nullptr;  // a worker that wakes late finds nothing to start
    errors.swap(errors_);
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

void WorkerPool::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (tasks_ != nullptr && next_ < tasks_->size()) {
    const std::size_t i = next_++;
    const std::function<void()>& task = (*tasks_)[i];
    lock.unlock();
    const std::exception_ptr error = runCaught(task);
    lock.lock();
    errors_[i] = error;
    if (++finished_ == tasks_->size()) done_.notify_one();
  }
}

void WorkerPool::work() {
  std::size_t seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || batch_ != seen; });
    if (stop_) return;
    seen = batch_;
    lock.unlock();
    drain();
    lock.lock();
  }
}

}  // namespace lvdot
