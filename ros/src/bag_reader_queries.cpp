// What BagReader tells about the bag it reads: topics, rig, frames, streams, counts.
#include "bag_reader_impl.hpp"

namespace lvdot::ros1 {

using detail::Role;

const std::string& BagReader::path() const {
  return impl_->path;
}
const std::vector<TopicInfo>& BagReader::topics() const {
  return impl_->topics;
}
const SensorRig& BagReader::rig() const {
  return impl_->rig.rig;
}
const RigSources& BagReader::rigSources() const {
  return impl_->rig.sources;
}
const FrameIds& BagReader::frames() const {
  return impl_->rig.frames;
}
bool BagReader::hasLidar() const {
  return impl_->plan.lidar;
}
bool BagReader::hasDepth() const {
  const auto& c = impl_->plan.cameras;
  return std::any_of(c.begin(), c.end(), [](const detail::CameraPlan& p) { return bool(p.depth); });
}
bool BagReader::hasColor() const {
  const auto& c = impl_->plan.cameras;
  return std::any_of(c.begin(), c.end(), [](const detail::CameraPlan& p) { return bool(p.color); });
}
bool BagReader::hasDepth(std::size_t camera) const {
  return camera < impl_->plan.cameras.size() && bool(impl_->plan.cameras[camera].depth);
}
bool BagReader::hasColor(std::size_t camera) const {
  return camera < impl_->plan.cameras.size() && bool(impl_->plan.cameras[camera].color);
}
const std::string& BagReader::odometryTopic() const {
  return impl_->plan.odom;
}
const std::string& BagReader::lidarTopic() const {
  return impl_->options.topics.lidar;
}

StreamRole BagReader::roleOf(const std::string& topic) const {
  const auto it = impl_->roles.find(topic);
  if (it == impl_->roles.end()) return StreamRole::kNone;
  switch (it->second.role) {
    case Role::kLidar:
    case Role::kLivox:
      return StreamRole::kLidar;
    case Role::kDepth:
    case Role::kDepthCompressed:
      return StreamRole::kDepth;
    case Role::kColor:
    case Role::kColorCompressed:
      return StreamRole::kColor;
    default:
      return StreamRole::kPose;
  }
}

PoseSource BagReader::poseSource() const {
  switch (impl_->plan.pose) {
    case detail::PoseStream::kOdometry:
    case detail::PoseStream::kPose:
      return PoseSource::kOdometry;
    case detail::PoseStream::kTf:
      return PoseSource::kTf;
    case detail::PoseStream::kStatic:
      break;
  }
  return PoseSource::kStatic;
}
const std::map<std::string, TopicCounts>& BagReader::counts() const {
  return impl_->counts;
}
const std::vector<std::string>& BagReader::warnings() const {
  return impl_->rig.warnings;
}
bool BagReader::indexed() const {
  return impl_->source->indexed();
}
std::string BagReader::damage() const {
  return impl_->source->damage();
}

double BagReader::progress() const {
  const Impl& s = *impl_;
  if (s.finished) return 1.0;
  if (!(s.end > s.begin)) return 0.0;
  return std::clamp((s.now - s.begin) / (s.end - s.begin), 0.0, 1.0);
}

}  // namespace lvdot::ros1
