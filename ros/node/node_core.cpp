#include "node_core.hpp"

#include <chrono>

#include "lvdot/color/yolo_detector.hpp"
#include "lvdot/io/det2d_jsonl.hpp"

namespace lvdot::ros1 {

namespace {

int index(Sensor s) {
  return static_cast<int>(s);
}

}  // namespace

NodeCore::NodeCore(NodeOptions options)
    : options_(std::move(options)), buffer_(options_.reorder_window) {}

void NodeCore::setFrame(Sensor sensor, const std::string& frame) {
  std::string& f = frames_[index(sensor)];
  if (f.empty()) f = stripSlash(frame);
}

void NodeCore::setCamera(Sensor sensor, const PinholeCamera& camera) {
  auto& c = cameras_[index(sensor)];
  if (!c && camera.valid()) c = camera;
}

void NodeCore::setBodyFrame(const std::string& frame) {
  if (body_frame_.empty()) body_frame_ = stripSlash(frame);
}

void NodeCore::addStatic(const msg::TFMessage& message) {
  tf_.add(message);
}

void NodeCore::addStatic(const std::string& parent, const std::string& child, const Pose& pose) {
  tf_.add(parent, child, pose);
}

std::vector<ObstacleFrame> NodeCore::push(SensorMessage message) {
  std::vector<ObstacleFrame> out;
  if (std::holds_alternative<ColorImage>(message)) color_seen_ = true;
  clock_ = std::max(clock_, stampOf(message));
  if (!buffer_.push(std::move(message), clock_)) ++late_;
  while (auto m = buffer_.pop(clock_)) feed(*m, out);
  return out;
}

std::vector<ObstacleFrame> NodeCore::flush() {
  std::vector<ObstacleFrame> out;
  while (auto m = buffer_.pop(clock_, true)) feed(*m, out);
  if (!pipeline_) return out;  // no input at all
  while (next_2d_ < det2d_.size()) process(det2d_[next_2d_++], out);
  const auto t0 = std::chrono::steady_clock::now();
  for (ObstacleFrame& f : pipeline_->flush()) out.push_back(std::move(f));
  pipeline_ms_ +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void NodeCore::feed(const SensorMessage& message, std::vector<ObstacleFrame>& out) {
  if (!pipeline_) start();
  // Replayed 2D boxes join the stream in stamp order, as in `lvdot run --det2d`.
  const double stamp = stampOf(message);
  while (next_2d_ < det2d_.size() && det2d_[next_2d_].stamp <= stamp)
    process(det2d_[next_2d_++], out);
  process(message, out);
}

void NodeCore::process(const SensorMessage& message, std::vector<ObstacleFrame>& out) {
  const auto t0 = std::chrono::steady_clock::now();
  for (ObstacleFrame& f : pipeline_->process(message)) out.push_back(std::move(f));
  pipeline_ms_ +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void NodeCore::resolveExtrinsics(const std::string& frame, Pose& pose, const char* what) {
  if (frame.empty() || tf_.empty()) {
    notes_.push_back(std::string(what) + " extrinsics from the configuration (no " +
                     (frame.empty() ? "frame name" : "/tf_static") + " yet)");
    return;
  }
  if (const auto found = tf_.lookup(body_frame_, frame)) {
    pose = *found;
    return;
  }
  notes_.push_back(std::string(what) + ": no static transform chain from '" + body_frame_ +
                   "' to '" + frame + "'; using the configured extrinsics");
}

// The rig as the bag reader builds it: topics first, the configuration for the rest.
void NodeCore::start() {
  if (body_frame_.empty()) body_frame_ = "base_link";
  rig_ = options_.config.rig.toRig();
  if (const auto& c = cameras_[index(Sensor::kDepth)]) rig_.depth = *c;
  if (const auto& c = cameras_[index(Sensor::kColor)]) rig_.color = *c;
  resolveExtrinsics(frames_[index(Sensor::kLidar)], rig_.body_to_lidar, "LiDAR");
  if (options_.mode != Mode::kLidar)
    resolveExtrinsics(frames_[index(Sensor::kDepth)], rig_.body_to_depth, "depth camera");
  if (options_.mode != Mode::kLidar && (color_seen_ || !options_.det2d.empty()))
    resolveExtrinsics(frames_[index(Sensor::kColor)], rig_.body_to_color, "color camera");
  Config config = options_.config;
  config.rig = RigConfig::fromRig(rig_);

  std::unique_ptr<Detector2D> color;
  if (!options_.det2d.empty()) {
    Det2dReadResult read = readDet2d(options_.det2d, rig_.color.width, rig_.color.height);
    det2d_ = std::move(read.frames);
    for (std::string& w : read.warnings) notes_.push_back(std::move(w));
  } else if (options_.mode != Mode::kLidar && color_seen_) {
    std::string warning;
    color = makeYoloDetector(config.color, &warning);
    if (!color) notes_.push_back(warning);
  }
  pipeline_ = std::make_unique<Pipeline>(config, options_.mode, std::move(color));
}

}  // namespace lvdot::ros1
