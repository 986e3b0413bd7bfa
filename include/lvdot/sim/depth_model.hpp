#pragma once
// A RealSense D435i-like depth camera: z-depth in metres (CV_32FC1), noise growing with
// z², random holes, holes and flying pixels along depth discontinuities, nothing beyond the
// maximum range.
#include <vector>

#include "lvdot/core/camera.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot/core/rng.hpp"
#include "lvdot/core/types.hpp"
#include "lvdot/sim/scene.hpp"

namespace lvdot::sim {

struct DepthOptions {
  bool enabled = true;
  double rate = 15.0;           // frames per second (up to 30)
  double stamp_offset = 0.02;   // seconds after the LiDAR's stamps
  double noise_coeff = 0.002;   // sigma = noise_coeff · z², metres
  double hole_rate = 0.02;      // random pixels without a return
  double edge_hole_prob = 0.5;  // far-side pixel at a depth jump left empty
  double edge_jump = 0.05;      // jump threshold: edge_jump · z + edge_jump metres
  // Flying pixels: a far-side pixel at a depth jump that is not left empty reads, with
  // this chance, a depth between the two sides (uniform in the middle 80 %), as a D435i's
  // stereo matcher blends a person with the wall behind; with edge_hole_prob 0.5 that is
  // 4 % of the edge pixels. 0: none.
  double flying_pixel_prob = 0.08;
  double min_range = 0.2, max_range = 10.0;
};

struct DepthResult {
  DepthFrame frame;                   // stamp left at 0
  std::vector<int> pixels_per_actor;  // valid pixels on each actor (scene owner index)
};

// Renders the scene from `world_from_cam` (optical frame: x right, y down, z forward).
// Analytic room planes everywhere, solids only inside their projected rectangles.
DepthResult renderDepth(const Scene& scene, int num_actors, const Pose& world_from_cam,
                        const PinholeCamera& camera, const DepthOptions& options, Rng& rng);

}  // namespace lvdot::sim
