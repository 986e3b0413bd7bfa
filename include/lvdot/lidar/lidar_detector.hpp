#pragma once
// LiDAR detection (paper §III-A): scan → filtered world cloud → DBSCAN → whole boxes.
#include <cstdint>
#include <string>

#include "lvdot/core/dbscan.hpp"
#include "lvdot/core/lidar_fov.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot/core/types.hpp"
#include "lvdot/detection/box_clusters.hpp"

namespace lvdot {

struct LidarDetectorConfig {
  double min_range = 0.3;      // m, sensor frame; closer returns hit the robot itself
  double max_range = 15.0;     // m, indoor obstacles further away do not matter yet
  double ground_height = 0.2;  // m above the floor; points at or below are floor
  double roof_height = 2.0;    // m above the floor; points at or above are ceiling
  double sigma_dist = 6.0;     // m, thinning: keep probability exp(−d/σ²)
  int max_points = 3000;       // N_max: the voxel filter caps the cloud at this many points
  double voxel_size = 0.1;     // m, starting voxel of that cap
  // Points of the scans of the last integration_s seconds are clustered together
  // (ScanWindow): at a 20 Hz LiDAR each scan with the one before it, so that DBSCAN's core
  // points, the structure check and the whole boxes see the density of 0.1 s of points,
  // which they were tuned on, at every rate. <= 0: each scan alone.
  double integration_s = 0.1;  // s
  // Returns per steradian the counts of `dbscan` were tuned on (densityScale).
  double reference_density = 3400.0;               // 1/sr
  DbscanConfig dbscan{0.3, 10, 5.0};               // radius (m), min points, density range (m)
  Eigen::Vector3d max_object_size{3.0, 3.0, 2.0};  // m, larger clusters are structure (walls)
  double min_object_height = 0.3;                  // m, flatter clusters are clutter on the floor
  // ... unless their bottom lies on the lower edge of the beams (rig.lidar_fov): cut by the
  // field of view, like a cart's top seen from 3 m (box_clusters.hpp). false: dropped too.
  bool keep_fov_cut = true;
  // Clusters reaching within this of roof_height continue above the band: walls, pillars,
  // tall shelves seen between occlusion shadows, not obstacles that move. < 0 disables.
  double structure_top_margin = 0.05;  // m
  ClusterSplitConfig split;            // a person and the cart or table they touch, apart
  WallStripConfig walls;               // a person and the wall they walk along, apart
  GroupSplitConfig group_split;        // people walking side by side, one by one
  std::uint64_t seed = 1;              // thinning seed; the scan stamp is mixed in per scan
  // A sweep takes ~0.1 s: yawing at 1 rad/s smears a point 10 m away by up to 1 m. With
  // per-point times, each point goes to the world with the body pose at its own time.
  bool deskew = true;
  // Which end of the sweep the header stamp marks ("start" or "end"), for drivers whose
  // per-point times are relative to it.
  std::string stamp_at = "start";
  // The per-point time field; "" = recognise the common drivers' (Ouster t, Velodyne time,
  // Hesai timestamp, Livox offset_time / timestamp, time_sec + time_nsec).
  std::string time_field;
};

// DBSCAN's core-point counts were tuned on `reference_density` returns per steradian (a
// Mid-360's 0.1 s: about 19,400 returns over its -7° to 52° band, 5.72 sr). A sparser
// sensor's window of `returns` over `solid_angle_sr` gets counts scaled by its density
// against that, never below `min_scale` and never above 1: near the robot a denser
// sensor's cloud is thinned to the voxel cap's density anyway (measured: twice the
// density scores within 0.011 F1, half of it 0.028 lower with the counts unscaled, within
// 0.018 scaled). reference_density <= 0: 1.
double densityScale(std::size_t returns, double solid_angle_sr, double reference_density,
                    double min_scale = 0.25);

// The counts of `dbscan` scaled by `scale` (rounded, at least 1 and 2).
DbscanConfig scaledDbscan(DbscanConfig dbscan, double scale);

struct LidarDetections {
  Cloud cloud;  // the filtered world-frame cloud that was clustered
  std::vector<Detection> detections;
  std::size_t non_finite = 0;  // points dropped as NaN/inf
};

class LidarDetector {
 public:
  // `fov`: the LiDAR's elevation band (rig.lidar_fov).
  LidarDetector(const LidarDetectorConfig& config, const WholeBoxConfig& box_config,
                const LidarFov& fov = {})
      : config_(config), box_config_(box_config), fov_(fov) {}

  // `world_from_lidar` is the LiDAR pose in the world at the scan's stamp.
  LidarDetections detect(const LidarScan& scan, const Pose& world_from_lidar) const;

  // The filtering half alone (range, world, height band, thinning, cap).
  Cloud filter(const LidarScan& scan, const Pose& world_from_lidar, std::size_t* non_finite) const;

  // The two halves apart, for points of several scans clustered together (ScanWindow): the
  // scan's world points within range and height band, thinned; then the cap and the
  // clustering of `world_points` seen from `world_from_lidar` (the newest scan's pose).
  Cloud preprocess(const LidarScan& scan, const Pose& world_from_lidar,
                   std::size_t* non_finite) const;
  // `density_scale` (densityScale) scales DBSCAN's core-point counts.
  LidarDetections detectPoints(const Cloud& world_points, const Pose& world_from_lidar,
                               double density_scale = 1.0) const;

 private:
  // Range, world, height band and thinning of the scan into `out` (cleared first).
  void preprocessInto(const LidarScan& scan, const Pose& world_from_lidar, Cloud& out,
                      std::size_t* non_finite) const;
  std::vector<Detection> cluster(const Cloud& cloud, const Pose& world_from_lidar,
                                 double density_scale = 1.0) const;

  LidarDetectorConfig config_;
  WholeBoxConfig box_config_;
  LidarFov fov_;
};

}  // namespace lvdot
