#pragma once
// Deskewing a LiDAR sweep: a sweep takes ~0.1 s, during which the sensor moves, so each
// point was measured from its own pose. Each point goes to the world with the LiDAR pose
// at its own time and back into the LiDAR frame at the scan's stamp, where the detector
// takes it: p' = lidar_from_world(stamp) · world_from_lidar(t_i) · p.
#include <functional>
#include <optional>

#include "lvdot/core/pose.hpp"
#include "lvdot/core/types.hpp"

namespace lvdot {

struct DeskewCounters {
  long scans = 0;            // scans deskewed
  long points = 0;           // their points
  long fallback_points = 0;  // points without a pose at their time: left at the scan's pose
};

// The LiDAR's pose in the world at time t, if known.
using LidarPoseAt = std::function<std::optional<Pose>(double t)>;

// Times on one grid cell (kDeskewStep; a longer span is cut into 20,000 cells) share the
// pose at the cell's centre: at 1 rad/s a 0.05 ms error moves a point 10 m away by 0.5 mm,
// and a sweep needs ~1000 pose lookups rather than one per point.
inline constexpr double kDeskewStep = 1e-4;  // s

// `scan` re-expressed in the LiDAR frame at its stamp, `world_from_lidar` the pose there.
// Points whose time is not finite or has no pose stay as they are; so do all points when
// times and points differ in number. Those are added to counters->fallback_points.
LidarScan deskewScan(const LidarScan& scan, const Pose& world_from_lidar,
                     const LidarPoseAt& pose_at, DeskewCounters* counters = nullptr);

}  // namespace lvdot
