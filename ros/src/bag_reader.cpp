#include "lvdot_ros/bag_reader.hpp"

#include <ros/message_traits.h>
#include <algorithm>
#include <filesystem>

#include "bag_setup.hpp"
#include "lvdot_ros/image.hpp"
#include "lvdot_ros/odometry.hpp"
#include "lvdot_ros/pointcloud.hpp"
#include "lvdot_ros/reorder_buffer.hpp"

namespace lvdot::ros1 {

namespace {

enum class Role { kLidar, kDepth, kColor, kOdometry, kPose };

std::unique_ptr<detail::BagSource> openSource(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw BagError("bag '" + path + "': no such file");
  auto source = std::make_unique<detail::BagSource>(path);
  bool any = false;
  for (const TopicInfo& t : source->summary().topics) any = any || t.messages > 0;
  if (!any && !source->damage().empty())
    throw BagError("bag '" + path + "': no complete message: " + source->damage());
  return source;
}

template <typename M>
bool sameDefinition(const detail::RawMessage& raw) {
  return raw.connection->md5 == "*" ||
         raw.connection->md5 == ros::message_traits::MD5Sum<M>::value();
}

}  // namespace

struct BagReader::Impl {
  std::string path;
  BagReaderOptions options;
  std::unique_ptr<detail::BagSource> source;
  std::vector<TopicInfo> topics;
  detail::TopicPlan plan;
  detail::BagRig rig;
  struct Stream {
    Role role;
    int camera = 0;
  };
  std::map<std::string, Stream> roles;
  std::map<std::string, TopicCounts> counts;
  ReorderBuffer buffer;
  double begin = 0.0, end = 0.0, now = 0.0;
  bool ended = false, finished = false;
  std::optional<std::string> error;  // damage met while streaming, thrown once drained

  Impl(const std::string& p, BagReaderOptions o)
      : path(p), options(std::move(o)), buffer(options.reorder_window) {}

  void accept(const detail::RawMessage& raw);
  SensorMessage convert(Stream stream, const detail::RawMessage& raw) const;
};

SensorMessage BagReader::Impl::convert(Stream stream, const detail::RawMessage& raw) const {
  const std::string& topic = raw.connection->topic;
  const auto check = [&](bool same) {
    if (!same) throw ConversionError("message on " + topic + " has another definition (md5)");
  };
  switch (stream.role) {
    case Role::kLidar:
      check(sameDefinition<msg::PointCloud2>(raw));
      return toLidarScan(detail::decode<msg::PointCloud2>(raw), topic);
    case Role::kDepth: {
      check(sameDefinition<msg::Image>(raw));
      DepthFrame frame = toDepthFrame(detail::decode<msg::Image>(raw), topic, options.depth_scale);
      frame.camera = stream.camera;
      return frame;
    }
    case Role::kColor: {
      check(sameDefinition<msg::Image>(raw));
      ColorImage image = toColorImage(detail::decode<msg::Image>(raw), topic);
      image.camera = stream.camera;
      return image;
    }
    case Role::kOdometry:
      check(sameDefinition<msg::Odometry>(raw));
      return toOdometry(detail::decode<msg::Odometry>(raw), topic);
    case Role::kPose:
      check(sameDefinition<msg::PoseStamped>(raw));
      return toOdometry(detail::decode<msg::PoseStamped>(raw), topic);
  }
  throw ConversionError("unknown role");
}

void BagReader::Impl::accept(const detail::RawMessage& raw) {
  const auto role = roles.find(raw.connection->topic);
  if (role == roles.end()) return;
  TopicCounts& c = counts[role->first];
  const auto invalid = [&](const std::string& why) {
    ++c.invalid;
    if (c.first_error.empty()) c.first_error = why;
  };
  try {
    SensorMessage message = convert(role->second, raw);
    if (stampOf(message) <= 0.0) return invalid("message on " + role->first + " has no stamp");
    if (buffer.push(std::move(message), raw.bag_time))
      ++c.read;
    else
      ++c.late;
  } catch (const std::exception& e) {  // ConversionError, a short buffer, bad_alloc
    invalid(e.what());
  }
}

BagReader::BagReader(const std::string& path, BagReaderOptions options)
    : impl_(std::make_unique<Impl>(path, std::move(options))) {
  Impl& s = *impl_;
  s.source = openSource(path);
  s.topics = s.source->summary().topics;
  s.plan = detail::planTopics(*s.source, s.options, path);
  s.rig = detail::readRig(*s.source, s.plan, s.options);
  if (s.plan.lidar) s.roles[s.options.topics.lidar] = {Role::kLidar};
  for (std::size_t i = 0; i < s.plan.cameras.size(); ++i) {
    const CameraTopics& t = s.options.rig.cameras[i].topics;
    if (s.plan.cameras[i].depth) s.roles[t.depth] = {Role::kDepth, static_cast<int>(i)};
    if (s.plan.cameras[i].color) s.roles[t.color] = {Role::kColor, static_cast<int>(i)};
  }
  s.roles[s.plan.odom] = {s.plan.odom_is_pose ? Role::kPose : Role::kOdometry};
  std::vector<std::string> streamed;
  for (const auto& [topic, role] : s.roles) {
    streamed.push_back(topic);
    s.counts[topic];
  }
  s.begin = s.source->summary().begin;
  s.end = s.source->summary().end;
  s.now = s.begin;
  s.source->stream(streamed);
}

BagReader::~BagReader() = default;
BagReader::BagReader(BagReader&&) noexcept = default;
BagReader& BagReader::operator=(BagReader&&) noexcept = default;

std::optional<SensorMessage> BagReader::next() {
  Impl& s = *impl_;
  // Release whatever has waited out the window before reading on: the buffer then holds
  // only the last window of bag time.
  while (true) {
    if (auto message = s.buffer.pop(s.now, s.ended)) return message;
    if (s.ended) break;
    std::optional<detail::RawMessage> raw;
    try {
      raw = s.source->next();
    } catch (const BagError& e) {
      s.error = e.what();
    }
    if (!raw) {
      s.ended = true;
      continue;
    }
    s.now = std::max(s.now, raw->bag_time);
    s.accept(*raw);
  }
  s.finished = true;
  if (s.error) {
    const std::string error = *s.error;
    s.error.reset();
    throw BagError(error);
  }
  return std::nullopt;
}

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
  return std::any_of(c.begin(), c.end(), [](const detail::CameraPlan& p) { return p.depth; });
}
bool BagReader::hasColor() const {
  const auto& c = impl_->plan.cameras;
  return std::any_of(c.begin(), c.end(), [](const detail::CameraPlan& p) { return p.color; });
}
bool BagReader::hasDepth(std::size_t camera) const {
  return camera < impl_->plan.cameras.size() && impl_->plan.cameras[camera].depth;
}
bool BagReader::hasColor(std::size_t camera) const {
  return camera < impl_->plan.cameras.size() && impl_->plan.cameras[camera].color;
}
const std::string& BagReader::odometryTopic() const {
  return impl_->plan.odom;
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
