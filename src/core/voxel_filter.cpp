#include "lvdot/core/voxel_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "lvdot/core/voxel_hash.hpp"

namespace lvdot {

Cloud voxelDownsample(const Cloud& cloud, double voxel_size) {
  if (cloud.empty() || !(voxel_size > 0.0)) return cloud;
  const float inv = static_cast<float>(1.0 / voxel_size);
  // Per-thread scratch kept between calls: fresh pages for the table and sums cost more
  // than the filtering itself. Results depend only on the arguments.
  thread_local VoxelHash hash;
  // Sum and count side by side, for one cache miss per point in a large cloud.
  struct Voxel {
    Eigen::Vector3f sum;  // float: a voxel holds few points
    int count;
  };
  thread_local std::vector<Voxel> voxels;
  thread_local std::vector<std::uint64_t> keys;
  thread_local std::vector<int> kept;  // indices of the finite points
  keys.clear();
  kept.clear();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Point& p = cloud[i];
    if (!p.allFinite()) continue;  // one NaN would poison its voxel's centroid
    const Eigen::Vector3i v = voxelOf(p, inv);
    keys.push_back(voxelKey(v.x(), v.y(), v.z()));
    kept.push_back(static_cast<int>(i));
  }
  // Sized for a guess of the voxels, not for the points: it grows when needed, and a table
  // for 110,000 points would be 16 times the 7,800 voxels they fill.
  hash.reset(std::min<std::size_t>(cloud.size(), 4096));
  voxels.clear();
  constexpr std::size_t kAhead = 16;  // look-ups in flight
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (k + kAhead < keys.size()) hash.prefetch(keys[k + kAhead]);
    const int next = static_cast<int>(voxels.size());
    const int id = hash.insert(keys[k], next);
    if (id == next) voxels.push_back({Eigen::Vector3f::Zero(), 0});
    Voxel& voxel = voxels[static_cast<std::size_t>(id)];
    voxel.sum += cloud[static_cast<std::size_t>(kept[k])];
    ++voxel.count;
  }
  Cloud out(voxels.size());
  for (std::size_t i = 0; i < voxels.size(); ++i)
    out[i] = voxels[i].sum / static_cast<float>(voxels[i].count);
  return out;
}

Cloud capPoints(const Cloud& cloud, double voxel_size, std::size_t max_points) {
  if (cloud.size() <= max_points || max_points == 0) return cloud;
  double voxel = voxel_size > 0.0 ? voxel_size : 0.05;
  Cloud out = voxelDownsample(cloud, voxel);
  // Scanned surfaces keep about (1/voxel)² points, so one resize usually lands under the
  // cap; a few more steps of 10 % cover clouds that are not surface-like. Coarser passes
  // filter the previous result, which is already small.
  for (int step = 0; out.size() > max_points && step < 12; ++step) {
    const double ratio = static_cast<double>(out.size()) / static_cast<double>(max_points);
    voxel *= std::max(1.1, std::sqrt(ratio) * 1.02);
    out = voxelDownsample(out, voxel);
  }
  return out;
}

}  // namespace lvdot
