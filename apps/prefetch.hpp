#pragma once
// Reads ahead on a second thread: `next()` of a source (a bag reader) runs there, into a
// bounded queue, while the caller's thread runs the pipeline. Order is kept, so results
// are the same as reading inline; an exception of the source is rethrown in order.
#include <condition_variable>
#include <ctime>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace lvdot::cli {

template <class T>
class Prefetch {
 public:
  // `source()` returns std::optional<T>; none ends the stream. When the thread ends (at
  // the end of the stream, an exception, or destruction), `*cpu_seconds` gets its CPU time:
  // the source's, with the queue's handoffs; timing each call instead would cost a system
  // call per call (CLOCK_THREAD_CPUTIME_ID has no vDSO path), as much as a small message.
  template <class Source>
  Prefetch(Source source, std::size_t capacity, double* cpu_seconds = nullptr)
      : capacity_(capacity), cpu_seconds_(cpu_seconds) {
    worker_ = std::thread([this, source]() mutable {
      const double start = threadCpuSeconds();
      produce(source);
      if (cpu_seconds_) *cpu_seconds_ = threadCpuSeconds() - start;  // read after the join
    });
  }
  ~Prefetch() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    worker_.join();
  }
  Prefetch(const Prefetch&) = delete;
  Prefetch& operator=(const Prefetch&) = delete;

  std::optional<T> next() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return !queue_.empty() || done_; });
    if (queue_.empty()) {
      if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
      return std::nullopt;
    }
    T item = std::move(queue_.front());
    queue_.pop_front();
    changed_.notify_all();
    return item;
  }

 private:
  template <class Source>
  void produce(Source& source) {
    try {
      while (auto item = source()) {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return queue_.size() < capacity_ || stop_; });
        if (stop_) return;
        queue_.push_back(std::move(*item));
        changed_.notify_all();
      }
    } catch (...) {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
    }
    std::lock_guard lock(mutex_);
    done_ = true;
    changed_.notify_all();
  }

  // CPU time of the calling thread: without the time another process or thread held the
  // core.
  static double threadCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
  }

  std::size_t capacity_;
  double* cpu_seconds_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<T> queue_;
  std::exception_ptr error_;
  bool done_ = false, stop_ = false;
  std::thread worker_;
};

}  // namespace lvdot::cli
