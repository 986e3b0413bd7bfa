// Fuzz target: a tf2_msgs/TFMessage (ROS1 wire or CDR, fuzz_message.hpp) decoded into
// transforms and added to a /tf buffer, as BagReader does for /tf_static and /tf. Bad input
// must end in a ConversionError naming the topic.
#include <cstddef>
#include <cstdint>

#include "fuzz_message.hpp"
#include "lvdot_ros/tf_static.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lvdot::ros1;
  static const detail::Connection connection{"/fuzz", "tf2_msgs/TFMessage", "*", "",
                                             detail::Encoding::kRos1};
  try {
    const auto message =
        detail::decode<msg::TFMessage>(lvdot::fuzz::rawMessage(data, size, connection));
    toTransforms(message, "/fuzz");
    StaticTransforms fixed;
    fixed.add(message, "/fuzz");
    // A tree the message makes loop must not hang the walk to its root.
    for (const auto& t : message.transforms) {
      fixed.pathToRoot(toStd(t.child_frame_id));
      fixed.lookup(toStd(t.header.frame_id), toStd(t.child_frame_id));
    }
  } catch (const ConversionError&) {
  }
  return 0;
}
