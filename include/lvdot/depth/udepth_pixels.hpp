#pragma once
// Back from a U-map region to the depth image: the rows the obstacle covers (height by
// depth continuity) and the world points of its pixels. Every image access is bounded by
// the image: rectangles are clipped first, loops never step past them.
#include <opencv2/core/mat.hpp>
#include <optional>

#include "lvdot/core/box.hpp"
#include "lvdot/core/camera.hpp"
#include "lvdot/core/cloud.hpp"
#include "lvdot/core/depth_pixels.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot/depth/udepth_config.hpp"

namespace lvdot {

// The depths [near, far] (metres) that belong to a region.
struct DepthGate {
  float near = 0.0f, far = 0.0f;
  bool contains(float z) const { return z >= near && z <= far; }  // false for NaN
};

// Both read a CV_32FC1 (metres) or CV_16UC1 (units) image; another type has no pixels.

// Image box (pixel edges: x2, y2 one past the last pixel) of the obstacle in image columns
// u0..u1 (inclusive, clipped to the image), by depth continuity: vertical runs of gated
// pixels (bridging up to max_gap_rows others) of at least min_run_rows rows; the longest
// run is where the obstacle is seen, and each sampled column adds its longest run that
// overlaps that one. None when no column has a run.
std::optional<Box2> searchHeight(DepthView depth, int u0, int u1, const DepthGate& gate,
                                 const UDepthConfig& config);

// World points of the gated pixels inside `box`, on a grid of at most about max_points
// cells, keeping those strictly between ground_height and roof_height. `*top` receives
// the highest world z of all gated pixels sampled (band or not): structure reaches the
// roof. `out` is cleared first.
void regionCloud(DepthView depth, const PinholeCamera& camera, const Pose& world_from_camera,
                 const Box2& box, const DepthGate& gate, const UDepthConfig& config, Cloud& out,
                 double* top);

}  // namespace lvdot
