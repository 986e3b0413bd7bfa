#include "lvdot_ros/point_times.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1 {

std::vector<double> placeTimes(std::vector<double> raw, bool absolute, double stamp,
                               bool stamp_at_end, const std::string& context) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const double t : raw) {
    if (!std::isfinite(t)) continue;
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  if (!(lo <= hi)) return {};
  if (hi - lo > kMaxSweep)
    throw ConversionError(context + ": the per-point times span " + std::to_string(hi - lo) +
                          " s, more than one sweep (" + std::to_string(kMaxSweep) + " s)");
  const bool same_clock =
      absolute && (std::abs(lo - stamp) <= kSameClock || std::abs(hi - stamp) <= kSameClock);
  if (same_clock) return raw;
  // Relative times, or absolute ones on another clock: offsets placed at the stamp.
  const double origin = stamp_at_end ? hi : (absolute ? lo : 0.0);
  for (double& t : raw) t = stamp + (t - origin);
  return raw;
}

}  // namespace lvdot::ros1
