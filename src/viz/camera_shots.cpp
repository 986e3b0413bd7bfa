#include "lvdot/viz/camera_shots.hpp"

namespace lvdot {

namespace {

// Output frames kept for images that come late (s of stamps behind the newest).
constexpr double kKeepOutputs = 2.0;

}  // namespace

CameraShots::CameraShots(CameraShotsConfig config)
    : config_(std::move(config)),
      poses_(config_.fixed_body ? PoseBuffer::fixedAt(*config_.fixed_body) : PoseBuffer(10.0)) {}

bool CameraShots::takes(const SensorMessage& message) const {
  if (std::holds_alternative<OdometryMsg>(message)) return true;
  if (!config_.images) return false;
  if (const auto* color = std::get_if<ColorImage>(&message))
    return config_.color && color->camera == config_.camera;
  if (const auto* depth = std::get_if<DepthFrame>(&message))
    return !config_.color && depth->camera == config_.camera;
  return false;
}

void CameraShots::message(const SensorMessage& message, double progress) {
  progress_ = progress;
  if (const auto* odom = std::get_if<OdometryMsg>(&message)) {
    if (!config_.fixed_body) poses_.add(odom->stamp, odom->pose);
    return;
  }
  if (!config_.images) return;
  CameraShot shot;
  if (const auto* color = std::get_if<ColorImage>(&message);
      color && config_.color && color->camera == config_.camera) {
    shot.stamp = color->stamp;
    shot.image = color->image;
  } else if (const auto* depth = std::get_if<DepthFrame>(&message);
             depth && !config_.color && depth->camera == config_.camera) {
    shot.stamp = depth->stamp;
    shot.image = depth->depth;
    shot.metres_per_unit = depth->metres_per_unit;
  } else {
    return;
  }
  shot.progress = progress;
  if (!outputs_.empty() && outputs_.back().frame.stamp >= shot.stamp)
    ready_.push_back(complete(std::move(shot)));  // its tracks are known already
  else
    waiting_.push_back(std::move(shot));
}

void CameraShots::frame(const ObstacleFrame& frame, std::shared_ptr<const Cloud> cloud) {
  outputs_.push_back({frame, std::move(cloud)});
  while (outputs_.size() > 1 && outputs_.front().frame.stamp < frame.stamp - kKeepOutputs)
    outputs_.pop_front();
  if (!config_.images) {
    CameraShot shot;
    shot.stamp = frame.stamp;
    shot.progress = progress_;
    ready_.push_back(complete(std::move(shot)));
    return;
  }
  while (!waiting_.empty() && waiting_.front().stamp <= frame.stamp) {
    ready_.push_back(complete(std::move(waiting_.front())));
    waiting_.pop_front();
  }
}

std::vector<CameraShot> CameraShots::take() {
  return std::exchange(ready_, {});
}

std::vector<CameraShot> CameraShots::flush() {
  for (CameraShot& shot : waiting_) ready_.push_back(complete(std::move(shot)));
  waiting_.clear();
  return take();
}

CameraShot CameraShots::complete(CameraShot shot) const {
  shot.world_from_body = poses_.at(shot.stamp, config_.max_pose_gap);
  for (auto it = outputs_.rbegin(); it != outputs_.rend(); ++it)
    if (it->frame.stamp <= shot.stamp) {
      shot.obstacles = it->frame;
      shot.cloud = it->cloud;
      break;
    }
  return shot;
}

}  // namespace lvdot
