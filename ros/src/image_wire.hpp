#pragma once
// A serialized sensor_msgs/Image read in place: the fields parsed, the pixels pointed to.
// ROS deserialization would copy them into a message first (two passes over 600 KB).
#include <cstddef>
#include <cstdint>
#include <string>

#include "lvdot_ros/image.hpp"

namespace lvdot::ros1::detail {

// The bytes must outlive the view. Throws ConversionError naming `topic` when the data
// ends inside a field or the pixel data's length runs past the end.
ImageView readImage(const std::uint8_t* bytes, std::size_t size, const std::string& topic);

}  // namespace lvdot::ros1::detail
