#pragma once
// Parameters of the U-depth detector (paper §III-B; Oleynikova et al., ICRA 2015), with the
// reference implementation's values where it has them.
#include <Eigen/Core>

#include "lvdot/detection/cluster_split.hpp"
#include "lvdot/detection/group_split.hpp"

namespace lvdot {

struct UDepthConfig {
  // U-depth map: one histogram of depth per column group, a bird's-eye view of the image.
  double min_depth = 0.5;  // m, nearer pixels are ignored (the D435i's blind range)
  double max_depth = 5.0;  // m, further pixels are ignored (the reference's range)
  int depth_bins = 120;    // U-map rows: 3.75 cm bins over 0.5–5 m (the reference: 120)
  int column_bin = 2;      // image columns per U-map column (the reference halves the width)
  int row_stride = 2;      // every row_stride-th image row is counted (reference pixel stride 2)

  // Smoothing: a Gaussian over (columns, depth bins) gathers a surface whose depth noise
  // (σ = 0.002 z², 5 cm at 5 m) spreads it over neighbouring bins, and fills holes. The
  // reference's 5 × 9 kernel with σ 10 is nearly a box filter that divides a surface's
  // peak by ~9; this one keeps 40 % of a single-bin peak.
  int blur_columns = 3;  // kernel width in U-map columns (odd)
  int blur_bins = 5;     // kernel height in depth bins (odd)
  double blur_sigma_columns = 0.8;
  double blur_sigma_bins = 1.0;

  // Obstacle cells: an object of height h at depth z covers f_y·h/z image rows of a column,
  // so a cell is an obstacle cell when its smoothed count reaches
  //   threshold_factor · min(f_y · min_obstacle_height / z, rows / 2) · column_bin / row_stride.
  // With factor 0.3 and the kernel above a flat face qualifies from about 0.4 m tall; the
  // cap keeps near objects that fill the view detectable. The floor gives f_y·H·Δz/z² per
  // cell (H camera height, Δz bin width), far below this at every depth.
  double min_obstacle_height = 0.5;  // m
  double threshold_factor = 0.3;

  // Line grouping: runs of obstacle cells longer than this many U-map columns are line
  // segments (the reference: > 6); segments in neighbouring bins that overlap in columns
  // form one region.
  int min_line_columns = 6;
  // The region's depth span, measured from its nearest bin, is stretched by this factor
  // when gating the image pixels that belong to it: the far part of an object (its sides,
  // seen at a grazing angle, or what an occluder hides) has too few pixels per bin to
  // pass the threshold, so the U-map span underestimates it (the reference: ×1.3).
  double occlusion_allowance = 1.3;
  // The gate is widened on both sides by gate_sigmas standard deviations of the depth
  // noise, modelled as σ = depth_noise · z² (a D435i: about 0.002). Without it a surface
  // whose noise exceeds one bin drops in and out of a narrow gate, and a wall seen
  // obliquely breaks into short vertical runs that look like thin objects.
  double depth_noise = 0.002;  // 1/m
  double gate_sigmas = 2.0;

  // Height by depth continuity: vertical runs of pixels inside the region's depth gate,
  // bridging up to max_gap_rows rows of holes or other depths, at least min_run_rows long
  // (the reference checks 15 rows); the longest is where the obstacle is seen, and every
  // column adds its longest run overlapping that one (udepth_pixels.hpp).
  int min_run_rows = 15;
  int max_gap_rows = 3;
  int search_column_step = 2;  // image columns sampled by the height search

  // Region pixels become a small world cloud (at most max_points, sampled on a grid) that
  // gives the visible box and the whole-object box (detection/whole_box.hpp).
  int max_points = 800;
  // false: the reference's box instead — the 2D box's extent at the region's depth span
  // (centre depth (near + far) / 2), in the world, extended to the floor. On the simulated
  // office its mean IoU with the people's truth boxes is 0.34, against 0.82 (UDepthSim).
  bool box_from_points = true;

  // World-frame rejection, as the LiDAR detector (heights above the floor, as there: the
  // pipeline detects in the floor's frame, pipeline.hpp): points at or below ground_height are
  // floor, regions whose pixels reach roof_height − structure_top_margin are walls or
  // pillars, larger or flatter visible boxes are structure or clutter.
  double ground_height = 0.2;                      // m
  double roof_height = 2.0;                        // m
  double structure_top_margin = 0.05;              // m, < 0 disables the check
  Eigen::Vector3d max_object_size{3.0, 3.0, 2.0};  // m, visible box
  double min_object_height = 0.3;                  // m, visible box
  ClusterSplitConfig split;                        // a person and the cart they touch, apart
  GroupSplitConfig group_split;                    // people walking side by side, one by one

  bool keep_map = false;  // return the smoothed U-map in the result (debug pictures)
};

}  // namespace lvdot
