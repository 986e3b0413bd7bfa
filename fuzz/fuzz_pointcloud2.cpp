// Fuzz target: a sensor_msgs/PointCloud2 (ROS1 wire or CDR, fuzz_message.hpp) decoded and
// turned into a LidarScan with its per-point times, as BagReader does. Bad input must end
// in a ConversionError naming the topic.
#include <cstddef>
#include <cstdint>

#include "fuzz_message.hpp"
#include "lvdot_ros/pointcloud.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lvdot::ros1;
  static const detail::Connection connection{"/fuzz", "sensor_msgs/PointCloud2", "*", "",
                                             detail::Encoding::kRos1};
  try {
    toLidarScan(detail::decode<msg::PointCloud2>(lvdot::fuzz::rawMessage(data, size, connection)),
                "/fuzz");
  } catch (const ConversionError&) {
  }
  return 0;
}
