#pragma once
// A sensor_msgs/PointCloud2 read in place, and its per-point time field (pointcloud.hpp
// lists what is recognised), read into LidarScan::times.
#include <cstdint>
#include <string>
#include <vector>

#include "lvdot/core/types.hpp"

#include "lvdot_ros/msgs.hpp"
#include "lvdot_ros/point_times.hpp"

namespace lvdot::ros1::detail {

// A cloud's layout and where its points are: in a deserialized message, or in place in a
// bag's chunk (ROS deserialization would copy the points into a message first).
struct CloudView {
  ros::Time stamp;
  std::uint32_t height = 0, width = 0;
  std::vector<msg::PointField> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0, row_step = 0;
  const std::uint8_t* data = nullptr;  // must outlive the view
  std::size_t size = 0;
};

CloudView viewOf(const msg::PointCloud2& cloud);
// A serialized (ROS1 wire format) PointCloud2; throws ConversionError naming `topic` when
// the data ends inside a field or the points' length runs past the end.
CloudView readCloud(const std::uint8_t* bytes, std::size_t size, const std::string& topic);
// toLidarScan (pointcloud.hpp) of a view.
LidarScan toLidarScan(const CloudView& cloud, const std::string& topic,
                      const PointTimeOptions& times);

// One time per point, in the cloud's row-major order; empty when the cloud has no time
// field (and none was named). The cloud's layout must have been checked. Throws
// ConversionError naming `topic` and the field for a named field that is missing, a time
// field of an unexpected type, or times that are not one sweep.
std::vector<double> pointTimes(const CloudView& cloud, const std::string& topic,
                               const PointTimeOptions& options);

}  // namespace lvdot::ros1::detail
