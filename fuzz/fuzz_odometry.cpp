// Fuzz target: a nav_msgs/Odometry and a geometry_msgs/PoseStamped (ROS1 wire or CDR,
// fuzz_message.hpp) decoded and turned into lvdot's odometry, as BagReader does. Bad input
// must end in a ConversionError naming the topic.
#include <cstddef>
#include <cstdint>

#include "fuzz_message.hpp"
#include "lvdot_ros/odometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lvdot::ros1;
  static const detail::Connection connection{"/fuzz", "nav_msgs/Odometry", "*", "",
                                             detail::Encoding::kRos1};
  const detail::RawMessage raw = lvdot::fuzz::rawMessage(data, size, connection);
  try {
    toOdometry(detail::decode<msg::Odometry>(raw), "/fuzz");
  } catch (const ConversionError&) {
  }
  try {
    toOdometry(detail::decode<msg::PoseStamped>(raw), "/fuzz");
  } catch (const ConversionError&) {
  }
  return 0;
}
