#pragma once
// Where the LiDAR would have seen an obstacle: the fusion drops a visual box there when no
// LiDAR box confirms it (paper Algorithm 1), and keeps it where the LiDAR is blind.
#include <Eigen/Core>

#include "lvdot/core/box.hpp"
#include "lvdot/core/lidar_fov.hpp"

namespace lvdot {

struct LidarCoverage {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // LiDAR centre, world frame
  // The LiDAR's orientation in the world: its elevation band is in its own frame
  // (beam_edge.hpp), so a pitched or rolled sensor's coverage is where its beams are.
  Eigen::Matrix3d world_from_lidar = Eigen::Matrix3d::Identity();
  // Horizontal distance from the origin. Within a metre the Mid-360's -7° lower edge
  // passes above a person's knees but still hits the torso, so near boxes count too.
  double min_range = 0.3, max_range = 15.0;  // m
  // Elevation band of the beams, in the LiDAR's frame: the rig's (rig.lidar_fov, set per
  // tick by fuse() from FusionInput::lidar_fov).
  LidarFov fov;
  // A box is covered when at least this much of its height lies inside the beam band at
  // its distance: a few centimetres of a box's top in view give the LiDAR too few returns.
  double min_visible_height = 0.3;  // m

  bool covers(const Box3& box) const;
};

}  // namespace lvdot
