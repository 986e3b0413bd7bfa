#include "lvdot/tracking/frame_period.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot {

void FramePeriod::add(double step) {
  if (!(step > 0.0) || !std::isfinite(step)) return;
  steps_[next_] = step;
  next_ = (next_ + 1) % kSteps;
  count_ = std::min(count_ + 1, kSteps);
  std::array<double, kSteps> sorted = steps_;
  const auto end = sorted.begin() + static_cast<std::ptrdiff_t>(count_);
  const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(count_ / 2);
  std::nth_element(sorted.begin(), mid, end);
  seconds_ = *mid;
}

}  // namespace lvdot
