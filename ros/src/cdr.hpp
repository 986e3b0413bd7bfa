#pragma once
// CDR (XCDR1, the ROS 2 default): a 4-byte encapsulation header (0x00 0x00 big endian,
// 0x00 0x01 little endian, two option bytes), then each primitive aligned to its size
// (at most 8) counted from the end of that header, strings as a uint32 length with the
// terminating NUL counted, sequences as a uint32 count then the elements, fixed arrays
// without a count. CdrReader and CdrWriter take the same calls, so one field list per
// message type (cdr_msgs.cpp) serves both ways.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1::cdr {

// Data that ends inside a field: the message is shorter than its CDR says.
class Truncated : public ConversionError {
 public:
  using ConversionError::ConversionError;
};

class Reader {
 public:
  // Throws ConversionError for an encapsulation other than plain CDR (XCDR1).
  Reader(const std::uint8_t* data, std::size_t size);

  template <typename T>
  std::enable_if_t<std::is_arithmetic_v<T>> operator()(T& v) {
    align(sizeof(T));
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    if (swap_) v = swapped(v);
  }
  void operator()(RosString& s);
  // A sequence of primitives: its bytes copied, swapped when the endianness differs.
  template <typename T>
  std::enable_if_t<std::is_arithmetic_v<T>> operator()(RosVector<T>& v) {
    const std::uint32_t n = count(sizeof(T));
    v.resize(n);
    array(v.data(), n);
  }
  template <typename T>
  std::enable_if_t<std::is_arithmetic_v<T>> array(T* v, std::size_t n) {
    if (n == 0) return;
    align(sizeof(T));
    std::memcpy(v, take(n * sizeof(T)), n * sizeof(T));
    if (swap_)
      for (std::size_t i = 0; i < n; ++i) v[i] = swapped(v[i]);
  }
  // A sequence's count, checked against what is left (each element ≥ `min_bytes`).
  std::uint32_t count(std::size_t min_bytes);
  // A uint8 sequence where it lies.
  const std::uint8_t* bytes(std::size_t& n);
  std::size_t position() const { return pos_; }

 private:
  template <typename T>
  static T swapped(T v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  void align(std::size_t n);
  const std::uint8_t* take(std::size_t n);

  const std::uint8_t* p_;
  std::size_t n_, pos_ = 0;  // pos_ counts from the end of the encapsulation header
  bool swap_ = false;
};

// Writes little endian (as ROS 2 on every common machine), or big endian.
class Writer {
 public:
  explicit Writer(bool big_endian = false);

  template <typename T>
  std::enable_if_t<std::is_arithmetic_v<T>> operator()(const T& v) {
    align(sizeof(T));
    T w = v;
    if (swap_) {
      unsigned char b[sizeof(T)];
      std::memcpy(b, &w, sizeof(T));
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
      std::memcpy(&w, b, sizeof(T));
    }
    put(&w, sizeof(T));
  }
  void operator()(const RosString& s);
  template <typename T>
  std::enable_if_t<std::is_arithmetic_v<T>> operator()(const RosVector<T>& v) {
    (*this)(static_cast<std::uint32_t>(v.size()));
    array(v.data(), v.size());
  }
  template <typename T>
  std::enable_if_t<std::is_arithmetic_v<T>> array(const T* v, std::size_t n) {
    if (n == 0) return;
    if (!swap_ || sizeof(T) == 1) {
      align(sizeof(T));
      put(v, n * sizeof(T));
      return;
    }
    for (std::size_t i = 0; i < n; ++i) (*this)(v[i]);
  }
  std::uint32_t count(std::uint32_t n) {
    (*this)(n);
    return n;
  }
  const std::vector<std::uint8_t>& bytes() const { return out_; }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  void align(std::size_t n);
  void put(const void* p, std::size_t n);

  std::vector<std::uint8_t> out_;
  bool swap_;  // the byte order written is not the machine's
};

}  // namespace lvdot::ros1::cdr
