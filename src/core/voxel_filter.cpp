#include "lvdot/core/voxel_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "lvdot/core/voxel_hash.hpp"

namespace lvdot {

void voxelDownsample(const Cloud& cloud, double voxel_size, Cloud& out, VoxelHash& index,
                     std::vector<std::uint64_t>* voxel_keys) {
  if (cloud.empty() || !(voxel_size > 0.0)) {
    index.reset(0);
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
    std::vector<std::uint64_t> voxel_keys;
    std::size_t last_voxels = 0;
  };
  thread_local Scratch scratch;
  std::vector<Voxel>& voxels = scratch.voxels;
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
  if (voxels.size() < cloud.size()) {
    voxels.resize(cloud.size());
    scratch.voxel_keys.resize(cloud.size());
  }
  Voxel* const data = voxels.data();
  std::uint64_t* const key_of = scratch.voxel_keys.data();
  // Each point's key is computed kAhead points early and its slot prefetched then: a table
  // larger than the cache misses on every look-up, and only look-ups issued ahead overlap.
  constexpr std::uint64_t kSkip = ~0ULL;  // no voxel key has all 64 bits set
  constexpr std::size_t kAhead = 16;
  const auto keyOf = [&](std::size_t i) {
    const Point& p = cloud[i];
    if (!p.allFinite()) return kSkip;  // one NaN would poison its voxel's centroid
    const Eigen::Vector3i v = voxelOf(p, inv);
    const std::uint64_t key = voxelKey(v.x(), v.y(), v.z());
    index.prefetch(key);
    return key;
  };
  std::uint64_t ahead[kAhead];
  const std::size_t n = cloud.size();
  for (std::size_t i = 0; i < std::min(n, kAhead); ++i) ahead[i] = keyOf(i);
  int opened = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t key = ahead[i % kAhead];
    if (i + kAhead < n) ahead[i % kAhead] = keyOf(i + kAhead);
    if (key == kSkip) continue;
    const int id = index.insert(key, opened);
    const bool fresh = id == opened;
    opened += fresh ? 1 : 0;
    Voxel& voxel = data[id];
    key_of[id] = key;
    voxel.sum = (fresh ? Eigen::Vector3f::Zero() : voxel.sum) + cloud[i];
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
