#include "image_wire.hpp"

#include "wire_cursor.hpp"

namespace lvdot::ros1::detail {

ImageView readImage(const std::uint8_t* bytes, std::size_t size, const std::string& topic) {
  WireCursor in(bytes, size, "Image", topic);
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
