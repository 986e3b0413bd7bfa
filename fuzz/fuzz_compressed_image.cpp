// Fuzz target: a sensor_msgs/CompressedImage (ROS1 wire or CDR, fuzz_message.hpp) decoded
// as a compressedDepth image and as a color image (JPEG/PNG through OpenCV), as BagReader
// does. Bad input must end in a ConversionError naming the topic.
#include <cstddef>
#include <cstdint>

#include "fuzz_message.hpp"
#include "lvdot_ros/compressed_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lvdot::ros1;
  static const detail::Connection connection{"/fuzz", "sensor_msgs/CompressedImage", "*", "",
                                             detail::Encoding::kRos1};
  try {
    const auto image =
        detail::decode<msg::CompressedImage>(lvdot::fuzz::rawMessage(data, size, connection));
    try {
      toDepthFrame(image, "/fuzz");
    } catch (const ConversionError&) {
    }
    toColorImage(image, "/fuzz");
  } catch (const ConversionError&) {
  }
  return 0;
}
