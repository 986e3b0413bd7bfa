// The pipeline's per-sensor stages: each message, once its pose is known, goes through its
// detector; the results wait for their fusion tick (pipeline.cpp).
#include <algorithm>

#include "lvdot/pipeline/pipeline.hpp"

namespace lvdot {

namespace {
// Bounds on the camera results kept for ticks (far more than sync_window needs at 30 Hz).
constexpr std::size_t kMaxVisualFrames = 8;  // per camera
constexpr std::size_t kMaxBoxesFrames = 16;
}  // namespace

void Pipeline::runDetector(const SensorMessage& msg) {
  if (const auto* scan = std::get_if<LidarScan>(&msg)) detectLidar(*scan);
  if (const auto* depth = std::get_if<DepthFrame>(&msg)) detectDepth(*depth);
  if (const auto* image = std::get_if<ColorImage>(&msg)) detectColor(*image);
  if (const auto* boxes = std::get_if<Detections2D>(&msg)) addBoxes(*boxes);
}

std::optional<Pose> Pipeline::poseFor(double stamp, double& last, long& out_of_order,
                                      long& no_pose) const {
  if (!(stamp > last)) {
    ++out_of_order;
    return std::nullopt;
  }
  const auto body = poses_.at(stamp, config_.pipeline.max_pose_gap);
  if (!body) {
    ++no_pose;
    return std::nullopt;
  }
  last = stamp;
  return body;
}

void Pipeline::detectLidar(const LidarScan& scan) {
  const auto body =
      poseFor(scan.stamp, last_scan_stamp_, counters_.scans_out_of_order, counters_.scans_no_pose);
  if (!body) return;
  ++counters_.scans_processed;
  const Pose world_from_lidar = *body * rig_.body_to_lidar;
  LidarDetections det;
  if (config_.lidar.deskew && !scan.times.empty()) {
    const LidarScan moved = deskewed(scan, world_from_lidar);
    ScopedTimer t(timings_, "lidar detection");
    det = lidar_.detect(moved, world_from_lidar);
  } else {  // no per-point times: the scan as measured, from the pose at its stamp
    ScopedTimer t(timings_, "lidar detection");
    det = lidar_.detect(scan, world_from_lidar);
  }
  counters_.non_finite_points += static_cast<long>(det.non_finite);
  ticks_.push_back(Tick{scan.stamp, *body, world_from_lidar.translation(),
                        std::move(det.detections), std::move(det.cloud)});
}

// Each point with the body pose at its own time (poses_ holds them up to the scan's last
// point: see drain).
LidarScan Pipeline::deskewed(const LidarScan& scan, const Pose& world_from_lidar) {
  ScopedTimer t(timings_, "deskew");
  const LidarPoseAt pose_at = [this](double time) -> std::optional<Pose> {
    const auto body = poses_.at(time, config_.pipeline.max_pose_gap);
    if (!body) return std::nullopt;
    return *body * rig_.body_to_lidar;
  };
  return deskewScan(scan, world_from_lidar, pose_at, &deskew_);
}

void Pipeline::detectDepth(const DepthFrame& depth) {
  const auto cam = static_cast<std::size_t>(depth.camera);
  const auto body = poseFor(depth.stamp, camera_stamps_[cam].depth, counters_.depth_out_of_order,
                            counters_.depth_no_pose);
  if (!body) return;
  ++counters_.depth_processed;
  const CameraRig& camera = rig_.cameras[cam];
  const Pose world_from_camera = *body * camera.body_to_depth;
  VisualDepthResult det;
  {
    ScopedTimer t(timings_, "depth detection");
    det = depth_.detect(depth, camera.depth, world_from_camera);
  }
  const bool primary = depth.camera == 0;
  if (primary)
    last_.depth = DepthSnapshot{depth.stamp,           depth.depth,           world_from_camera,
                                std::move(det.dbscan), std::move(det.udepth), det.detections};
  if (mode_ == Mode::kCamera && primary) {
    ticks_.push_back(Tick{depth.stamp, *body, world_from_camera.translation(),
                          std::move(det.detections), std::move(det.cloud)});
    return;
  }
  visual_.push_back(VisualFrame{depth.stamp, depth.camera, std::move(det.detections)});
  if (visual_.size() > kMaxVisualFrames * rig_.cameras.size()) visual_.pop_front();
  if (primary) camera_ticks_.push_back(depth.stamp);
}

void Pipeline::detectColor(const ColorImage& image) {
  Detections2D boxes;
  {
    ScopedTimer t(timings_, "color detection");
    boxes = color_->detect(image);
  }
  boxes.stamp = image.stamp;
  boxes.camera = image.camera;
  addBoxes(boxes);
}

void Pipeline::addBoxes(const Detections2D& boxes) {
  const auto cam = static_cast<std::size_t>(boxes.camera);
  const auto body = poseFor(boxes.stamp, camera_stamps_[cam].color, counters_.boxes_out_of_order,
                            counters_.boxes_no_pose);
  if (!body) return;
  ++counters_.boxes_processed;
  const CameraRig& camera = rig_.cameras[cam];
  CameraView view{camera.color, (*body * camera.body_to_color).inverse(), {}};
  for (const Detection2D& b : boxes.boxes) {  // the dynamic classes only (a replay has all)
    const auto& kept = config_.color.classes;
    if (std::find(kept.begin(), kept.end(), b.label) != kept.end()) view.boxes.push_back(b);
  }
  boxes_.push_back(BoxesFrame{boxes.stamp, boxes.camera, std::move(view)});
  if (boxes_.size() > kMaxBoxesFrames * rig_.cameras.size()) boxes_.pop_front();
}

}  // namespace lvdot
