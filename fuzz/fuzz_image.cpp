// Fuzz target: a sensor_msgs/Image (ROS1 wire or CDR, fuzz_message.hpp) read in place and
// converted as a depth image and as a color image, as BagReader does. Bad input must end in
// a ConversionError naming the topic.
#include <cstddef>
#include <cstdint>

#include "cdr_msgs.hpp"
#include "fuzz_message.hpp"
#include "image_wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lvdot::ros1;
  static const detail::Connection connection{"/fuzz", "sensor_msgs/Image", "*", "",
                                             detail::Encoding::kRos1};
  const detail::RawMessage raw = lvdot::fuzz::rawMessage(data, size, connection);
  try {
    const ImageView view = raw.encoding == detail::Encoding::kCdr
                               ? cdr::readImage(raw.bytes, raw.size, "/fuzz")
                               : detail::readImage(raw.bytes, raw.size, "/fuzz");
    try {
      toDepthFrame(view, "/fuzz");
    } catch (const ConversionError&) {
    }
    toColorImage(view, "/fuzz");
  } catch (const ConversionError&) {
  }
  return 0;
}
