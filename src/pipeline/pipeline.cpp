#include "lvdot/pipeline/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>

#include "lvdot/depth/depth_image.hpp"
#include "lvdot/tracking/extrapolate.hpp"
#include "lvdot/tracking/path_prediction.hpp"

namespace lvdot {

Pipeline::Pipeline(const Config& config, Mode mode, std::unique_ptr<Detector2D> color)
    : config_(config),
      mode_(mode),
      rig_(config.rig.toRig()),
      sync_(config.pipeline, mode, static_cast<int>(rig_.cameras.size()), config.lidar.deskew,
            color != nullptr),
      lidar_(withStructure(config.lidar, config.structure), config.whole_box, config.rig.lidar_fov),
      depth_(withStructure(config.depth, config.structure),
             withStructure(config.udepth, config.structure), config.ensemble, config.whole_box),
      color_(std::move(color)),
      tracker_(config.tracker, config.association, config.kalman, config.dynamic),
      floor_(config.floor, config.rig.floor_z),
      floor_z_(config.rig.floor_z) {
  // One detector task per sensor kind the mode uses: more threads would only wait.
  const int detectors = mode_ == Mode::kLidar ? 1 : (mode_ == Mode::kCamera ? 2 : 3);
  pool_ = std::make_unique<WorkerPool>(poolThreads(config.pipeline.threads, detectors));
  if (mode_ != Mode::kLidar && rig_.cameras.empty())
    throw std::invalid_argument(toString(mode_) + " mode needs a camera, but rig.cameras is empty");
}

void Pipeline::checkCamera(const SensorMessage& message) const {
  const auto check = [&](int camera, const char* what) {
    if (camera < 0 || static_cast<std::size_t>(camera) >= rig_.cameras.size())
      throw std::invalid_argument(std::string(what) + " of camera " + std::to_string(camera) +
                                  ", but the rig has " + std::to_string(rig_.cameras.size()) +
                                  " camera(s)");
  };
  if (const auto* depth = std::get_if<DepthFrame>(&message)) {  // fails now, not at its tick
    check(depth->camera, "depth frame");
    checkIntrinsics(*depth, rig_.cameras[static_cast<std::size_t>(depth->camera)].depth);
  }
  if (const auto* boxes = std::get_if<Detections2D>(&message)) check(boxes->camera, "2D boxes");
  if (const auto* image = std::get_if<ColorImage>(&message)) {
    check(image->camera, "color image");
    const PinholeCamera& c = rig_.cameras[static_cast<std::size_t>(image->camera)].color;
    if (image->image.cols != c.width || image->image.rows != c.height)
      throw std::invalid_argument("color image of " + std::to_string(image->image.cols) + "x" +
                                  std::to_string(image->image.rows) + " pixels, but camera '" +
                                  rig_.cameras[static_cast<std::size_t>(image->camera)].name +
                                  "' has color intrinsics for " + std::to_string(c.width) + "x" +
                                  std::to_string(c.height));
  }
}

// Counts the message; true when the mode uses it.
bool Pipeline::wanted(const SensorMessage& message) {
  if (std::holds_alternative<OdometryMsg>(message)) {
    ++counters_.odometry;
    return true;
  }
  if (std::holds_alternative<LidarScan>(message)) {
    ++counters_.scans;
    return mode_ != Mode::kCamera;
  }
  if (std::holds_alternative<DepthFrame>(message)) {
    ++counters_.depth_frames;
    return mode_ != Mode::kLidar;
  }
  if (std::holds_alternative<ColorImage>(message)) {
    ++counters_.color_images;
    if (mode_ != Mode::kLidar && !color_) ++counters_.color_images_undetected;
    return mode_ != Mode::kLidar && color_;
  }
  ++counters_.boxes_frames;
  return mode_ != Mode::kLidar;
}

std::vector<ObstacleFrame> Pipeline::process(const SensorMessage& message) {
  std::vector<ObstacleFrame> out;
  if (!wanted(message)) return out;
  checkCamera(message);
  for (SyncFrame& frame : sync_.push(message))
    if (auto obstacles = step(std::move(frame))) out.push_back(std::move(*obstacles));
  return out;
}

std::vector<ObstacleFrame> Pipeline::flush() {
  std::vector<ObstacleFrame> out;
  for (SyncFrame& frame : sync_.flush())
    if (auto obstacles = step(std::move(frame))) out.push_back(std::move(*obstacles));
  return out;
}

PipelineCounters Pipeline::counters() const {
  PipelineCounters c = counters_;
  const SyncCounters& s = sync_.counters();
  c.odometry_rejected = s.odometry.out_of_order;
  c.scans_no_pose = s.lidar.no_pose;
  c.scans_out_of_order = s.lidar.out_of_order;
  c.depth_no_pose = s.depth.no_pose;
  c.depth_out_of_order = s.depth.out_of_order;
  c.boxes_no_pose = s.boxes.no_pose + s.color.no_pose;
  c.boxes_out_of_order = s.boxes.out_of_order + s.color.out_of_order;
  c.floor_fits = floor_.fits();
  c.floor_misses = floor_.misses();
  return c;
}

std::vector<std::string> Pipeline::takeNotes() {
  std::vector<std::string> notes = sync_.takeNotes();
  notes.insert(notes.end(), notes_.begin(), notes_.end());
  notes_.clear();
  return notes;
}

namespace {

void shiftUp(std::vector<Detection>& detections, double dz) {
  const auto dzf = static_cast<float>(dz);
  for (Detection& d : detections) {
    d.box.center.z() += dz;
    d.visible.center.z() += dz;
    for (Point& p : d.points) p.z() += dzf;
  }
}

}  // namespace

// The floor under the robot for this tick: fixed, or the scan's and depth frames' fit
// smoothed over time (the last height when no floor is in view: counted, noted once).
double Pipeline::estimateFloor(const SyncFrame& frame) {
  if (config_.pipeline.floor != "auto") return config_.rig.floor_z;
  ScopedTimer t(timings_, "floor");
  floor_samples_.clear();
  double top = std::numeric_limits<double>::lowest();  // the floor is below every sensor
  if (frame.scan) {
    const Pose world_from_lidar = frame.world_from_body * rig_.body_from_lidar;
    appendScanSamples(frame.scan->points, world_from_lidar, 2, floor_samples_);
    top = std::max(top, world_from_lidar.translation().z());
  }
  for (const Posed<DepthFrame>& posed : frame.depth) {
    const CameraRig& camera = rig_.cameras[static_cast<std::size_t>(posed.message.camera)];
    const Pose world_from_camera = posed.world_from_body * camera.body_from_depth;
    appendDepthSamples(posed.message, camera.depth, world_from_camera, 8, config_.depth.max_depth,
                       floor_samples_);
    top = std::max(top, world_from_camera.translation().z());
  }
  const Eigen::Vector3d at = frame.world_from_body.translation();
  const FloorFit fit =
      fitFloor(floor_samples_, Eigen::Vector3d(at.x(), at.y(), top), config_.floor);
  const double z = floor_.update(frame.stamp, fit);
  if (!fit.found && !floor_noted_) {
    floor_noted_ = true;
    char line[200];
    std::snprintf(line, sizeof line,
                  "floor: no floor in view at stamp %.3f (%d flat cells, %d on a plane); "
                  "keeping %.3f m (such ticks are counted: floor_misses)",
                  frame.stamp, fit.cells, fit.inliers, z);
    notes_.push_back(line);
  }
  return z;
}

std::optional<ObstacleFrame> Pipeline::step(SyncFrame frame) {
  if (frame.kind == SyncFrame::Kind::kCarry) {
    if (!have_output_ || frame.stamp <= last_output_.stamp) return std::nullopt;
    ++counters_.frames_out;
    ++counters_.frames_extrapolated;
    ObstacleFrame out = extrapolate(last_output_, frame.stamp);
    addPredictions(out, config_.prediction, config_.kalman);
    return out;
  }
  const auto t0 = std::chrono::steady_clock::now();
  ObstacleFrame out = tick(frame);
  addPredictions(out, config_.prediction, config_.kalman);
  timings_.add(
      "frame",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  return out;
}

// The tick's detectors side by side on the pool (they share nothing: each writes its own
// part of `detected` and its own timings, merged afterwards in one fixed order, so the
// output and timing.json's stages are the same whatever thread ran what).
ObstacleFrame Pipeline::tick(SyncFrame& frame) {
  floor_z_ = estimateFloor(frame);
  floor_from_world_ = Pose(Eigen::Translation3d(0.0, 0.0, -floor_z_));
  Detected detected;
  StageTimings lidar_timings, depth_timings, color_timings;
  std::vector<std::function<void()>> tasks;
  if (frame.scan) tasks.emplace_back([&] { detectLidar(frame, detected, lidar_timings); });
  if (!frame.depth.empty())
    tasks.emplace_back([&] { detectDepth(frame, detected, depth_timings); });
  if (!frame.boxes.empty() || !frame.color.empty())
    tasks.emplace_back([&] { detected.views = viewsOf(frame, color_timings); });
  pool_->run(tasks);
  timings_.merge(lidar_timings);
  timings_.merge(depth_timings);
  timings_.merge(color_timings);
  if (detected.any_visual) ++counters_.ticks_with_visual;
  if (mode_ == Mode::kCamera) {
    detected.cloud = std::move(detected.depth_cloud);
    detected.origin = detected.depth_origin;
  }

  Cloud cloud = std::move(detected.cloud);
  std::vector<Detection> detections = fuseFrame(detected);
  if (floor_z_ != 0.0) {  // from the floor's frame back into the world
    shiftUp(detections, floor_z_);
    for (Point& p : cloud) p.z() += static_cast<float>(floor_z_);
    detected.origin.z() += floor_z_;
  }
  ObstacleFrame obstacles;
  {
    ScopedTimer t(timings_, "tracking");
    obstacles = tracker_.update(DetectionFrame{frame.stamp, detections, detected.origin}, &cloud);
  }
  obstacles.stamp = frame.stamp;
  obstacles.frame_id = config_.pipeline.world_frame;
  ++counters_.frames_out;
  last_output_ = obstacles;
  have_output_ = true;
  last_.stamp = frame.stamp;
  last_.body = frame.world_from_body;
  last_.cloud = std::move(cloud);
  last_.detections = std::move(detections);
  last_.obstacles = obstacles;
  return obstacles;
}

std::vector<Detection> Pipeline::fuseFrame(Detected& detected) {
  if (mode_ == Mode::kLidar) return std::move(detected.lidar);
  FusionInput in;
  in.have_lidar = mode_ == Mode::kFused;
  in.viewpoint = detected.origin;
  in.lidar_rotation = detected.lidar_rotation;
  in.lidar_fov = config_.rig.lidar_fov;
  if (in.have_lidar) {
    in.lidar = std::move(detected.lidar);
    in.visual = std::move(detected.visual);
  } else {  // the tick is the primary camera's depth frame; the other cameras join it
    in.visual = std::move(detected.primary);
    in.visual.insert(in.visual.end(), detected.visual.begin(), detected.visual.end());
  }
  in.views = std::move(detected.views);
  if (!in.views.empty()) ++counters_.ticks_with_boxes;
  FusionResult fused;
  {
    ScopedTimer t(timings_, "fusion");
    fused = fuse(in, config_.fusion, config_.whole_box);
  }
  counters_.visual_fused += fused.stats.fused;
  counters_.visual_dropped += fused.stats.dropped_visual;
  counters_.visual_kept += fused.stats.kept_visual;
  counters_.splits += fused.stats.split;
  counters_.persons += fused.stats.persons;
  return std::move(fused.detections);
}

}  // namespace lvdot
