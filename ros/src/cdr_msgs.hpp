#pragma once
// The ROS 2 messages lvdot reads, in CDR, decoded into the same ROS1 message structs (and
// image views) the ROS1 readers produce, so every converter downstream is the same; and
// encoded from them for the ROS 2 writers. A ROS 2 Header has no seq (read as 0); its
// stamp is int32 sec, uint32 nanosec.
#include <cstdint>
#include <string>
#include <vector>

#include "lvdot_ros/image.hpp"
#include "lvdot_ros/livox_msg.hpp"
#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1::cdr {

// Each throws Truncated (a ConversionError) for data shorter than its fields, and
// ConversionError for an encapsulation other than plain CDR.
void read(const std::uint8_t* data, std::size_t size, msg::Header& m);  // a message's prefix
void read(const std::uint8_t* data, std::size_t size, msg::PointCloud2& m);
void read(const std::uint8_t* data, std::size_t size, msg::Image& m);
void read(const std::uint8_t* data, std::size_t size, msg::CompressedImage& m);
void read(const std::uint8_t* data, std::size_t size, msg::CameraInfo& m);
void read(const std::uint8_t* data, std::size_t size, msg::Odometry& m);
void read(const std::uint8_t* data, std::size_t size, msg::PoseStamped& m);
void read(const std::uint8_t* data, std::size_t size, msg::TFMessage& m);

std::vector<std::uint8_t> write(const msg::PointCloud2& m, bool big_endian = false);
std::vector<std::uint8_t> write(const msg::Image& m, bool big_endian = false);
std::vector<std::uint8_t> write(const msg::CompressedImage& m, bool big_endian = false);
std::vector<std::uint8_t> write(const msg::CameraInfo& m, bool big_endian = false);
std::vector<std::uint8_t> write(const msg::Odometry& m, bool big_endian = false);
std::vector<std::uint8_t> write(const msg::PoseStamped& m, bool big_endian = false);
std::vector<std::uint8_t> write(const msg::TFMessage& m, bool big_endian = false);
// The livox_ros_driver2 layout livoxToRos1 reads.
std::vector<std::uint8_t> write(const livox::CustomMsg2& m, bool big_endian = false);

// A sensor_msgs/msg/Image read in place (the pixels pointed to, not copied). Throws
// ConversionError naming `topic`.
ImageView readImage(const std::uint8_t* data, std::size_t size, const std::string& topic);

// A livox_ros_driver2/msg/CustomMsg in CDR rewritten in ROS1's wire format, to be read by
// LivoxDecoder with kLivoxDefinition (the driver's fixed layout).
std::vector<std::uint8_t> livoxToRos1(const std::uint8_t* data, std::size_t size);
extern const char kLivoxDefinition[];

// "sensor_msgs/msg/Image" → "sensor_msgs/Image" (ROS1's names, which the reader checks);
// other names unchanged.
std::string ros1Type(const std::string& type);
// "sensor_msgs/Image" → "sensor_msgs/msg/Image".
std::string ros2Type(const std::string& type);
// The ros2msg schema text (with its dependencies, as rosbag2 stores it) of a type the
// writers write, by its ROS1 name; throws std::out_of_range for another.
const std::string& ros2Definition(const std::string& type);

}  // namespace lvdot::ros1::cdr
