#pragma once
// The LiDAR's field of view in elevation: the band its beams cover, in its own frame. One
// rig-level setting (rig.lidar_fov) used by the LiDAR detector's cut-by-the-beams test of
// flat clusters, the fusion's LiDAR coverage, DBSCAN's density scaling and the simulator.

namespace lvdot {

struct LidarFov {
  double min_elevation_deg = -7.0;  // lower beam edge (Livox Mid-360)
  double max_elevation_deg = 52.0;  // upper beam edge
  // The band's solid angle, full circle in azimuth (sr): 5.72 for the Mid-360's.
  double solidAngle() const;
};

}  // namespace lvdot
