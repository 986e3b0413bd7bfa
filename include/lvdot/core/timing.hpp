#pragma once
// Per-stage wall-clock timing: samples per named stage and their summary statistics. A stage
// keeps at most `max_samples` samples, so a node that runs for days holds a bounded record:
// past it, every other kept sample is dropped and only every 2nd, 4th, … new one is kept,
// an evenly spaced subsample of the whole run. Up to the bound the figures are exact; past
// it the count stays exact and the others are the subsample's.
#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace lvdot {

struct TimingSummary {
  std::size_t count = 0;
  double mean_ms = 0, std_ms = 0, median_ms = 0, p95_ms = 0;
};

class StageTimings {
 public:
  // 2^17 samples a stage (1 MB): 3.6 hours of 10 Hz frames, exact.
  static constexpr std::size_t kMaxSamples = std::size_t{1} << 17;
  explicit StageTimings(std::size_t max_samples = kMaxSamples);

  void add(const std::string& stage, double ms);
  TimingSummary summary(const std::string& stage) const;
  // Adds another run's kept samples (stages new to this one go last).
  void merge(const StageTimings& other);
  // Stage names in the order they were first recorded.
  const std::vector<std::string>& stages() const { return order_; }
  // Samples held for `stage` (at most max_samples).
  std::size_t kept(const std::string& stage) const;

 private:
  struct Samples {
    std::vector<double> kept;  // every stride-th sample added
    std::size_t count = 0;     // samples added
    std::size_t stride = 1;
  };
  std::size_t max_samples_;
  std::map<std::string, Samples> samples_;
  std::vector<std::string> order_;
};

// Measures one scope and records it under `stage` when destroyed.
class ScopedTimer {
 public:
  ScopedTimer(StageTimings& timings, std::string stage)
      : timings_(timings), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    const auto d = std::chrono::steady_clock::now() - start_;
    timings_.add(stage_, std::chrono::duration<double, std::milli>(d).count());
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  StageTimings& timings_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace lvdot
