#pragma once
// From clusters of world points to 3D detections: size limits that reject structure and
// clutter, the person/low-object split, and whole-object boxes. Shared by the LiDAR and
// depth-camera detectors.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "lvdot/core/dbscan.hpp"
#include "lvdot/core/types.hpp"
#include "lvdot/detection/cluster_split.hpp"
#include "lvdot/detection/group_split.hpp"
#include "lvdot/detection/wall_strip.hpp"
#include "lvdot/detection/whole_box.hpp"

namespace lvdot {

// Boxes for clusters of world points seen from `viewpoint`, rejecting structure and clutter
// by size; shared by the LiDAR and depth-camera detectors.
struct ClusterLimits {
  Eigen::Vector3d max_size{3.0, 3.0, 2.0};  // m, visible box
  double min_height = 0.3;                  // m, visible box
  double max_top = 1e9;                     // m, world z the visible top must stay below
  ClusterSplitConfig split{false, 1.2, 0.05, 8};
  // Clusters too large or reaching the roof band lose their walls and are clustered again
  // (clusterAndBox): a person walking along a wall is not dropped with it.
  WallStripConfig walls{false};
  GroupSplitConfig groups{false};  // people side by side, split before the person/low split
  // The sensor's lower beam edge (elevation from the viewpoint, degrees; NaN: none). A
  // cluster flatter than min_height whose bottom lies on that edge, above the floor band,
  // was cut by the field of view — the top of a cart or a chair seen from close by — not
  // flat clutter: it is kept, and its whole box reaches the floor.
  double cut_elevation_deg = std::numeric_limits<double>::quiet_NaN();
  double cut_margin = 0.1;     // m, a bottom this close above the edge lies on it
  double ground_height = 0.2;  // m, height of the floor band's top (cut there: flat)
  // The sensor's orientation in the world: the beam edge is an elevation in its own frame
  // (beam_edge.hpp), so a pitched or rolled LiDAR's edge is found where it is.
  Eigen::Matrix3d world_from_sensor = Eigen::Matrix3d::Identity();
};

// Whether a visible box's bottom lies on the lower beam edge of `limits` (see there).
bool cutByBeams(const Box3& visible, const Eigen::Vector3d& viewpoint, const ClusterLimits& limits);

std::vector<Detection> boxClusters(std::vector<Cloud> clusters, const Eigen::Vector3d& viewpoint,
                                   const ClusterLimits& limits, const WholeBoxConfig& box_config,
                                   std::uint8_t source);

// Limits of a detector with a world height band: a visible top within
// `structure_top_margin` of `roof_height` marks structure (< 0: no such check).
ClusterLimits clusterLimits(const Eigen::Vector3d& max_size, double min_height, double roof_height,
                            double structure_top_margin, const ClusterSplitConfig& split);

// DBSCAN of a world cloud seen from `viewpoint` (the range-adaptive min points count from
// there), then boxClusters: the step both the LiDAR and the depth detector end with.
std::vector<Detection> clusterAndBox(const Cloud& cloud, const Eigen::Vector3d& viewpoint,
                                     DbscanConfig dbscan, const ClusterLimits& limits,
                                     const WholeBoxConfig& box_config, std::uint8_t source);

}  // namespace lvdot
