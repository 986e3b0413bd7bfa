#pragma once
// Depth-camera detection by clustering (paper §III-B): depth image → world points → voxel
// filter → DBSCAN → whole boxes. The same DBSCAN and cluster boxing as the LiDAR path.
#include <Eigen/Core>

#include "lvdot/core/camera.hpp"
#include "lvdot/core/dbscan.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot/core/types.hpp"
#include "lvdot/detection/box_clusters.hpp"

namespace lvdot {

struct DepthDetectorConfig {
  double min_depth = 0.5;      // m, optical z; nearer, a D435i's stereo match fails
  double max_depth = 5.0;      // m; beyond, noise (σ ≈ 0.002 z², 5 cm at 5 m) blurs clusters
  int margin = 10;             // px, image border left out: stereo edges are unreliable
  int stride = 2;              // px, every stride-th row and column (~71,000 of 307,200 px)
  double ground_height = 0.2;  // m above the floor; points at or below are floor
  double roof_height = 2.0;    // m above the floor; points at or above are ceiling
  double voxel_size = 0.1;     // m, voxel filter: one point (the centroid) per voxel
  int voxel_min_points = 5;    // voxels holding fewer samples are speckle or flying pixels
  int max_points = 3000;       // cap after the voxel filter (capPoints), bounds DBSCAN's time
  // After the 0.1 m voxel filter a surface holds ~100 points/m²: a 0.3 m ball takes in
  // ~28 of them inside a surface and ~14 on its edge, so with 20 (the reference's min
  // points) surfaces are core and their rims border points. The reference's ε = 0.05 is a
  // squared distance (radius 0.22 m: ~15 per disc, below 20 on flat surfaces). 0.3 m is
  // also the LiDAR radius, so both paths cluster alike.
  DbscanConfig dbscan{0.3, 20};
  Eigen::Vector3d max_object_size{3.0, 3.0, 2.0};  // m, larger clusters are structure (walls)
  double min_object_height = 0.3;                  // m, flatter clusters are clutter on the floor
  // Clusters reaching within this of roof_height continue above the band (walls, pillars).
  double structure_top_margin = 0.05;  // m, < 0 disables
  ClusterSplitConfig split;            // a person and the cart or table they touch, apart
  WallStripConfig walls;               // a person and the wall they walk along, apart
  GroupSplitConfig group_split;        // people walking side by side, one by one
};

struct DepthDetections {
  Cloud cloud;  // the filtered world-frame cloud that was clustered
  std::vector<Detection> detections;
};

class DepthDbscanDetector {
 public:
  DepthDbscanDetector(const DepthDetectorConfig& config, const WholeBoxConfig& box_config)
      : config_(config), box_config_(box_config) {}

  // `world_from_camera` is the depth camera's (optical frame) pose at the frame's stamp.
  // An empty frame gives no detections; a frame whose size differs from `camera` throws
  // DepthFormatError (see checkIntrinsics). Non-finite depths count as no return.
  DepthDetections detect(const DepthFrame& frame, const PinholeCamera& camera,
                         const Pose& world_from_camera) const;

  // The filtering half alone: valid pixels → world → height band → voxel filter → cap.
  Cloud filter(const DepthFrame& frame, const PinholeCamera& camera,
               const Pose& world_from_camera) const;

  const DepthDetectorConfig& config() const { return config_; }

 private:
  DepthDetectorConfig config_;
  WholeBoxConfig box_config_;
};

}  // namespace lvdot
