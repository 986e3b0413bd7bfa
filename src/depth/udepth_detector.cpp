#include "lvdot/depth/udepth_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "lvdot/depth/udepth_map.hpp"
#include "lvdot/depth/udepth_pixels.hpp"
#include "lvdot/detection/box_clusters.hpp"

namespace lvdot {

namespace {

// The depths that belong to a region: from its nearest bin over its span stretched by the
// occlusion allowance, widened by the depth noise at either end.
DepthGate gateOf(const UDepthRegion& region, const UDepthBins& bins, const UDepthConfig& config) {
  const double near = bins.nearEdge(region.bin0);
  const double far =
      near + std::max(config.occlusion_allowance, 1.0) * region.binCount() * bins.width();
  const auto margin = [&](double z) {
    return std::max(config.gate_sigmas, 0.0) * std::max(config.depth_noise, 0.0) * z * z;
  };
  return {static_cast<float>(near - margin(near)), static_cast<float>(far + margin(far))};
}

// The reference's 3D box: the image box's extent at the gate's middle depth, as thick as
// the gate, as a world axis-aligned box.
Box3 referenceBox(const Box2& box, const DepthGate& gate, const PinholeCamera& camera,
                  const Pose& world_from_camera) {
  const double mid = 0.5 * (gate.near + gate.far), half = 0.5 * (gate.far - gate.near);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c((((i & 1) ? box.x2 : box.x1) - camera.cx) * mid / camera.fx,
                            (((i & 2) ? box.y2 : box.y1) - camera.cy) * mid / camera.fy,
                            mid + ((i & 4) ? half : -half));
    const Eigen::Vector3d w = world_from_camera * c;
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  return Box3::fromMinMax(lo, hi);
}

std::vector<Detection> referenceDetection(const Box2& image_box, const DepthGate& gate,
                                          const PinholeCamera& camera, const Pose& pose,
                                          const ClusterLimits& limits,
                                          const WholeBoxConfig& box_config, Cloud points) {
  Detection d;
  d.visible = referenceBox(image_box, gate, camera, pose);
  if ((d.visible.size.array() > limits.max_size.array()).any()) return {};
  if (d.visible.size.z() < limits.min_height) return {};
  Eigen::Vector3d lo = d.visible.min(), hi = d.visible.max();
  const double floor = box_config.floor_height;
  if (box_config.enabled && lo.z() > floor && lo.z() < floor + box_config.max_floor_gap)
    lo.z() = floor;
  d.box = Box3::fromMinMax(lo, hi);
  d.points = std::move(points);
  d.sources = kFromDepth;
  return {std::move(d)};
}

// The pixels a world cloud covers (a part of a split region).
Box2 pixelBox(const Cloud& points, const PinholeCamera& camera, const Pose& camera_from_world) {
  double u1 = camera.width, v1 = camera.height, u2 = 0, v2 = 0;
  for (const Point& p : points) {
    const auto px = camera.project(camera_from_world * p.cast<double>());
    if (!px) continue;
    u1 = std::min(u1, px->x());
    v1 = std::min(v1, px->y());
    u2 = std::max(u2, px->x() + 1.0);
    v2 = std::max(v2, px->y() + 1.0);
  }
  const auto clip = [](double x, int n) { return std::clamp(x, 0.0, double(n)); };
  return {clip(u1, camera.width), clip(v1, camera.height), clip(u2, camera.width),
          clip(v2, camera.height)};
}

bool frameUsable(const cv::Mat& depth, const PinholeCamera& camera, const UDepthBins& bins) {
  return camera.valid() && bins.valid() && isDepthImage(depth) && depth.cols == camera.width &&
         depth.rows == camera.height;
}

}  // namespace

UDepthResult UDepthDetector::detect(const DepthFrame& frame, const PinholeCamera& camera,
                                    const Pose& world_from_camera) const {
  UDepthResult out;
  const UDepthBins bins = binsOf(config_);
  const cv::Mat& depth = frame.depth;
  if (!frameUsable(depth, camera, bins)) return out;

  thread_local cv::Mat counts, smoothed;  // scratch kept between frames (page faults)
  buildUDepthMap(frame, config_, counts, smoothed);
  const std::vector<float> thresholds = obstacleThresholds(config_, camera);
  out.regions = groupRegions(smoothed, thresholds, config_.min_line_columns);
  for (UDepthRegion& region : out.regions) tightenDepthSpan(region, counts, thresholds);
  if (config_.keep_map) out.umap = smoothed.clone();

  ClusterLimits limits{config_.max_object_size, config_.min_object_height, 1e9, config_.split};
  limits.groups = config_.group_split;
  const double max_extent = config_.max_object_size.head<2>().norm();  // any heading
  const double top_limit = config_.structure_top_margin >= 0.0
                               ? config_.roof_height - config_.structure_top_margin
                               : std::numeric_limits<double>::infinity();
  const int column_bin = std::max(1, config_.column_bin);
  const Eigen::Vector3d viewpoint = world_from_camera.translation();
  const Pose camera_from_world = world_from_camera.inverse();
  thread_local Cloud cloud;

  for (std::size_t i = 0; i < out.regions.size(); ++i) {
    const UDepthRegion& region = out.regions[i];
    const DepthGate gate = gateOf(region, bins, config_);
    const int u0 = region.col0 * column_bin;
    const int u1 = std::min(depth.cols - 1, (region.col1 + 1) * column_bin - 1);
    // Wider or thicker than any object: structure, no need to look at its pixels.
    if ((u1 - u0 + 1) * gate.near / camera.fx > max_extent) continue;
    if (region.binCount() * bins.width() > max_extent) continue;

    const auto image_box = searchHeight(frame, u0, u1, gate, config_);
    if (!image_box) continue;
    double top = 0.0;
    regionCloud(frame, camera, world_from_camera, *image_box, gate, config_, cloud, &top);
    if (cloud.empty() || top >= top_limit) continue;  // floor only, or reaches the roof

    std::vector<Detection> found =
        config_.box_from_points ? boxClusters({cloud}, viewpoint, limits, box_config_, kFromDepth)
                                : referenceDetection(*image_box, gate, camera, world_from_camera,
                                                     limits, box_config_, cloud);
    for (Detection& d : found) {
      out.image_boxes.push_back(found.size() == 1 ? *image_box
                                                  : pixelBox(d.points, camera, camera_from_world));
      out.region_of.push_back(static_cast<int>(i));
      out.detections.push_back(std::move(d));
    }
  }
  return out;
}

}  // namespace lvdot
