#pragma once
// Reading a serialized ROS1 message in place, field by field, with every length checked:
// little-endian, no padding, a string or array is a uint32 length then its elements.
#include <cstdint>
#include <cstring>
#include <string>

#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1::detail {

class WireCursor {
 public:
  // `kind` and `topic` name the message in errors ("Image on /depth: ...").
  WireCursor(const std::uint8_t* p, std::size_t n, const char* kind, const std::string& topic)
      : p_(p), n_(n), kind_(kind), topic_(topic) {}

  std::uint32_t u32(const char* what) {
    std::uint32_t v = 0;
    std::memcpy(&v, take(4, what), 4);
    return v;
  }
  std::uint8_t u8(const char* what) { return *take(1, what); }
  std::string text(const char* what) {
    const std::uint32_t n = u32(what);
    const auto* p = take(n, what);
    return {reinterpret_cast<const char*>(p), n};
  }
  // A uint8[] array: its bytes where they are.
  const std::uint8_t* bytes(std::size_t& n, const char* what) {
    n = u32(what);
    return take(n, what);
  }
  std::size_t left() const { return n_ - pos_; }
  [[noreturn]] void overrun(const char* what) const {
    throw ConversionError(std::string(kind_) + " on " + topic_ + ": message of " +
                          std::to_string(n_) + " bytes ends inside its " + what);
  }

 private:
  const std::uint8_t* take(std::size_t k, const char* what) {
    if (k > n_ - pos_) overrun(what);
    const std::uint8_t* p = p_ + pos_;
    pos_ += k;
    return p;
  }

  const std::uint8_t* p_;
  std::size_t n_, pos_ = 0;
  const char* kind_;
  const std::string& topic_;
};

}  // namespace lvdot::ros1::detail
