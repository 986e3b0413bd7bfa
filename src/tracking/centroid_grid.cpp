#include "lvdot/tracking/centroid_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "lvdot/core/voxel_filter.hpp"

namespace lvdot {

void CentroidGrid::assign(const Cloud& cloud, double voxel) {
  centroids_.clear();
  strays_.clear();
  if (!(voxel > 0.0)) {
    index_.reset(0);
    return;
  }
  inv_voxel_ = static_cast<float>(1.0 / voxel);  // the filter's own factor
  voxelDownsample(cloud, voxel, centroids_, index_, &keys_);
  for (std::size_t i = 0; i < centroids_.size(); ++i) {
    const Eigen::Vector3i v = voxelOf(centroids_[i], inv_voxel_);
    if (voxelKey(v.x(), v.y(), v.z()) != keys_[i]) strays_.push_back(i);
  }
}

// Every centroid within radius lies in a voxel the box [p - reach, p + reach] overlaps:
// voxelOf is monotone, and `reach` exceeds the radius by more than the float rounding of
// the distance test and of p ± reach.
bool CentroidGrid::hasNeighbor(const Point& p, double radius) const {
  if (centroids_.empty() || !p.allFinite() || !(radius > 0.0)) return false;
  const float r2 = static_cast<float>(radius * radius);
  for (const std::size_t s : strays_)
    if (near(s, p, r2)) return true;
  const auto look = [&](int x, int y, int z) {
    const int id = index_.find(voxelKey(x, y, z));
    return id >= 0 && near(static_cast<std::size_t>(id), p, r2);
  };
  // The point's own voxel first: for a static point that is where its neighbour usually is.
  const Eigen::Vector3i own = voxelOf(p, inv_voxel_);
  if (look(own.x(), own.y(), own.z())) return true;
  const float reach = static_cast<float>(radius) * 1.001f + 1e-3f + 1e-5f * p.cwiseAbs().maxCoeff();
  const Eigen::Vector3f span = Eigen::Vector3f::Constant(reach);
  const Eigen::Vector3i lo = voxelOf(p - span, inv_voxel_), hi = voxelOf(p + span, inv_voxel_);
  const Eigen::Vector3i count = hi - lo + Eigen::Vector3i::Ones();
  if (static_cast<double>(count.x()) * count.y() * count.z() > 1000.0) {
    // A radius far larger than the voxels: scanning everything is cheaper than the voxels.
    for (std::size_t i = 0; i < centroids_.size(); ++i)
      if (near(i, p, r2)) return true;
    return false;
  }
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int z = lo.z(); z <= hi.z(); ++z)
        if ((x != own.x() || y != own.y() || z != own.z()) && look(x, y, z)) return true;
  return false;
}

}  // namespace lvdot
