#include "node_core.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "lvdot/color/yolo_detector.hpp"
#include "lvdot/io/det2d_jsonl.hpp"

namespace lvdot::ros1 {

NodeCore::NodeCore(NodeOptions options)
    : options_(std::move(options)), cameras_(options_.config.rig.cameras.size()) {}

NodeCore::CameraFacts* NodeCore::facts(int camera) {
  if (camera < 0 || static_cast<std::size_t>(camera) >= cameras_.size()) return nullptr;
  return &cameras_[static_cast<std::size_t>(camera)];
}

void NodeCore::setFrame(Sensor sensor, const std::string& frame, int camera) {
  std::string* known = &lidar_frame_;
  if (sensor != Sensor::kLidar) {
    CameraFacts* c = facts(camera);
    if (!c) return;
    known = sensor == Sensor::kDepth ? &c->depth_frame : &c->color_frame;
  }
  if (known->empty()) *known = stripSlash(frame);
}

void NodeCore::setCamera(Sensor sensor, const PinholeCamera& intrinsics, int camera) {
  CameraFacts* c = facts(camera);
  if (!c || sensor == Sensor::kLidar) return;
  auto& known = sensor == Sensor::kDepth ? c->depth : c->color;
  if (!known && intrinsics.valid()) known = intrinsics;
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
  if (pipeline_) {
    feed(message, out);
    return out;
  }
  const double stamp = stampOf(message);
  if (std::isfinite(stamp)) {
    first_stamp_ = std::min(first_stamp_, stamp);
    newest_stamp_ = std::max(newest_stamp_, stamp);
  }
  held_.push_back(std::move(message));
  if (rigComplete() || newest_stamp_ - first_stamp_ >= options_.start_wait) {
    start();
    for (const SensorMessage& m : held_) feed(m, out);
    held_.clear();
  }
  return out;
}

// Every camera the mode uses has its camera_info, and a static transform came.
bool NodeCore::rigComplete() const {
  if (tf_.empty()) return false;
  if (options_.mode == Mode::kLidar) return true;
  const bool color = color_seen_ || !options_.det2d.empty();
  return std::all_of(cameras_.begin(), cameras_.end(),
                     [&](const CameraFacts& c) { return c.depth && (!color || c.color); });
}

std::vector<ObstacleFrame> NodeCore::flush() {
  std::vector<ObstacleFrame> out;
  if (!pipeline_ && !held_.empty()) start();
  for (const SensorMessage& m : held_) feed(m, out);
  held_.clear();
  if (!pipeline_) return out;  // no input at all
  det2d_.rest([&](const Detections2D& f) { process(f, out); });
  const auto t0 = std::chrono::steady_clock::now();
  for (ObstacleFrame& f : pipeline_->flush()) out.push_back(std::move(f));
  pipeline_ms_ +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

long NodeCore::late() const {
  if (!pipeline_) return 0;
  long n = 0;
  const SyncCounters& s = pipeline_->sync();
  for (const StreamCounters* c : {&s.odometry, &s.lidar, &s.depth, &s.color, &s.boxes})
    n += c->late + c->out_of_order + c->far_stamp;
  return n;
}

std::vector<std::string> NodeCore::takeSyncNotes() {
  if (!pipeline_) return {};
  return pipeline_->takeNotes();
}

void NodeCore::feed(const SensorMessage& message, std::vector<ObstacleFrame>& out) {
  if (!pipeline_) start();
  // Replayed 2D boxes join the stream in stamp order, as in `lvdot run --det2d`.
  const double stamp = stampOf(message);
  det2d_.until(stamp, [&](const Detections2D& f) { process(f, out); });
  process(message, out);
}

void NodeCore::process(const SensorMessage& message, std::vector<ObstacleFrame>& out) {
  const auto t0 = std::chrono::steady_clock::now();
  for (ObstacleFrame& f : pipeline_->process(message)) out.push_back(std::move(f));
  pipeline_ms_ +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The rig by the bag reader's rules (resolveRig) from what the topics told so far.
void NodeCore::start() {
  SeenRig seen;
  if (!body_frame_.empty()) seen.body_frame = body_frame_;
  seen.lidar_frame = lidar_frame_;
  const bool color_used = color_seen_ || !options_.det2d.empty();
  for (const CameraFacts& facts : cameras_) {
    SeenCamera& camera = seen.cameras.emplace_back();
    camera.depth_frame = facts.depth_frame;
    camera.color_frame = facts.color_frame;
    camera.depth = facts.depth;
    camera.color = facts.color;
    camera.depth_used = options_.mode != Mode::kLidar;
    camera.color_used = camera.depth_used && color_used;
  }
  ResolvedRig resolved = resolveRig(options_.config.rig, seen, tf_);
  rig_ = std::move(resolved.rig);
  for (std::vector<std::string>* lines : {&resolved.notes, &resolved.warnings})
    for (std::string& line : *lines) notes_.push_back(std::move(line));
  std::vector<std::array<int, 2>> color_sizes;
  for (const CameraRig& camera : rig_.cameras)
    color_sizes.push_back({camera.color.width, camera.color.height});
  Config config = options_.config;
  config.rig.update(rig_);

  std::unique_ptr<Detector2D> color;
  if (!options_.det2d.empty() && !color_sizes.empty()) {
    Det2dReadResult read = readDet2d(options_.det2d, color_sizes);
    det2d_ = Det2dReplay(std::move(read.frames));
    for (std::string& w : read.warnings) notes_.push_back(std::move(w));
  } else if (options_.mode != Mode::kLidar && color_seen_) {
    std::string warning;
    color = makeYoloDetector(config.color, &warning);
    if (!color) notes_.push_back(warning);
  }
  pipeline_ = std::make_unique<Pipeline>(config, options_.mode, std::move(color));
}

}  // namespace lvdot::ros1
