#include "lvdot_ros/bag_reader.hpp"

#include <ros/message_traits.h>
#include <algorithm>
#include <filesystem>

#include "bag_reader_impl.hpp"
#include "bag_setup.hpp"
#include "cdr.hpp"
#include "image_wire.hpp"
#include "lvdot/media/codecs.hpp"
#include "lvdot_ros/compressed_image.hpp"
#include "lvdot_ros/image.hpp"
#include "lvdot_ros/livox.hpp"
#include "lvdot_ros/odometry.hpp"
#include "lvdot_ros/pointcloud.hpp"
#include "lvdot_ros/reorder_buffer.hpp"
#include "lvdot_ros/tf_poses.hpp"
#include "pointcloud_times.hpp"
#include "reused_buffers.hpp"

namespace lvdot::ros1 {

namespace {

using detail::Role;

std::unique_ptr<detail::MessageSource> openSource(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) && !std::filesystem::is_directory(path, ec))
    throw BagError("bag '" + path + "': no such file");
  auto source = detail::openMessageSource(path);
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

// A sensor_msgs/Image read in place.
ImageView imageOf(const detail::RawMessage& raw) {
  const std::string& topic = raw.connection->topic;
  if (raw.encoding == detail::Encoding::kCdr) return cdr::readImage(raw.bytes, raw.size, topic);
  return detail::readImage(raw.bytes, raw.size, topic);
}

}  // namespace

SensorMessage BagReader::Impl::convert(Stream stream, const detail::RawMessage& raw) {
  const std::string& topic = raw.connection->topic;
  const auto check = [&](bool same) {
    if (!same) throw ConversionError("message on " + topic + " has another definition (md5)");
  };
  switch (stream.role) {
    case Role::kLidar:
      check(sameDefinition<msg::PointCloud2>(raw));
      // A ROS1 cloud is read where it lies in the chunk, as images are.
      if (raw.encoding == detail::Encoding::kCdr)
        return toLidarScan(detail::decode<msg::PointCloud2>(raw), topic, options.lidar_times);
      return detail::toLidarScan(detail::readCloud(raw.bytes, raw.size, topic), topic,
                                 options.lidar_times);
    case Role::kLivox: {
      auto it = livox.find(raw.connection);
      const bool cdr = raw.encoding == detail::Encoding::kCdr;
      // A ROS 2 CustomMsg is the driver's fixed layout, rewritten in ROS1's wire format.
      const std::string& definition = cdr ? cdr::kLivoxDefinition : raw.connection->definition;
      if (it == livox.end())
        it = livox.emplace(raw.connection, LivoxDecoder(definition, topic)).first;
      if (!cdr) return it->second.decode(raw.bytes, raw.size, options.lidar_times);
      const std::vector<std::uint8_t> ros1 = cdr::livoxToRos1(raw.bytes, raw.size);
      return it->second.decode(ros1.data(), ros1.size(), options.lidar_times);
    }
    case Role::kDepth: {
      check(sameDefinition<msg::Image>(raw));
      const ImageView image = imageOf(raw);
      const int type = decodedDepthType(image.encoding, image.big_endian, options.depth_scale);
      DepthFrame frame =
          toDepthFrame(image, topic, options.depth_scale,
                       depth_buffers.take(image.height, image.width, image.size, type));
      frame.camera = stream.camera;
      return frame;
    }
    case Role::kDepthCompressed: {
      check(sameDefinition<msg::CompressedImage>(raw));
      DepthFrame frame =
          toDepthFrame(detail::decode<msg::CompressedImage>(raw), topic, options.depth_scale);
      frame.camera = stream.camera;
      return frame;
    }
    case Role::kColor: {
      check(sameDefinition<msg::Image>(raw));
      ColorImage image = toColorImage(imageOf(raw), topic);
      image.camera = stream.camera;
      return image;
    }
    case Role::kColorCompressed: {
      check(sameDefinition<msg::CompressedImage>(raw));
      ColorImage image = toColorImage(detail::decode<msg::CompressedImage>(raw), topic);
      image.camera = stream.camera;
      return image;
    }
    case Role::kOdometry:
      check(sameDefinition<msg::Odometry>(raw));
      return toOdometry(detail::decode<msg::Odometry>(raw), topic);
    case Role::kPose:
      check(sameDefinition<msg::PoseStamped>(raw));
      return toOdometry(detail::decode<msg::PoseStamped>(raw), topic);
    case Role::kTf:
      break;
  }
  throw ConversionError("unknown role");
}

// A /tf message: the body poses it completes (none when it moves no link of the chain).
std::vector<SensorMessage> BagReader::Impl::convertTf(const detail::RawMessage& raw) {
  const std::string& topic = raw.connection->topic;
  if (!sameDefinition<msg::TFMessage>(raw))
    throw ConversionError("message on " + topic + " has another definition (md5)");
  std::vector<SensorMessage> out;
  for (OdometryMsg& pose : tf->add(toTransforms(detail::decode<msg::TFMessage>(raw), topic)))
    out.push_back(std::move(pose));
  return out;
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
    if (role->second.role == Role::kTf) {
      // A /tf message is read when it decodes, late when a pose it completes came too late,
      // invalid when the chain had a gap at its stamp.
      const long gaps = tf->gaps();
      bool late = false;
      for (SensorMessage& pose : convertTf(raw))
        late = !buffer.push(std::move(pose), raw.bag_time, role->first) || late;
      if (tf->gaps() > gaps) return invalid(raw.connection->topic + ": " + tf->firstGap());
      ++(late ? c.late : c.read);
      return;
    }
    SensorMessage message = convert(role->second, raw);
    if (stampOf(message) <= 0.0) return invalid("message on " + role->first + " has no stamp");
    if (buffer.push(std::move(message), raw.bag_time, role->first))
      ++c.read;
    else
      ++c.late;
  } catch (const cdr::Truncated& e) {
    // A ROS 2 message shorter than its CDR says: the file is damaged there (a ROS1 bag's
    // record lengths catch that before decoding). Reading stops, as at a bag's damage.
    invalid(e.what());
    error = source->where(raw) + ": " + raw.connection->topic + ": " + e.what();
    ended = true;
  } catch (const media::PluginError&) {
    throw;                             // the codecs are not installed: no message could be decoded
  } catch (const std::exception& e) {  // ConversionError, a short buffer, bad_alloc
    invalid(e.what());
  }
}

// Topics the run does not stream: every message skipped, with the reason.
void BagReader::Impl::countUnused() {
  std::map<std::string, std::string> setup;  // topics read up front for the rig
  setup[options.tf_static] = "read up front for the extrinsics";
  for (const CameraConfig& camera : options.rig.cameras) {
    setup[camera.topics.depth_info] = "read up front for the intrinsics";
    setup[camera.topics.color_info] = "read up front for the intrinsics";
  }
  for (const TopicInfo& t : topics) {
    if (roles.count(t.topic)) continue;
    TopicCounts& c = counts[t.topic];
    c.unused = static_cast<long>(t.messages);
    const auto it = setup.find(t.topic);
    if (it != setup.end())
      c.unused_reason = it->second;
    else if (t.topic == options.topics.tf || t.topic == options.topics.odom ||
             t.topic == options.topics.pose)
      c.unused_reason = plan.odom.empty() ? "the sensors are static (pose_source static)"
                                          : "the body poses come from " + plan.odom;
    else
      c.unused_reason = "not an input of this run";
  }
}

// Past damage, a streamed topic's messages that were never reached.
void BagReader::Impl::countUnreached() {
  for (const TopicInfo& t : topics) {
    if (!roles.count(t.topic)) continue;
    TopicCounts& c = counts[t.topic];
    const long seen = c.read + c.late + c.invalid;
    c.unreached = std::max(0L, static_cast<long>(t.messages) - seen);
  }
}

BagReader::BagReader(const std::string& path, BagReaderOptions options)
    : impl_(std::make_unique<Impl>(path, std::move(options))) {
  Impl& s = *impl_;
  s.source = openSource(path);
  s.topics = s.source->summary().topics;
  s.plan = detail::planTopics(*s.source, s.options, path);
  s.rig = detail::readRig(*s.source, s.plan, s.options);
  if (s.plan.lidar)
    s.roles[s.options.topics.lidar] = {s.plan.lidar_livox ? Role::kLivox : Role::kLidar};
  for (std::size_t i = 0; i < s.plan.cameras.size(); ++i) {
    const detail::CameraPlan& p = s.plan.cameras[i];
    const int camera = static_cast<int>(i);
    if (p.depth)
      s.roles[p.depth.topic] = {p.depth.compressed ? Role::kDepthCompressed : Role::kDepth, camera};
    if (p.color)
      s.roles[p.color.topic] = {p.color.compressed ? Role::kColorCompressed : Role::kColor, camera};
  }
  if (s.plan.pose == detail::PoseStream::kOdometry) s.roles[s.plan.odom] = {Role::kOdometry};
  if (s.plan.pose == detail::PoseStream::kPose) s.roles[s.plan.odom] = {Role::kPose};
  if (s.plan.pose == detail::PoseStream::kTf) {
    s.roles[s.plan.odom] = {Role::kTf};
    s.tf.emplace(*s.rig.chain, s.options.tf_max_gap);
  }
  std::vector<std::string> streamed;
  for (const auto& [topic, role] : s.roles) {
    streamed.push_back(topic);
    s.counts[topic];
  }
  s.begin = s.source->summary().begin;
  s.end = s.source->summary().end;
  s.now = s.begin;
  s.countUnused();
  s.source->stream(streamed);
}

BagReader::~BagReader() = default;
BagReader::BagReader(BagReader&&) noexcept = default;
BagReader& BagReader::operator=(BagReader&&) noexcept = default;

std::optional<SensorMessage> BagReader::next() {
  std::optional<BagMessage> m = nextMessage();
  if (!m) return std::nullopt;
  return std::move(m->message);
}

std::optional<BagMessage> BagReader::nextMessage() {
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
  s.countUnreached();
  if (s.error) {
    const std::string error = *s.error;
    s.error.reset();
    throw BagError(error);
  }
  return std::nullopt;
}

}  // namespace lvdot::ros1
