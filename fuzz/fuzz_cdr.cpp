// Fuzz target: the CDR decoder (cdr_msgs.hpp) on every message type lvdot reads from ROS 2
// bags, the input read as each in turn. Bad input must end in a ConversionError.
#include <cstddef>
#include <cstdint>

#include "cdr_msgs.hpp"

namespace {

template <typename M>
void readAs(const std::uint8_t* data, std::size_t size) {
  M message;
  try {
    lvdot::ros1::cdr::read(data, size, message);
  } catch (const lvdot::ros1::ConversionError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lvdot::ros1;
  readAs<msg::Header>(data, size);
  readAs<msg::PointCloud2>(data, size);
  readAs<msg::Image>(data, size);
  readAs<msg::CompressedImage>(data, size);
  readAs<msg::CameraInfo>(data, size);
  readAs<msg::Odometry>(data, size);
  readAs<msg::PoseStamped>(data, size);
  readAs<msg::TFMessage>(data, size);
  try {
    cdr::readImage(data, size, "/fuzz");
  } catch (const ConversionError&) {
  }
  try {
    cdr::livoxToRos1(data, size);
  } catch (const ConversionError&) {
  }
  return 0;
}
