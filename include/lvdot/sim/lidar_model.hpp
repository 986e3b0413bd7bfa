#pragma once
// A Livox Mid-360-like LiDAR: 360° azimuth × −7°…+52° elevation, a non-repetitive
// low-discrepancy pattern that moves on every scan, range noise, dropouts.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "lvdot/core/lidar_fov.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot/core/rng.hpp"
#include "lvdot/core/types.hpp"
#include "lvdot/sim/scene.hpp"

namespace lvdot::sim {

struct LidarOptions {
  bool enabled = true;
  double rate = 10.0;         // scans per second
  int points = 20000;         // rays per scan (before dropouts)
  LidarFov fov;               // the elevation band of the rays (the pipeline's rig.lidar_fov)
  double range_sigma = 0.02;  // metres
  double dropout = 0.03;      // fraction of rays without a return
  double min_range = 0.1, max_range = 40.0;
  // Seconds one scan takes (0: every ray at the scan's instant). The sensor turns once per
  // sweep: a ray at azimuth fraction u of the turn is fired u·sweep_time after the start,
  // from the pose and into the scene of that time, in `sweep_slices` steps.
  double sweep_time = 0.0;
  int sweep_slices = 100;
};

struct LidarResult {
  LidarScan scan;  // points in the LiDAR frame (stamp left at 0; times after the start)
  std::vector<int> points_per_actor;  // returns on each actor (scene owner index)
};

// Unit direction of ray `index` of the endless pattern, in the LiDAR frame. Scan k uses
// indices [k·points, (k+1)·points): an R2 (plastic-number) sequence, uniform in solid
// angle, so no direction is sampled twice and coverage fills in scan after scan.
Eigen::Vector3d lidarDirection(std::int64_t index, const LidarOptions& options);

// One scan from `world_from_lidar` (the LiDAR's pose in the world: p_world = pose·p_lidar).
LidarResult simulateLidar(const Scene& scene, int num_actors, const Pose& world_from_lidar,
                          std::int64_t scan_index, const LidarOptions& options, Rng& rng);

// What the sensor sees at one instant of a sweep.
struct SweepView {
  Scene scene;
  int num_actors = 0;
  Pose world_from_lidar = Pose::Identity();
};
// The view `t` seconds after the sweep's start.
using SweepAt = std::function<SweepView(double t)>;

// One scan over options.sweep_time: the rays of scan `scan_index` (the same directions and
// random draws as simulateLidar's) in time order, each slice of the sweep from its own
// view; scan.times holds each point's time after the start (its slice's middle).
LidarResult simulateLidarSweep(const SweepAt& view_at, std::int64_t scan_index,
                               const LidarOptions& options, Rng& rng);

}  // namespace lvdot::sim
