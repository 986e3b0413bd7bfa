#include "lvdot/depth/depth_dbscan_detector.hpp"

#include <algorithm>
#include <cstdint>

#include "lvdot/core/depth_pixels.hpp"
#include "lvdot/core/voxel_filter.hpp"
#include "lvdot/core/voxel_hash.hpp"
#include "lvdot/depth/depth_image.hpp"

namespace lvdot {

namespace {

// Valid sampled pixels as world points inside the height band, appended to `out` (cleared
// first). A pixel's world point is z · (a_u·R₀ + b_v·R₁ + R₂) + t with R's columns R_k:
// the row's part is shared, so each pixel costs a few multiply-adds and no allocation.
void backProjectBand(DepthView view, const PinholeCamera& cam, const Pose& world_from_cam,
                     const DepthDetectorConfig& c, Cloud& out) {
  out.clear();
  const cv::Mat& depth = view.image;
  const int step = std::max(1, c.stride);
  const int u0 = std::max(0, c.margin), u1 = depth.cols - std::max(0, c.margin);
  const int v0 = u0, v1 = depth.rows - std::max(0, c.margin);
  const Eigen::Matrix3f r = world_from_cam.rotation().cast<float>();
  const Eigen::Vector3f t = world_from_cam.translation().cast<float>();
  const auto zmin = static_cast<float>(c.min_depth), zmax = static_cast<float>(c.max_depth);
  const auto ground = static_cast<float>(c.ground_height);
  const auto roof = static_cast<float>(c.roof_height);
  thread_local std::vector<Eigen::Vector3f> column_dirs;  // a_u · R₀ per sampled column
  column_dirs.clear();
  for (int u = u0; u < u1; u += step)
    column_dirs.push_back(static_cast<float>((u - cam.cx) / cam.fx) * r.col(0));
  visitDepthRows(view, [&](const auto& rows) {
    for (int v = v0; v < v1; v += step) {
      const auto row = rows[v];
      const Eigen::Vector3f base = static_cast<float>((v - cam.cy) / cam.fy) * r.col(1) + r.col(2);
      for (int u = u0, k = 0; u < u1; u += step, ++k) {
        const float z = row[u];
        if (!(z >= zmin && z <= zmax)) continue;  // also drops NaN
        const Eigen::Vector3f p = z * (column_dirs[k] + base) + t;
        if (p.z() > ground && p.z() < roof) out.push_back(p);
      }
    }
  });
}

// Centroids of the voxels holding at least `min_count` points, in first-seen order (the
// reference's occupancy threshold: isolated samples are speckle, not surfaces).
// Neighbouring pixels of a row mostly share a voxel, so points are grouped into runs of
// one voxel first: the hash sees one look-up per run and is sized by the runs.
Cloud occupiedVoxels(const Cloud& points, double voxel_size, int min_count) {
  if (points.empty() || !(voxel_size > 0.0)) return points;
  const float inv = static_cast<float>(1.0 / voxel_size);
  // Per-thread scratch kept between frames, as in voxelDownsample: fresh pages cost more
  // than the filtering.
  thread_local std::vector<std::uint64_t> keys;
  thread_local VoxelHash hash;
  thread_local std::vector<Eigen::Vector3f> sums;
  thread_local std::vector<int> counts;
  keys.resize(points.size());
  std::size_t runs = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3i v = voxelOf(points[i], inv);
    keys[i] = voxelKey(v.x(), v.y(), v.z());
    runs += i == 0 || keys[i] != keys[i - 1];
  }
  hash.reset(runs);
  sums.clear();
  counts.clear();
  int id = -1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == 0 || keys[i] != keys[i - 1]) {
      const int next = static_cast<int>(sums.size());
      id = hash.insert(keys[i], next);
      if (id == next) {
        sums.emplace_back(Eigen::Vector3f::Zero());
        counts.push_back(0);
      }
    }
    sums[id] += points[i];
    ++counts[id];
  }
  Cloud out;
  out.reserve(sums.size());
  for (std::size_t i = 0; i < sums.size(); ++i)
    if (counts[i] >= min_count) out.push_back(sums[i] / static_cast<float>(counts[i]));
  return out;
}

}  // namespace

Cloud DepthDbscanDetector::filter(const DepthFrame& frame, const PinholeCamera& camera,
                                  const Pose& world_from_camera) const {
  if (frame.depth.empty()) return {};
  checkIntrinsics(frame, camera);
  thread_local Cloud band;  // ~30,000 points a frame: reused, never reallocated
  backProjectBand(frame, camera, world_from_camera, config_, band);
  Cloud voxels = occupiedVoxels(band, config_.voxel_size, config_.voxel_min_points);
  const auto cap = static_cast<std::size_t>(std::max(config_.max_points, 0));
  if (cap == 0 || voxels.size() <= cap) return voxels;
  return capPoints(voxels, config_.voxel_size, cap);
}

DepthDetections DepthDbscanDetector::detect(const DepthFrame& frame, const PinholeCamera& camera,
                                            const Pose& world_from_camera) const {
  DepthDetections out;
  out.cloud = filter(frame, camera, world_from_camera);
  if (out.cloud.empty()) return out;
  ClusterLimits limits =
      clusterLimits(config_.max_object_size, config_.min_object_height, config_.roof_height,
                    config_.structure_top_margin, config_.split);
  limits.walls = config_.walls;
  limits.groups = config_.group_split;
  out.detections = clusterAndBox(out.cloud, world_from_camera.translation(), config_.dbscan, limits,
                                 box_config_, kFromDepth);
  return out;
}

}  // namespace lvdot
