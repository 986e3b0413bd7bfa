#pragma once
// A cloud's voxel centroids (voxelDownsample's points, bit for bit) with fixed-radius "is
// anything near?" queries through the filter's own voxel table. The tracker's reference
// scene is filtered and then queried a few hundred times a tick: looking the queries up in
// the filter's table costs less than building a second grid over the ~5,500 centroids
// (BM_Tracking, docs/benchmarks.md).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lvdot/core/cloud.hpp"
#include "lvdot/core/voxel_hash.hpp"

namespace lvdot {

class CentroidGrid {
 public:
  // Filters `cloud` at `voxel` (> 0; otherwise the grid is empty), reusing the storage.
  void assign(const Cloud& cloud, double voxel);

  // True when some centroid lies within `radius` of p (any radius > 0): the same answer as
  // a NeighborGrid of points().
  bool hasNeighbor(const Point& p, double radius) const;
  const Cloud& points() const { return centroids_; }
  std::size_t size() const { return centroids_.size(); }

 private:
  bool near(std::size_t centroid, const Point& p, float r2) const {
    return (centroids_[centroid] - p).squaredNorm() <= r2;
  }

  float inv_voxel_ = 1.0f;  // as the filter computes it: voxelOf(p, inv_voxel_)
  VoxelHash index_;         // voxel key -> centroid
  Cloud centroids_;
  std::vector<std::uint64_t> keys_;  // each centroid's voxel key
  // Centroids not inside their own voxel (float rounding at a face; far voxels whose keys
  // alias): looked at by every query, so none is missed. Usually empty.
  std::vector<std::size_t> strays_;
};

}  // namespace lvdot
