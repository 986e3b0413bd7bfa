#pragma once
// sensor_msgs/PointCloud2 ↔ lvdot::LidarScan.
#include <string>

#include "lvdot/core/types.hpp"
#include "lvdot_ros/msgs.hpp"
#include "lvdot_ros/point_times.hpp"

namespace lvdot::ros1 {

// Reads x, y, z (FLOAT32 or FLOAT64, at any offset) from every point of the cloud, any
// point_step and row_step, organised (height > 1) or not; other fields are ignored. Points
// of an is_dense = false cloud keep their NaNs (the pipeline counts and drops them).
// Throws ConversionError naming `topic` for a big-endian cloud, a missing or non-float x,
// y or z field, a field past the end of a point, a row_step shorter than a row, or data
// shorter than the layout needs.
//
// Per-point times (LidarScan::times, see point_times.hpp) come from `times.field` or, when
// it is "", the first of these drivers' fields the cloud has:
//   time_sec (UINT32/INT32) + time_nsec (UINT32)  absolute (Luminar)
//   timestamp (FLOAT64)  absolute: seconds (Hesai) or nanoseconds (livox_ros_driver2),
//                        whichever lies near the stamp; beyond 1e12 nanoseconds of
//                        another clock; within ±1 s seconds relative to the stamp
//   t (UINT32)  ns, relative to the stamp (Ouster)
//   time (FLOAT32)  s, relative to the stamp (Velodyne)
//   offset_time (UINT32)  ns, relative to the stamp (Livox)
// A named field's datatype says what it holds: UINT32/INT32 ns relative, FLOAT32 s
// relative, FLOAT64 as timestamp above ("time_sec" pairs with time_nsec). Without a time
// field (or with times.enabled false) times stay empty. Throws ConversionError naming the
// topic and field for a named field the cloud lacks, a time field of an unexpected type,
// or times that span more than one sweep (kMaxSweep).
LidarScan toLidarScan(const msg::PointCloud2& cloud, const std::string& topic,
                      const PointTimeOptions& times = {});

// An unorganised cloud of x, y, z, intensity float32 (intensity 0: LidarScan has none),
// little-endian, is_dense when every point is finite.
msg::PointCloud2 toPointCloud2(const LidarScan& scan, const std::string& frame_id);

}  // namespace lvdot::ros1
