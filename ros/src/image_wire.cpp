#include "image_wire.hpp"

#include <cstring>

#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1::detail {

namespace {

// ROS1 wire format: little-endian, no padding, a string is a uint32 length then its bytes.
class Cursor {
 public:
  Cursor(const std::uint8_t* p, std::size_t n, const std::string& topic)
      : p_(p), n_(n), topic_(topic) {}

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

 private:
  const std::uint8_t* take(std::size_t k, const char* what) {
    if (k > n_ - pos_)
      throw ConversionError("Image on " + topic_ + ": message of " + std::to_string(n_) +
                            " bytes ends inside its " + what);
    const std::uint8_t* p = p_ + pos_;
    pos_ += k;
    return p;
  }

  const std::uint8_t* p_;
  std::size_t n_, pos_ = 0;
  const std::string& topic_;
};

}  // namespace

ImageView readImage(const std::uint8_t* bytes, std::size_t size, const std::string& topic) {
  Cursor in(bytes, size, topic);
  ImageView view;
  in.u32("header.seq");
  ros::Time stamp;
  stamp.sec = in.u32("header.stamp");
  stamp.nsec = in.u32("header.stamp");
  view.stamp = toSeconds(stamp);
  in.text("header.frame_id");
  view.height = in.u32("height");
  view.width = in.u32("width");
  view.encoding = in.text("encoding");
  view.big_endian = in.u8("is_bigendian") != 0;
  view.step = in.u32("step");
  view.data = in.bytes(view.size, "data");
  return view;
}

}  // namespace lvdot::ros1::detail
