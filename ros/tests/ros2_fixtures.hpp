#pragma once
// ROS 2 copies of ROS1 bags for the ROS 2 reader tests: every message of a bag decoded and
// written again in CDR (either endianness) into MCAP (any chunk compression, with or
// without a summary) or a rosbag2 .db3, on the same topics at the same times.
#include <filesystem>
#include <string>

#include "bag_source.hpp"
#include "cdr.hpp"
#include "cdr_msgs.hpp"
#include "db3_writer.hpp"
#include "lvdot_ros/livox_msg.hpp"
#include "mcap_writer.hpp"

namespace lvdot::ros1::testing {

inline const char kLivoxRos2Definition[] =
    "std_msgs/Header header\nuint64 timebase\nuint32 point_num\nuint8 lidar_id\n"
    "uint8[3] rsvd\nCustomPoint[] points\n";

// The CDR form of a ROS1 message, by its type.
inline std::vector<std::uint8_t> toCdr(const detail::RawMessage& raw, bool big) {
  const std::string& type = raw.connection->type;
  if (type == "sensor_msgs/PointCloud2")
    return cdr::write(detail::decode<msg::PointCloud2>(raw), big);
  if (type == "sensor_msgs/Image") return cdr::write(detail::decode<msg::Image>(raw), big);
  if (type == "sensor_msgs/CompressedImage")
    return cdr::write(detail::decode<msg::CompressedImage>(raw), big);
  if (type == "sensor_msgs/CameraInfo")
    return cdr::write(detail::decode<msg::CameraInfo>(raw), big);
  if (type == "nav_msgs/Odometry") return cdr::write(detail::decode<msg::Odometry>(raw), big);
  if (type == "geometry_msgs/PoseStamped")
    return cdr::write(detail::decode<msg::PoseStamped>(raw), big);
  if (type == "tf2_msgs/TFMessage") return cdr::write(detail::decode<msg::TFMessage>(raw), big);
  if (type == "livox_ros_driver2/CustomMsg")
    return cdr::write(detail::decode<livox::CustomMsg2>(raw), big);
  throw std::runtime_error("toCdr: no CDR form for " + type);
}

inline std::string definitionOf(const std::string& type) {
  if (type == "livox_ros_driver2/CustomMsg") return kLivoxRos2Definition;
  return cdr::ros2Definition(type);
}

struct Ros2Copy {
  mcap::WriterOptions mcap;  // for a .mcap
  bool big_endian = false;
};

// Writes `bag`'s messages (ROS1) to `out` (.mcap or .db3) in receive-time order.
inline void copyToRos2(const std::string& bag, const std::string& out, const Ros2Copy& how = {}) {
  detail::BagSource source(bag);
  std::vector<std::string> topics;
  for (const TopicInfo& t : source.summary().topics) topics.push_back(t.topic);
  source.stream(topics);
  const bool is_mcap = std::filesystem::path(out).extension() == ".mcap";
  std::unique_ptr<mcap::Writer> m;
  std::unique_ptr<db3::Writer> d;
  if (is_mcap)
    m = std::make_unique<mcap::Writer>(out, how.mcap);
  else
    d = std::make_unique<db3::Writer>(out);
  while (const auto raw = source.next()) {
    const std::string& type = raw->connection->type;
    const std::string ros2 = cdr::ros2Type(type);
    const std::vector<std::uint8_t> bytes = toCdr(*raw, how.big_endian);
    const std::uint64_t ns = toRosTime(raw->bag_time).toNSec();
    if (m)
      m->write(m->channel(raw->connection->topic, ros2, definitionOf(type)), ns, bytes.data(),
               bytes.size());
    else
      d->write(d->topic(raw->connection->topic, ros2), ns, bytes.data(), bytes.size());
  }
  if (m) m->close();
  if (d) d->close();
}

}  // namespace lvdot::ros1::testing
