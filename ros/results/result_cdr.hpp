#pragma once
// The results' messages in CDR, for `lvdot run --record x.mcap` (ROS 2): the same ROS1
// message structs the bag gets, written as visualization_msgs/msg/MarkerArray and
// lvdot_msgs/msg/ObstacleArray (schema texts in cdr::ros2Definition), and read back.
#include <cstdint>
#include <vector>

#include "cdr_msgs.hpp"
#include "lvdot_ros/bag_writer.hpp"
#include "result_msgs.hpp"

namespace lvdot::ros1::cdr {

// Throw Truncated (a ConversionError) for data shorter than its fields. ROS 2's Marker
// fields ROS1 lacks (texture, uv_coordinates, mesh_file) are written empty, read and dropped.
void read(const std::uint8_t* data, std::size_t size, msg::MarkerArray& m);
void read(const std::uint8_t* data, std::size_t size, msg::ObstacleArray& m);

std::vector<std::uint8_t> write(const msg::MarkerArray& m, bool big_endian = false);
std::vector<std::uint8_t> write(const msg::ObstacleArray& m, bool big_endian = false);

// `message` in CDR into `out` (for BagWriter::write of an MCAP or .db3).
template <typename M>
void serializeCdr(const M& message, SerializedMessage& out) {
  out.datatype = ros::message_traits::DataType<M>::value();
  out.md5sum.clear();
  out.definition.clear();
  out.bytes = write(message);
  out.cdr = true;
}

}  // namespace lvdot::ros1::cdr
