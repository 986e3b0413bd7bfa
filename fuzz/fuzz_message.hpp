#pragma once
// A message target's input: its first byte picks the wire format (even: ROS1, odd: CDR, as
// a ROS1 bag or a ROS 2 bag holds it), the rest is the serialized message. The seeds
// (fuzz/make-corpus, fuzz_seed_messages) are real messages with that byte in front.
#include <cstddef>
#include <cstdint>

#include "message_source.hpp"

namespace lvdot::fuzz {

inline ros1::detail::RawMessage rawMessage(const std::uint8_t* data, std::size_t size,
                                           const ros1::detail::Connection& connection) {
  ros1::detail::RawMessage raw;
  raw.connection = &connection;
  // An empty input is an empty ROS1 message; its bytes are somewhere, as a source's are.
  static const std::uint8_t kNothing[1] = {0};
  raw.bytes = kNothing;
  if (size == 0) return raw;
  raw.encoding = data[0] % 2 ? ros1::detail::Encoding::kCdr : ros1::detail::Encoding::kRos1;
  raw.bytes = data + 1;
  raw.size = size - 1;
  return raw;
}

}  // namespace lvdot::fuzz
