#include "lvdot/pipeline/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lvdot/tracking/extrapolate.hpp"

namespace lvdot {

namespace {
// Sensor messages waiting for odometry are bounded: with no pose for this many, the oldest
// is decided with what is known (and skipped if its pose is unknown).
constexpr std::size_t kMaxWaiting = 64;

// Camera `camera`'s frame nearest `stamp`, if one is within `max_gap`.
template <class Frame>
const Frame* nearestOf(const std::deque<Frame>& frames, int camera, double stamp, double max_gap) {
  const Frame* best = nullptr;
  for (const Frame& f : frames) {
    const double gap = std::abs(f.stamp - stamp);
    if (f.camera == camera && gap <= max_gap && (!best || gap < std::abs(best->stamp - stamp)))
      best = &f;
  }
  return best;
}

// The newest stamp a message needs the body pose at: a scan to be deskewed needs it up to
// its last point's time.
double poseNeededAt(const SensorMessage& message, bool deskew) {
  double stamp = stampOf(message);
  const auto* scan = std::get_if<LidarScan>(&message);
  if (!deskew || !scan) return stamp;
  for (const double t : scan->times)
    if (std::isfinite(t)) stamp = std::max(stamp, t);
  return stamp;
}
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
      poses_(config.pipeline.pose_source == "static"
                 ? PoseBuffer::fixedAt(Pose(config.pipeline.static_pose))
                 : PoseBuffer(5.0)),
      camera_stamps_(rig_.cameras.size()) {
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
  if (const auto* depth = std::get_if<DepthFrame>(&message)) check(depth->camera, "depth frame");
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
  } else if (std::holds_alternative<ColorImage>(message)) {
    ++counters_.color_images;
    if (mode_ != Mode::kLidar && !color_) ++counters_.color_images_undetected;
    wanted = mode_ != Mode::kLidar && color_;
  } else {
    ++counters_.boxes_frames;
    wanted = mode_ != Mode::kLidar;
  }
  if (wanted) {
    checkCamera(message);
    waiting_.push_back(message);
  }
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
    const double stamp = poseNeededAt(waiting_.front(), config_.lidar.deskew);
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

// Each camera's depth boxes nearest the tick within max_visual_gap (but `skip_camera`'s,
// whose frame is the tick itself in camera mode).
std::vector<Detection> Pipeline::visualNear(double stamp, int skip_camera) {
  std::vector<Detection> out;
  bool any = false;
  for (int c = 0; c < static_cast<int>(rig_.cameras.size()); ++c) {
    if (c == skip_camera) continue;
    const VisualFrame* best = nearestOf(visual_, c, stamp, config_.pipeline.max_visual_gap);
    if (!best) continue;
    any = true;
    out.insert(out.end(), best->detections.begin(), best->detections.end());
  }
  if (any) ++counters_.ticks_with_visual;
  return out;
}

// Each camera's 2D boxes nearest the tick within the boxes' lifetime.
std::vector<CameraView> Pipeline::viewsNear(double stamp) const {
  std::vector<CameraView> views;
  for (int c = 0; c < static_cast<int>(rig_.cameras.size()); ++c) {
    const BoxesFrame* best = nearestOf(boxes_, c, stamp, config_.pipeline.boxes_lifetime);
    if (best) views.push_back(best->view);
  }
  return views;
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
      in.visual = visualNear(tick.stamp, -1);
    } else {  // the tick is the primary camera's depth frame; the other cameras join it
      in.visual = std::move(tick.detections);
      std::vector<Detection> others = visualNear(tick.stamp, 0);
      in.visual.insert(in.visual.end(), others.begin(), others.end());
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
