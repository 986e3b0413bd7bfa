#include "lvdot/pipeline/stream_watermark.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot {

namespace {
// Margins of a period for jitter: a stream whose stamps wander by more than this is waited
// for until its stamps pass (nothing is predicted for it beyond that).
constexpr double kCoverFraction = 0.9;
constexpr double kNearestFraction = 0.45;
}  // namespace

bool StreamWatermark::advance(double stamp) {
  if (!std::isfinite(stamp) || !(stamp > newest_)) return false;
  if (count_ > 0) intervals_[(count_ - 1) % kIntervals] = stamp - newest_;
  newest_ = stamp;
  ++count_;
  return true;
}

double StreamWatermark::period() const {
  const std::size_t n = std::min(count_ > 0 ? count_ - 1 : 0, kIntervals);
  if (n == 0) return 0.0;
  return *std::min_element(intervals_.begin(), intervals_.begin() + static_cast<long>(n));
}

bool StreamWatermark::covers(double t) const {
  return newest_ >= t || newest_ + kCoverFraction * period() >= t;
}

bool StreamWatermark::nearestKnown(double t) const {
  return newest_ >= t || (period() > 0.0 && newest_ >= t - kNearestFraction * period());
}

}  // namespace lvdot
