#pragma once
// DBSCAN clustering over a sorted cell grid (CellGrid): O(N·k) for k neighbours per point.
#include <vector>

#include "lvdot/core/cloud.hpp"

namespace lvdot {

struct DbscanConfig {
  double radius = 0.3;  // m, neighbourhood radius ε (a true distance, not squared)
  int min_points = 10;  // neighbours (the point itself included) that make a core point
  // A LiDAR's returns thin out with the square of range: beyond `density_range` metres
  // from `origin` a core point needs min_points · (density_range / d)² neighbours, never
  // fewer than `min_points_far`. 0 keeps min_points everywhere (the reference).
  double density_range = 0.0;
  int min_points_far = 4;
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
};

// Labels per point: -1 noise, otherwise a cluster index 0..K-1 in order of discovery
// (points are visited in input order, so the labels are deterministic).
std::vector<int> dbscan(const Cloud& points, const DbscanConfig& config);

// Groups the points by label into clusters (noise dropped).
std::vector<Cloud> clustersFromLabels(const Cloud& points, const std::vector<int>& labels);

}  // namespace lvdot
