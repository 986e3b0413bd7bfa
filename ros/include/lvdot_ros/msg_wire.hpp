#pragma once
// One ROS1-serialized message read through its parsed definition (msg_layout.hpp): fields
// found by path, every length prefix checked against the bytes there are. ROS1 wire format:
// little-endian, no padding, string and variable array = uint32 count + elements, fixed
// array = elements, nested messages inline, time and duration = two 32-bit integers.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

#include "lvdot_ros/msg_layout.hpp"

namespace lvdot::ros1 {

static_assert(std::endian::native == std::endian::little, "the ROS1 wire format is little-endian");

// Where one field's value lies in a message.
struct MsgSpan {
  const MsgField* field = nullptr;
  std::size_t offset = 0;   // first byte of the value (of the first element, for arrays)
  std::size_t bytes = 0;    // of the whole value, all elements
  std::uint32_t count = 1;  // elements of an array, bytes of a string, else 1
};

class Ros1Message {
 public:
  // `data` must outlive this; nothing is read until asked.
  Ros1Message(const MsgSpec& spec, const std::uint8_t* data, std::size_t size)
      : spec_(spec), data_(data), size_(size) {}

  // The field at `path` ("header.stamp", "points"), or none when the type has no such field
  // (paths go through nested messages, not arrays). Throws MsgLayoutError when the data
  // ends before the field's value does.
  std::optional<MsgSpan> find(const std::string& path) const;
  // Bytes the whole message takes; throws MsgLayoutError when they are not all there.
  std::size_t extent() const;

  // An integer field's value (any integer kind or bool; time and duration as nanoseconds);
  // throws MsgLayoutError for another kind or a read past the end.
  std::int64_t integer(std::size_t offset, MsgKind kind) const;
  // A number of any numeric kind as double (time and duration in seconds).
  double number(std::size_t offset, MsgKind kind) const;

  template <typename T>
  T load(std::size_t offset) const {
    need(offset, sizeof(T));
    T v;
    std::memcpy(&v, data_ + offset, sizeof v);
    return v;
  }

 private:
  void need(std::size_t offset, std::size_t bytes) const;
  std::size_t skipValue(const MsgField& f, std::size_t pos) const;
  std::size_t skipType(const MsgType& type, std::size_t pos) const;
  std::size_t skipField(const MsgField& f, std::size_t pos, MsgSpan* span) const;
  std::optional<MsgSpan> findIn(const MsgType& type, const std::string& path,
                                std::size_t pos) const;

  const MsgSpec& spec_;
  const std::uint8_t* data_;
  std::size_t size_;
};

}  // namespace lvdot::ros1
