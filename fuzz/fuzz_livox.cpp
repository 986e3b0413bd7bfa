// Fuzz target: a Livox CustomMsg decoded as BagReader decodes it (livox.hpp). Byte 0 picks
// the wire format (fuzz_message.hpp): CDR is rewritten by livoxToRos1 and read with the
// driver's fixed layout. A ROS1 message is read through the definition its connection
// carries, which is outside data too: byte 1 even, livox_ros_driver2's; odd, the input's
// text up to its first NUL, the message after it. Bad input must end in a ConversionError.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "cdr_msgs.hpp"
#include "lvdot_ros/livox.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lvdot::ros1;
  static const std::string kDriver2 = livox::customMsgDefinition("livox_ros_driver2");
  if (size < 2) return 0;
  try {
    if (data[0] % 2) {
      const std::vector<std::uint8_t> ros1 = cdr::livoxToRos1(data + 1, size - 1);
      LivoxDecoder(cdr::kLivoxDefinition, "/fuzz").decode(ros1.data(), ros1.size());
      return 0;
    }
    const std::uint8_t* message = data + 2;
    std::size_t length = size - 2;
    std::string definition = kDriver2;
    if (data[1] % 2) {
      const void* nul = std::memchr(message, 0, length);
      if (!nul) return 0;
      const std::size_t text = static_cast<const std::uint8_t*>(nul) - message;
      definition.assign(reinterpret_cast<const char*>(message), text);
      message += text + 1;
      length -= text + 1;
    }
    LivoxDecoder(definition, "/fuzz").decode(message, length);
  } catch (const ConversionError&) {
  }
  return 0;
}
