#include <ros/message_traits.h>
#include <map>
#include <sstream>

#include "bag_setup.hpp"
#include "lvdot_ros/livox.hpp"

namespace lvdot::ros1 {

std::string toString(PoseSource source) {
  switch (source) {
    case PoseSource::kAuto:
      return "auto";
    case PoseSource::kOdometry:
      return "odometry";
    case PoseSource::kTf:
      return "tf";
    case PoseSource::kStatic:
      return "static";
  }
  return "auto";
}

PoseSource parsePoseSource(const std::string& name) {
  if (name == "auto") return PoseSource::kAuto;
  if (name == "odometry") return PoseSource::kOdometry;
  if (name == "tf") return PoseSource::kTf;
  if (name == "static") return PoseSource::kStatic;
  throw std::invalid_argument("unknown pose source '" + name +
                              "' (expected auto, odometry, tf or static)");
}

std::string describeTopics(const std::vector<TopicInfo>& topics) {
  if (topics.empty()) return "  (no topics)\n";
  std::ostringstream out;
  for (const TopicInfo& t : topics)
    out << "  " << t.topic << "  " << t.type << "  (" << t.messages << " messages)\n";
  return out.str();
}

namespace detail {

namespace {

template <typename M>
std::string typeOf() {
  return ros::message_traits::DataType<M>::value();
}

class Checker {
 public:
  Checker(const MessageSource& source, const std::string& path)
      : summary_(source.summary()), path_(path) {}

  // Whether `topic` is in the bag; throws when it is there with another type.
  template <typename M>
  bool present(const std::string& topic) const {
    const TopicInfo* info = find(topic);
    if (!info) return false;
    const std::string type = typeOf<M>();
    if (info->type != type)
      throw BagError("bag '" + path_ + "': topic " + topic + " has type " + info->type +
                     ", expected " + type);
    const std::string& md5 = summary_.md5.at(topic);
    if (md5 != "*" && md5 != ros::message_traits::MD5Sum<M>::value())
      throw BagError("bag '" + path_ + "': topic " + topic + " (" + type +
                     ") has another message definition (md5 " + md5 + ") than this build's");
    return true;
  }

  [[noreturn]] void missing(const std::string& what) const {
    throw BagError("bag '" + path_ + "': " + what + "; the bag has:\n" +
                   describeTopics(summary_.topics));
  }

  const TopicInfo* find(const std::string& topic) const {
    if (topic.empty()) return nullptr;
    for (const TopicInfo& t : summary_.topics)
      if (t.topic == topic) return &t;
    return nullptr;
  }

  const BagSummary& summary_;
  std::string path_;
};

// The LiDAR topic: sensor_msgs/PointCloud2, or a Livox driver's CustomMsg.
bool planLidar(const Checker& check, Use use, const std::string& topic, TopicPlan& plan) {
  if (use == Use::kIgnore) return false;
  const TopicInfo* info = check.find(topic);
  if (info && isLivoxCustomMsg(info->type)) {
    plan.lidar_livox = true;
    return true;
  }
  if (info) return check.present<msg::PointCloud2>(topic);  // throws for another type
  if (use == Use::kRequire)
    check.missing("no LiDAR topic '" + topic + "' (" + typeOf<msg::PointCloud2>() +
                  " or livox_ros_driver(2)/CustomMsg)");
  return false;
}

// An image topic T, else its compressed form T + `suffix`.
ImagePlan planImage(const Checker& check, Use use, const std::string& name,
                    const std::string& topic, const std::string& suffix) {
  if (use == Use::kIgnore) return {};
  if (check.present<msg::Image>(topic)) return {topic, false};
  if (check.present<msg::CompressedImage>(topic + suffix)) return {topic + suffix, true};
  if (use == Use::kRequire)
    check.missing("no " + name + " topic '" + topic + "' (" + typeOf<msg::Image>() + "), nor '" +
                  topic + suffix + "' (" + typeOf<msg::CompressedImage>() + ")");
  return {};
}

// Where the body pose comes from, by PoseSource.
void planPose(const Checker& check, const BagReaderOptions& options, TopicPlan& plan) {
  const TopicsConfig& t = options.topics;
  const PoseSource source = options.pose_source;
  if (source == PoseSource::kStatic) {
    plan.pose = PoseStream::kStatic;
    return;
  }
  if (source != PoseSource::kTf) {
    if (check.present<msg::Odometry>(t.odom)) {
      plan.odom = t.odom;
      plan.pose = PoseStream::kOdometry;
      return;
    }
    if (check.present<msg::PoseStamped>(t.pose)) {
      plan.odom = t.pose;
      plan.pose = PoseStream::kPose;
      return;
    }
  }
  if (source != PoseSource::kOdometry && plan.tf) {
    plan.odom = t.tf;
    plan.pose = PoseStream::kTf;
    return;
  }
  const std::string odom = "'" + t.odom + "' (" + typeOf<msg::Odometry>() + ") nor '" + t.pose +
                           "' (" + typeOf<msg::PoseStamped>() + ")";
  const std::string tf = "'" + t.tf + "' (" + typeOf<msg::TFMessage>() + ")";
  const std::string hint = " (for a sensor that does not move: --static)";
  if (source == PoseSource::kOdometry) check.missing("no odometry: neither " + odom + hint);
  if (source == PoseSource::kTf) check.missing("no body poses: no " + tf + hint);
  check.missing("no body poses: no odometry (neither " + odom + ") and no " + tf + hint);
}

}  // namespace

TopicPlan planTopics(const MessageSource& source, const BagReaderOptions& options,
                     const std::string& path) {
  const Checker check(source, path);
  const TopicsConfig& t = options.topics;
  TopicPlan plan;
  plan.lidar = planLidar(check, options.lidar, t.lidar, plan);
  std::map<std::string, std::string> stream_of;  // a topic read for two streams is an error
  for (const CameraConfig& camera : options.rig.cameras) {
    const CameraTopics& c = camera.topics;
    for (const auto& [topic, stream] : {std::pair(&c.depth, "depth"), {&c.color, "color"}}) {
      const std::string who = "camera '" + camera.name + "' " + stream;
      const auto [it, added] = stream_of.emplace(*topic, who);
      if (!added)
        throw BagError("bag '" + path + "': " + it->second + " and " + who +
                       " are configured on the same topic '" + *topic + "'");
    }
    const std::string name = "camera '" + camera.name + "' ";
    CameraPlan p;
    p.depth = planImage(check, options.depth, name + "depth", c.depth, "/compressedDepth");
    p.color = planImage(check, options.color, name + "color", c.color, "/compressed");
    p.depth_info = check.present<msg::CameraInfo>(c.depth_info);
    p.color_info = check.present<msg::CameraInfo>(c.color_info);
    plan.cameras.push_back(p);
  }
  plan.tf_static = check.present<msg::TFMessage>(options.tf_static);
  plan.tf = check.present<msg::TFMessage>(t.tf);
  planPose(check, options, plan);
  return plan;
}

}  // namespace detail
}  // namespace lvdot::ros1
