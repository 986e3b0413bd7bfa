#include "lvdot/io/result_sink.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace lvdot {

namespace {

class ThreadedSink : public ResultSink {
 public:
  ThreadedSink(std::unique_ptr<ResultSink> sink, std::size_t capacity)
      : sink_(std::move(sink)), capacity_(std::max<std::size_t>(capacity, 1)) {
    worker_ = std::thread([this] { run(); });
  }
  ~ThreadedSink() override { join(); }

  bool takes(const SensorMessage& message) const override { return sink_->takes(message); }
  void message(const SensorMessage& message, double progress) override {
    if (!sink_->takes(message)) return;
    push([this, message, progress] { sink_->message(message, progress); });
  }
  void frame(const ObstacleFrame& frame, std::shared_ptr<const Cloud> cloud) override {
    push([this, frame, cloud = std::move(cloud)] { sink_->frame(frame, cloud); });
  }
  void finish() override {
    push([this] { sink_->finish(); });
    join();
    rethrow();
  }

 private:
  void push(std::function<void()> call) {
    rethrow();
    std::unique_lock lock(mutex_);
    room_.wait(lock, [&] { return queue_.size() < capacity_ || failed_; });
    if (failed_) std::rethrow_exception(error_);
    queue_.push_back(std::move(call));
    ready_.notify_one();
  }
  void join() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
      ready_.notify_one();
    }
    if (worker_.joinable()) worker_.join();
  }
  void rethrow() {
    std::lock_guard lock(mutex_);
    if (error_) std::rethrow_exception(error_);
  }
  void run() {
    for (;;) {
      std::function<void()> call;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return !queue_.empty() || done_; });
        if (queue_.empty()) return;
        call = std::move(queue_.front());
        queue_.pop_front();
        room_.notify_one();
      }
      if (failed_) continue;  // after an error the rest is dropped
      try {
        call();
      } catch (...) {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
        failed_ = true;
        room_.notify_all();
      }
    }
  }

  std::unique_ptr<ResultSink> sink_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable ready_, room_;
  std::deque<std::function<void()>> queue_;
  bool done_ = false;
  bool failed_ = false;  // written under the mutex; read by the worker (its only writer)
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace

std::unique_ptr<ResultSink> onOwnThread(std::unique_ptr<ResultSink> sink, std::size_t capacity) {
  return std::make_unique<ThreadedSink>(std::move(sink), capacity);
}

}  // namespace lvdot
