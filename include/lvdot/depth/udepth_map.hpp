#pragma once
// The U-depth map: per group of image columns, a histogram of depth. Its rows are depth
// bins and its columns image columns, so it is a bird's-eye view of what the camera sees:
// an upright obstacle piles all its pixels of a column into one bin.
#include <opencv2/core/mat.hpp>
#include <vector>

#include "lvdot/core/camera.hpp"
#include "lvdot/core/depth_pixels.hpp"
#include "lvdot/depth/udepth_config.hpp"

namespace lvdot {

// Uniform depth bins over [min_depth, max_depth).
struct UDepthBins {
  double min_depth = 0.5, max_depth = 5.0;
  int bins = 120;

  double width() const { return (max_depth - min_depth) / bins; }
  double nearEdge(int bin) const { return min_depth + bin * width(); }
  double center(int bin) const { return min_depth + (bin + 0.5) * width(); }
  bool valid() const { return bins > 0 && max_depth > min_depth && min_depth >= 0.0; }
};

UDepthBins binsOf(const UDepthConfig& config);

// Fills `counts` (CV_32FC1, bins × ceil(width / column_bin)) with the number of sampled
// pixels per (depth bin, column group) and `smoothed` with its Gaussian blur. Depths
// outside [min_depth, max_depth), NaN and infinities are not counted. `depth` must be
// CV_32FC1 metres or CV_16UC1 units (nothing counted otherwise). The matrices keep their
// memory when they already have the right size.
void buildUDepthMap(DepthView depth, const UDepthConfig& config, cv::Mat& counts,
                    cv::Mat& smoothed);

// Per depth bin, the smoothed count from which a cell is an obstacle cell (see
// UDepthConfig::threshold_factor): it falls as 1/z because far objects cover fewer rows.
std::vector<float> obstacleThresholds(const UDepthConfig& config, const PinholeCamera& camera);

}  // namespace lvdot
