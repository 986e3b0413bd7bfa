#include "lvdot/core/timing.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot {

StageTimings::StageTimings(std::size_t max_samples)
    : max_samples_(std::max<std::size_t>(2, max_samples)) {}

void StageTimings::add(const std::string& stage, double ms) {
  auto [it, inserted] = samples_.try_emplace(stage);
  if (inserted) order_.push_back(stage);
  Samples& s = it->second;
  if (s.count++ % s.stride != 0) return;
  s.kept.push_back(ms);
  if (s.kept.size() < max_samples_) return;
  // Full: keep the samples at multiples of twice the stride.
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.kept.size(); i += 2) s.kept[n++] = s.kept[i];
  s.kept.resize(n);
  s.stride *= 2;
}

void StageTimings::merge(const StageTimings& other) {
  for (const std::string& stage : other.order_) {
    const std::vector<double>& v = other.samples_.at(stage).kept;
    for (double x : v) add(stage, x);
  }
}

std::size_t StageTimings::kept(const std::string& stage) const {
  const auto it = samples_.find(stage);
  return it == samples_.end() ? 0 : it->second.kept.size();
}

TimingSummary StageTimings::summary(const std::string& stage) const {
  TimingSummary s;
  const auto it = samples_.find(stage);
  if (it == samples_.end() || it->second.kept.empty()) return s;
  std::vector<double> v = it->second.kept;
  s.count = it->second.count;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean_ms = sum / double(v.size());
  double sq = 0;
  for (double x : v) sq += (x - s.mean_ms) * (x - s.mean_ms);
  s.std_ms = std::sqrt(sq / double(v.size()));
  std::sort(v.begin(), v.end());
  const auto quantile = [&](double q) {
    const double pos = q * double(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - double(lo)) * (v[hi] - v[lo]);
  };
  s.median_ms = quantile(0.5);
  s.p95_ms = quantile(0.95);
  return s;
}

}  // namespace lvdot
