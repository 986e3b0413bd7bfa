#pragma once
// Voxel-grid downsampling, and a cap on the number of points it leaves.
#include <cstdint>
#include <vector>

#include "lvdot/core/cloud.hpp"
#include "lvdot/core/voxel_hash.hpp"

namespace lvdot {

// One point per occupied voxel (the centroid of its points), voxels in first-seen order;
// non-finite points are dropped.
Cloud voxelDownsample(const Cloud& cloud, double voxel_size);
// The same into `out` (its memory reused), leaving in `index` each voxel's key
// (voxelKey(voxelOf(p, 1 / voxel_size))) -> the index of its centroid in `out`. The
// points are the same as above, bit for bit; with no filtering (empty cloud, size <= 0) the
// index is empty.
// With `voxel_keys`, each centroid's voxel key too, in the order of `out`.
void voxelDownsample(const Cloud& cloud, double voxel_size, Cloud& out, VoxelHash& index,
                     std::vector<std::uint64_t>* voxel_keys = nullptr);

// Voxel-filters only when the cloud has more than `max_points` points, growing the voxel
// from `voxel_size` until at most `max_points` remain (paper §III-A, N_max).
Cloud capPoints(const Cloud& cloud, double voxel_size, std::size_t max_points);

}  // namespace lvdot
