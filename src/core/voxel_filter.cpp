#include "lvdot/core/voxel_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "lvdot/core/voxel_hash.hpp"

namespace lvdot {

void voxelDownsample(const Cloud& cloud, double voxel_size, Cloud& out, VoxelHash& index,
                     std::vector<std::uint64_t>* voxel_keys) {
  index.reset(0);
  if (cloud.empty() || !(voxel_size > 0.0)) {
    out.assign(cloud.begin(), cloud.end());
    if (voxel_keys) voxel_keys->clear();
    return;
  }
  const float inv = static_cast<float>(1.0 / voxel_size);
  // Per-thread scratch kept between calls: fresh pages for the sums cost more than the
  // filtering itself. Results depend only on the arguments. One thread-local look-up:
  // each access to a thread_local is one more in the loops below.
  struct Voxel {
    Eigen::Vector3f sum;  // float: a voxel holds few points
    int count;            // sum and count side by side: one cache miss per point
  };
  struct Scratch {
    std::vector<Voxel> voxels;
    std::vector<std::uint64_t> keys;
    std::vector<int> kept;  // indices of the finite points
    std::vector<std::uint64_t> voxel_keys;
    std::size_t last_voxels = 0;
  };
  thread_local Scratch scratch;
  std::vector<Voxel>& voxels = scratch.voxels;
  std::vector<std::uint64_t>& keys = scratch.keys;
  std::vector<int>& kept = scratch.kept;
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
  // for 110,000 points would be 16 times the 7,800 voxels they fill. The guess is the last
  // call's count when that was larger: a caller filtering like clouds (the tracker's
  // reference, ~5,500 voxels) then pays no growth each call. The table's size changes
  // nothing in the output (voxels in first-seen order).
  index.reset(
      std::min<std::size_t>(cloud.size(), std::max<std::size_t>(4096, scratch.last_voxels)));
  // Room for every point to open a voxel, so that a new voxel is a select, not a branch:
  // whether a point opens one is a coin flip in a sparse cloud, and mispredicting it was a
  // third of the loop. (0 + p, not p: the same bits as summing from zero, -0 included.)
  if (voxels.size() < keys.size()) {
    voxels.resize(keys.size());
    scratch.voxel_keys.resize(keys.size());
  }
  Voxel* const data = voxels.data();
  std::uint64_t* const key_of = scratch.voxel_keys.data();
  int opened = 0;
  constexpr std::size_t kAhead = 16;  // look-ups in flight
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (k + kAhead < keys.size()) index.prefetch(keys[k + kAhead]);
    const int id = index.insert(keys[k], opened);
    const bool fresh = id == opened;
    opened += fresh ? 1 : 0;
    Voxel& voxel = data[id];
    key_of[id] = keys[k];
    voxel.sum =
        (fresh ? Eigen::Vector3f::Zero() : voxel.sum) + cloud[static_cast<std::size_t>(kept[k])];
    voxel.count = (fresh ? 0 : voxel.count) + 1;
  }
  const auto count = static_cast<std::size_t>(opened);
  scratch.last_voxels = count;
  out.resize(count);
  for (std::size_t i = 0; i < count; ++i)
    out[i] = voxels[i].sum / static_cast<float>(voxels[i].count);
  if (voxel_keys)
    voxel_keys->assign(scratch.voxel_keys.begin(), scratch.voxel_keys.begin() + opened);
}

Cloud voxelDownsample(const Cloud& cloud, double voxel_size) {
  if (cloud.empty() || !(voxel_size > 0.0)) return cloud;
  thread_local VoxelHash index;  // kept between calls, as the scratch above
  Cloud out;
  voxelDownsample(cloud, voxel_size, out, index);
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
