// Fuzz target: a sensor_msgs/CameraInfo (ROS1 wire or CDR, fuzz_message.hpp) decoded and
// turned into a pinhole camera, as BagReader does. Bad input must end in a ConversionError
// naming the topic.
#include <cstddef>
#include <cstdint>

#include "fuzz_message.hpp"
#include "lvdot_ros/camera_info.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lvdot::ros1;
  static const detail::Connection connection{"/fuzz", "sensor_msgs/CameraInfo", "*", "",
                                             detail::Encoding::kRos1};
  try {
    toCamera(detail::decode<msg::CameraInfo>(lvdot::fuzz::rawMessage(data, size, connection)),
             "/fuzz");
  } catch (const ConversionError&) {
  }
  return 0;
}
