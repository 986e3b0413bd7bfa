#pragma once
// People who walk along a wall: within DBSCAN's 0.3 m of it, a person joins the wall's
// cluster, which is then too large to be an obstacle and is dropped as structure, person
// and all (in a 3 m corridor most walkers are 0.2–0.3 m from a wall). From such a cluster
// the walls are taken out — vertical planes found by RANSAC on the bird's-eye points, each
// long enough to be a wall — and what is left is clustered again.
#include "lvdot/core/cloud.hpp"

namespace lvdot {

struct WallStripConfig {
  bool enabled = true;
  double inlier_distance = 0.1;  // m from the plane: the wall's points (range noise ~0.02 m)
  double min_length = 1.5;       // m along the plane its inliers must span: a wall, not a body
  double min_fraction = 0.3;     // of the cluster's points a plane must hold
  int max_planes = 3;            // a corner is two walls, a niche three
  int iterations = 64;           // RANSAC trials per plane (deterministic: fixed seed)
};

// The points of `cluster` that lie on none of its walls (all of them when it has none).
Cloud stripWalls(const Cloud& cluster, const WallStripConfig& config);

}  // namespace lvdot
