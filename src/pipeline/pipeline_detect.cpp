// The pipeline's per-sensor stages on one frame: the tick's scan through the LiDAR
// detector, each depth frame through the visual depth detector, each camera's 2D boxes
// (detected in its color image when none were given) as a camera view for fusion. They
// run side by side (pipeline.cpp): each writes only its own part of `Detected`.
#include <algorithm>

#include "lvdot/pipeline/pipeline.hpp"

namespace lvdot {

void Pipeline::detectLidar(const SyncFrame& frame, Detected& out, StageTimings& timings) {
  if (!frame.scan) return;
  const LidarScan& scan = *frame.scan;
  // "world" is the floor's frame here (pipeline.hpp).
  const Pose world_from_lidar = floor_from_world_ * frame.world_from_body * rig_.body_from_lidar;
  LidarDetections det;
  if (config_.lidar.deskew && !scan.times.empty()) {
    LidarScan moved;
    {
      ScopedTimer t(timings, "deskew");
      const LidarPoseAt pose_at = [&](double time) -> std::optional<Pose> {
        const auto body = frame.sweep_poses.at(time, config_.pipeline.max_pose_gap);
        if (!body) return std::nullopt;
        return floor_from_world_ * *body * rig_.body_from_lidar;
      };
      moved = deskewScan(scan, world_from_lidar, pose_at, &deskew_);
    }
    ScopedTimer t(timings, "lidar detection");
    det = detectScan(moved, world_from_lidar);
  } else {  // no per-point times: the scan as measured, from the pose at its stamp
    ScopedTimer t(timings, "lidar detection");
    det = detectScan(scan, world_from_lidar);
  }
  ++counters_.scans_processed;
  counters_.non_finite_points += static_cast<long>(det.non_finite);
  out.lidar = std::move(det.detections);
  out.cloud = std::move(det.cloud);
  out.origin = world_from_lidar.translation();
  out.lidar_rotation = world_from_lidar.linear();
}

// The scan alone, or with the earlier scans of lidar.integration_s (ScanWindow).
LidarDetections Pipeline::detectScan(const LidarScan& scan, const Pose& world_from_lidar) {
  if (!(config_.lidar.integration_s > 0.0)) return lidar_.detect(scan, world_from_lidar);
  std::size_t non_finite = 0;
  Cloud kept = lidar_.preprocess(scan, world_from_lidar, &non_finite);
  const Cloud& points = lidar_window_.add(scan.stamp, std::move(kept), config_.lidar.integration_s,
                                          scan.points.size() - non_finite);
  // Over the band of the rig's LiDAR (rig.lidar_fov).
  const double scale = densityScale(lidar_window_.returns(), config_.rig.lidar_fov.solidAngle(),
                                    config_.lidar.reference_density);
  LidarDetections det = lidar_.detectPoints(points, world_from_lidar, scale);
  det.non_finite = non_finite;
  return det;
}

void Pipeline::detectDepth(const SyncFrame& frame, Detected& out, StageTimings& timings) {
  for (const Posed<DepthFrame>& posed : frame.depth) {
    const DepthFrame& depth = posed.message;
    const CameraRig& camera = rig_.cameras[static_cast<std::size_t>(depth.camera)];
    const Pose world_from_camera =
        floor_from_world_ * posed.world_from_body * camera.body_from_depth;
    VisualDepthResult det;
    {
      ScopedTimer t(timings, "depth detection");
      det = depth_.detect(depth, camera.depth, world_from_camera);
    }
    ++counters_.depth_processed;
    const bool primary = depth.camera == 0;
    if (primary)
      last_.depth = DepthSnapshot{depth.stamp,           depth.depth,           world_from_camera,
                                  std::move(det.dbscan), std::move(det.udepth), det.detections,
                                  depth.metres_per_unit};
    if (mode_ == Mode::kCamera && primary && depth.stamp == frame.stamp) {  // the tick itself
      out.primary = std::move(det.detections);
      out.depth_cloud = std::move(det.cloud);
      out.depth_origin = world_from_camera.translation();
      continue;
    }
    out.visual.insert(out.visual.end(), det.detections.begin(), det.detections.end());
    out.any_visual = true;
  }
}

std::vector<CameraView> Pipeline::viewsOf(const SyncFrame& frame, StageTimings& timings) {
  std::vector<CameraView> views;
  const auto add = [&](const Detections2D& boxes, const Pose& world_from_body) {
    const CameraRig& camera = rig_.cameras[static_cast<std::size_t>(boxes.camera)];
    CameraView view{
        camera.color, (floor_from_world_ * world_from_body * camera.body_from_color).inverse(), {}};
    for (const Detection2D& b : boxes.boxes) {  // the dynamic classes only (a replay has all)
      const auto& kept = config_.color.classes;
      if (std::find(kept.begin(), kept.end(), b.label) != kept.end()) view.boxes.push_back(b);
    }
    ++counters_.boxes_processed;
    views.push_back(std::move(view));
  };
  for (const Posed<Detections2D>& boxes : frame.boxes) add(boxes.message, boxes.world_from_body);
  for (const Posed<ColorImage>& image : frame.color) {
    if (!color_) continue;
    Detections2D boxes;
    {
      ScopedTimer t(timings, "color detection");
      boxes = color_->detect(image.message);
    }
    boxes.stamp = image.message.stamp;
    boxes.camera = image.message.camera;
    add(boxes, image.world_from_body);
  }
  return views;
}

}  // namespace lvdot
