#include "lvdot/lidar/lidar_detector.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "lvdot/core/voxel_filter.hpp"
#include "lvdot/lidar/preprocess.hpp"

namespace lvdot {

namespace {

// A per-scan seed from the configured seed and the stamp's bits: a scan thins the same
// way however many scans came before it.
std::uint64_t scanSeed(std::uint64_t seed, double stamp) {
  return seed ^ (std::bit_cast<std::uint64_t>(stamp) * 0x9E3779B97F4A7C15ULL);
}

}  // namespace

void LidarDetector::preprocessInto(const LidarScan& scan, const Pose& world_from_lidar, Cloud& out,
                                   std::size_t* non_finite) const {
  const ScanFilterConfig filter{config_.min_range, config_.max_range, config_.ground_height,
                                config_.roof_height, config_.sigma_dist};
  Rng rng(scanSeed(config_.seed, scan.stamp));
  preprocessScan(scan.points, world_from_lidar, filter, rng, out, non_finite);
}

Cloud LidarDetector::preprocess(const LidarScan& scan, const Pose& world_from_lidar,
                                std::size_t* non_finite) const {
  Cloud kept;
  preprocessInto(scan, world_from_lidar, kept, non_finite);
  return kept;
}

Cloud LidarDetector::filter(const LidarScan& scan, const Pose& world_from_lidar,
                            std::size_t* non_finite) const {
  thread_local Cloud kept;  // scratch reused between scans (see voxelDownsample)
  preprocessInto(scan, world_from_lidar, kept, non_finite);
  return capPoints(kept, config_.voxel_size, static_cast<std::size_t>(config_.max_points));
}

LidarDetections LidarDetector::detect(const LidarScan& scan, const Pose& world_from_lidar) const {
  LidarDetections out;
  out.cloud = filter(scan, world_from_lidar, &out.non_finite);
  out.detections = cluster(out.cloud, world_from_lidar);
  return out;
}

double densityScale(std::size_t returns, double solid_angle_sr, double reference_density,
                    double min_scale) {
  if (!(reference_density > 0.0) || !(solid_angle_sr > 0.0) || returns == 0) return 1.0;
  const double density = static_cast<double>(returns) / solid_angle_sr;
  return std::clamp(density / reference_density, min_scale, 1.0);
}

DbscanConfig scaledDbscan(DbscanConfig dbscan, double scale) {
  if (scale >= 1.0) return dbscan;
  dbscan.min_points = std::max(1, static_cast<int>(std::lround(dbscan.min_points * scale)));
  dbscan.min_points_far = std::max(2, static_cast<int>(std::lround(dbscan.min_points_far * scale)));
  return dbscan;
}

LidarDetections LidarDetector::detectPoints(const Cloud& world_points, const Pose& world_from_lidar,
                                            double density_scale) const {
  LidarDetections out;
  out.cloud =
      capPoints(world_points, config_.voxel_size, static_cast<std::size_t>(config_.max_points));
  out.detections = cluster(out.cloud, world_from_lidar, density_scale);
  return out;
}

std::vector<Detection> LidarDetector::cluster(const Cloud& cloud, const Pose& world_from_lidar,
                                              double density_scale) const {
  ClusterLimits limits =
      clusterLimits(config_.max_object_size, config_.min_object_height, config_.roof_height,
                    config_.structure_top_margin, config_.split);
  if (config_.keep_fov_cut && fov_.min_elevation_deg > -90.0)
    limits.cut_elevation_deg = fov_.min_elevation_deg;
  limits.ground_height = config_.ground_height;
  limits.walls = config_.walls;
  limits.groups = config_.group_split;
  limits.world_from_sensor = world_from_lidar.linear();
  return clusterAndBox(cloud, world_from_lidar.translation(),
                       scaledDbscan(config_.dbscan, density_scale), limits, box_config_,
                       kFromLidar);
}

}  // namespace lvdot
