#pragma once
// sensor_msgs/PointCloud2 ↔ lvdot::LidarScan.
#include <string>

#include "lvdot/core/types.hpp"
#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1 {

// Reads x, y, z (FLOAT32 or FLOAT64, at any offset) from every point of the cloud, any
// point_step and row_step, organised (height > 1) or not; other fields are ignored. Points
// of an is_dense = false cloud keep their NaNs (the pipeline counts and drops them).
// Throws ConversionError naming `topic` for a big-endian cloud, a missing or non-float x,
// y or z field, a field past the end of a point, a row_step shorter than a row, or data
// shorter than the layout needs.
LidarScan toLidarScan(const msg::PointCloud2& cloud, const std::string& topic);

// An unorganised cloud of x, y, z, intensity float32 (intensity 0: LidarScan has none),
// little-endian, is_dense when every point is finite.
msg::PointCloud2 toPointCloud2(const LidarScan& scan, const std::string& frame_id);

}  // namespace lvdot::ros1
