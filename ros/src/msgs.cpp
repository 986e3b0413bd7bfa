#include "lvdot_ros/msgs.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace lvdot::ros1 {

double toSeconds(const ros::Time& t) {
  return static_cast<double>(t.sec) + static_cast<double>(t.nsec) * 1e-9;
}

ros::Time toRosTime(double seconds, const std::string& what) {
  constexpr double kMax = static_cast<double>(std::numeric_limits<std::uint32_t>::max());
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds >= kMax)
    throw ConversionError(what + " " + std::to_string(seconds) +
                          " s is not a valid ROS time (0 … 2^32 s)");
  // The fraction is exact (Sterbenz); rounding it to whole nanoseconds moves it by at most
  // 0.5 ns, less than half a double step beyond 2^23 s, so toSeconds() gives it back.
  double sec = std::floor(seconds);
  auto nsec = static_cast<std::int64_t>(std::llround((seconds - sec) * 1e9));
  if (nsec >= 1000000000) {
    sec += 1.0;
    nsec -= 1000000000;
  }
  return ros::Time(static_cast<std::uint32_t>(sec), static_cast<std::uint32_t>(nsec));
}

std::string stripSlash(const std::string& frame) {
  std::size_t i = 0;
  while (i < frame.size() && frame[i] == '/') ++i;
  return frame.substr(i);
}

}  // namespace lvdot::ros1
