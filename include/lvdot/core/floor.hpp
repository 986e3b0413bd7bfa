#pragma once
// The floor under the robot (docs/design.md "Floor"): per scan a robust plane through the
// lowest flat returns near the robot, in the gravity-aligned world the odometry gives,
// smoothed over time. Height bands (floor, ceiling, split heights, whole boxes' floor) are
// measured from it, so an odometry whose origin is not on the floor (FAST-LIO's
// camera_init sits at the LiDAR) works.
#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <string>

#include "lvdot/core/camera.hpp"
#include "lvdot/core/cloud.hpp"
#include "lvdot/core/depth_pixels.hpp"
#include "lvdot/core/pose.hpp"

namespace lvdot {

struct FloorConfig {
  double cell_size = 0.5;  // m, grid of the fit, in x and y
  // Horizontal distance from the sensor of the returns used: the floor near the robot.
  double min_radius = 0.3, max_radius = 8.0;  // m
  // A cell's floor is its cell_points-th lowest return: fewer strays below the floor
  // (multipath, noise) do not pull it down.
  int cell_points = 3;
  // A cell is flat (floor-like) when its returns within layer of that low spread at least
  // min_spread (standard deviation along the narrower horizontal axis): a wall's or a
  // leg's lowest returns lie on a line or a small arc, and the lowest returns of every
  // vertical surface sit on the sensor's lower beam edge, which would fake a floor there.
  double layer = 0.05;            // m
  double min_spread = 0.08;       // m (a full 0.5 m cell: 0.14)
  int min_cells = 6;              // flat cells a fit needs as inliers
  double inlier_distance = 0.05;  // m from the plane
  double max_slope_deg = 10.0;    // steeper planes are no floor (ramps are a few degrees)
  int iterations = 64;            // RANSAC samples (seeded: the same scan, the same fit)
  double smoothing_s = 1.0;       // s, time constant of the smoothing over scans
};

// One scan's fit: the floor's height straight below `origin`, and what it rests on.
struct FloorFit {
  bool found = false;
  double height = 0.0;  // m, world z of the plane below the origin
  double slope_deg = 0.0;
  int cells = 0;    // flat cells in reach
  int inliers = 0;  // of them on the plane
};

// The fit to `points` (world frame) seen from `origin` (the sensor, world frame): only
// points below the origin, within [min_radius, max_radius] horizontally, count.
FloorFit fitFloor(const Cloud& points, const Eigen::Vector3d& origin, const FloorConfig& config);

// Floor height over time: the first fit is taken as it is, later ones are blended in with
// weight 1 - exp(-dt / smoothing_s) (dt between stamps). Without a fit the last height is
// kept (before the first: `initial`, rig.floor_z) and the scan counted.
class FloorEstimator {
 public:
  FloorEstimator(const FloorConfig& config, double initial) : config_(config), height_(initial) {}

  // Takes the fit of the scan at `stamp`; returns the floor height to use for it.
  double update(double stamp, const FloorFit& fit);
  double height() const { return height_; }
  bool estimated() const { return have_fit_; }
  long fits() const { return fits_; }
  long misses() const { return misses_; }  // scans without a floor in view

 private:
  FloorConfig config_;
  double height_ = 0.0;
  double last_stamp_ = 0.0;
  bool have_fit_ = false;
  long fits_ = 0, misses_ = 0;
};

// The fit's input from one sensor, appended to `out`: every `stride`-th return of a scan
// (sensor frame) or every `stride`-th row and column of a depth image (CV_32FC1 metres or
// CV_16UC1 units, depth_pixels.hpp; 0 or NaN:
// no return; nearer than 0.3 m or beyond `max_depth` left out), moved to the world.
void appendScanSamples(const Cloud& sensor_points, const Pose& world_from_sensor, int stride,
                       Cloud& out);
void appendDepthSamples(DepthView depth, const PinholeCamera& camera, const Pose& world_from_camera,
                        int stride, double max_depth, Cloud& out);

// "auto" or "fixed" (pipeline.floor); false for anything else.
bool validFloorMode(const std::string& mode);

}  // namespace lvdot
