#pragma once
// The per-point time field of a sensor_msgs/PointCloud2 (pointcloud.hpp lists what is
// recognised), read into LidarScan::times.
#include <string>
#include <vector>

#include "lvdot_ros/msgs.hpp"
#include "lvdot_ros/point_times.hpp"

namespace lvdot::ros1::detail {

// One time per point, in the cloud's row-major order; empty when the cloud has no time
// field (and none was named). The cloud's layout must have been checked. Throws
// ConversionError naming `topic` and the field for a named field that is missing, a time
// field of an unexpected type, or times that are not one sweep.
std::vector<double> pointTimes(const msg::PointCloud2& cloud, const std::string& topic,
                               const PointTimeOptions& options);

}  // namespace lvdot::ros1::detail
