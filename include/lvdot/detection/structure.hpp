#pragma once
// The structure settings the three detectors (LiDAR, depth DBSCAN, U-depth) share: what is
// floor, ceiling, wall and clutter, and how a cluster is split. One block of the
// configuration (`structure`), copied into each detector's own config by withStructure:
// their meanings cannot differ between the detectors.
#include <Eigen/Core>

#include "lvdot/depth/depth_dbscan_detector.hpp"
#include "lvdot/depth/udepth_config.hpp"
#include "lvdot/detection/cluster_split.hpp"
#include "lvdot/detection/group_split.hpp"
#include "lvdot/lidar/lidar_detector.hpp"

namespace lvdot {

struct StructureConfig {
  // The height band, above the floor (pipeline.floor): at or below ground_height a point is
  // floor, at or above roof_height ceiling.
  double ground_height = 0.2;  // m
  double roof_height = 2.0;    // m
  // Clusters (U-depth: regions) reaching within this of roof_height continue above the
  // band: walls, pillars, tall shelves, not obstacles that move. < 0 disables.
  double top_margin = 0.05;                        // m
  Eigen::Vector3d max_object_size{3.0, 3.0, 2.0};  // m, larger visible boxes are structure
  double min_object_height = 0.3;                  // m, flatter ones are clutter on the floor
  ClusterSplitConfig split;                        // a person and the cart or table they touch
  GroupSplitConfig group_split;                    // people walking side by side, one by one
};

// `config` with the structure settings of `structure`.
LidarDetectorConfig withStructure(LidarDetectorConfig config, const StructureConfig& structure);
DepthDetectorConfig withStructure(DepthDetectorConfig config, const StructureConfig& structure);
UDepthConfig withStructure(UDepthConfig config, const StructureConfig& structure);

}  // namespace lvdot
