#include "lvdot/pipeline/pipeline.hpp"

#include <stdexcept>

#include "lvdot/tracking/extrapolate.hpp"

namespace lvdot {

namespace {
// Sensor messages waiting for odometry are bounded: with no pose for this many, the oldest
// is decided with what is known (and skipped if its pose is unknown).
constexpr std::size_t kMaxWaiting = 64;
}  // namespace

Mode parseMode(const std::string& name) {
  if (name == "lidar") return Mode::kLidar;
  if (name == "camera") return Mode::kCamera;
  if (name == "fused") return Mode::kFused;
  throw std::invalid_argument("unknown mode '" + name + "' (expected lidar, camera or fused)");
}

std::string toString(Mode mode) {
  switch (mode) {
    case Mode::kLidar:
      return "lidar";
    case Mode::kCamera:
      return "camera";
    case Mode::kFused:
      return "fused";
  }
  return "?";
}

Pipeline::Pipeline(const Config& config, Mode mode, std::unique_ptr<Detector2D> color)
    : config_(config),
      mode_(mode),
      rig_(config.rig.toRig()),
      lidar_(config.lidar, config.whole_box),
      depth_(config.depth, config.udepth, config.ensemble, config.whole_box),
      color_(std::move(color)),
      tracker_(config.tracker, config.association, config.kalman, config.dynamic),
      poses_(5.0) {}

std::vector<ObstacleFrame> Pipeline::process(const SensorMessage& message) {
  const double stamp = stampOf(message);
  if (std::isfinite(stamp) && stamp > newest_stamp_) newest_stamp_ = stamp;
  std::vector<ObstacleFrame> out;
  if (const auto* odom = std::get_if<OdometryMsg>(&message)) {
    ++counters_.odometry;
    if (!poses_.add(odom->stamp, odom->pose)) ++counters_.odometry_rejected;
    drain(false, out);
    return out;
  }
  bool wanted = false;
  if (std::holds_alternative<LidarScan>(message)) {
    ++counters_.scans;
    wanted = mode_ != Mode::kCamera;
  } else if (std::holds_alternative<DepthFrame>(message)) {
    ++counters_.depth_frames;
    wanted = mode_ != Mode::kLidar;
  } else if (const auto* image = std::get_if<ColorImage>(&message)) {
    ++counters_.color_images;
    if (mode_ != Mode::kLidar && !color_) ++counters_.color_images_undetected;
    wanted = mode_ != Mode::kLidar && color_;
    if (wanted && (image->image.cols != rig_.color.width || image->image.rows != rig_.color.height))
      throw std::invalid_argument("color image of " + std::to_string(image->image.cols) + "x" +
                                  std::to_string(image->image.rows) +
                                  " pixels, but the color camera's intrinsics are for " +
                                  std::to_string(rig_.color.width) + "x" +
                                  std::to_string(rig_.color.height));
  } else {
    ++counters_.boxes_frames;
    wanted = mode_ != Mode::kLidar;
  }
  if (wanted) waiting_.push_back(message);
  drain(false, out);
  return out;
}

std::vector<ObstacleFrame> Pipeline::flush() {
  std::vector<ObstacleFrame> out;
  drain(true, out);
  return out;
}

bool Pipeline::tickReady(const Tick& tick, bool all) const {
  // LiDAR alone has nothing to wait for; with cameras, wait until the input's stamps have
  // passed the tick's by the sync window (camera frames of a close stamp are then in).
  return all || mode_ == Mode::kLidar || newest_stamp_ >= tick.stamp + config_.pipeline.sync_window;
}

void Pipeline::drain(bool all, std::vector<ObstacleFrame>& out) {
  while (!waiting_.empty()) {
    const double stamp = stampOf(waiting_.front());
    const bool pose_known = !poses_.empty() && poses_.newest() >= stamp;
    if (!pose_known && !all && waiting_.size() <= kMaxWaiting) break;
    const SensorMessage msg = std::move(waiting_.front());
    waiting_.pop_front();
    runDetector(msg);
  }
  while (!ticks_.empty() && tickReady(ticks_.front(), all)) {
    Tick tick = std::move(ticks_.front());
    ticks_.pop_front();
    emitCameraTicks(tick.stamp, out);
    out.push_back(fuseAndTrack(std::move(tick)));
  }
  // Depth stamps with no LiDAR tick before them left: their output is due now.
  emitCameraTicks(ticks_.empty() ? (all ? 1e300 : newest_stamp_) : ticks_.front().stamp, out);
}

void Pipeline::emitCameraTicks(double before, std::vector<ObstacleFrame>& out) {
  while (!camera_ticks_.empty() && camera_ticks_.front() < before) {
    const double stamp = camera_ticks_.front();
    camera_ticks_.pop_front();
    if (!have_output_ || stamp <= last_output_.stamp) continue;  // nothing to carry yet
    ObstacleFrame frame = extrapolate(last_output_, stamp);
    ++counters_.frames_out;
    ++counters_.frames_extrapolated;
    out.push_back(std::move(frame));
  }
}

std::vector<CameraView> Pipeline::viewsNear(double stamp) const {
  // The 2D frame nearest the tick within the boxes' lifetime (one color camera for now).
  const BoxesFrame* best = nullptr;
  for (const BoxesFrame& b : boxes_) {
    const double gap = std::abs(b.stamp - stamp);
    if (gap > config_.pipeline.boxes_lifetime) continue;
    if (!best || gap < std::abs(best->stamp - stamp)) best = &b;
  }
  if (!best) return {};
  return {best->view};
}

ObstacleFrame Pipeline::fuseAndTrack(Tick tick) {
  std::vector<Detection> detections;
  if (mode_ == Mode::kLidar) {
    detections = std::move(tick.detections);
  } else {
    FusionInput in;
    in.have_lidar = mode_ == Mode::kFused;
    in.viewpoint = tick.origin;
    if (in.have_lidar) {
      in.lidar = std::move(tick.detections);
      const VisualFrame* best = nullptr;
      for (const VisualFrame& v : visual_) {
        const double gap = std::abs(v.stamp - tick.stamp);
        if (gap <= config_.pipeline.max_visual_gap &&
            (!best || gap < std::abs(best->stamp - tick.stamp)))
          best = &v;
      }
      if (best) {
        in.visual = best->detections;
        ++counters_.ticks_with_visual;
      }
    } else {
      in.visual = std::move(tick.detections);
    }
    in.views = viewsNear(tick.stamp);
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
    detections = std::move(fused.detections);
  }
  // Camera results older than any later tick can use are dropped.
  const double horizon =
      tick.stamp - std::max(config_.pipeline.max_visual_gap, config_.pipeline.boxes_lifetime);
  while (!visual_.empty() && visual_.front().stamp < horizon) visual_.pop_front();
  while (!boxes_.empty() && boxes_.front().stamp < horizon) boxes_.pop_front();

  ObstacleFrame obstacles;
  {
    ScopedTimer t(timings_, "tracking");
    obstacles = tracker_.update(DetectionFrame{tick.stamp, detections, tick.origin}, &tick.cloud);
  }
  obstacles.stamp = tick.stamp;
  obstacles.frame_id = config_.pipeline.world_frame;
  ++counters_.frames_out;
  last_output_ = obstacles;
  have_output_ = true;
  last_.stamp = tick.stamp;
  last_.body = tick.body;
  last_.cloud = std::move(tick.cloud);
  last_.detections = std::move(detections);
  last_.obstacles = obstacles;
  return obstacles;
}

}  // namespace lvdot
