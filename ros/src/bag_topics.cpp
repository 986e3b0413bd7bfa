#include <ros/message_traits.h>
#include <map>
#include <sstream>

#include "bag_setup.hpp"

namespace lvdot::ros1 {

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
  Checker(const BagSource& source, const std::string& path)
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

 private:
  const TopicInfo* find(const std::string& topic) const {
    if (topic.empty()) return nullptr;
    for (const TopicInfo& t : summary_.topics)
      if (t.topic == topic) return &t;
    return nullptr;
  }

  const BagSummary& summary_;
  std::string path_;
};

}  // namespace

TopicPlan planTopics(const BagSource& source, const BagReaderOptions& options,
                     const std::string& path) {
  const Checker check(source, path);
  const TopicsConfig& t = options.topics;
  TopicPlan plan;
  const auto use = [&](Use u, const std::string& name, const std::string& topic, auto tag) {
    using M = decltype(tag);
    if (u == Use::kIgnore) return false;
    if (check.present<M>(topic)) return true;
    if (u == Use::kRequire)
      check.missing("no " + name + " topic '" + topic + "' (" + typeOf<M>() + ")");
    return false;
  };
  plan.lidar = use(options.lidar, "LiDAR", t.lidar, msg::PointCloud2{});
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
    p.depth = use(options.depth, name + "depth", c.depth, msg::Image{});
    p.color = use(options.color, name + "color", c.color, msg::Image{});
    p.depth_info = check.present<msg::CameraInfo>(c.depth_info);
    p.color_info = check.present<msg::CameraInfo>(c.color_info);
    plan.cameras.push_back(p);
  }
  plan.tf_static = check.present<msg::TFMessage>(options.tf_static);
  if (check.present<msg::Odometry>(t.odom)) {
    plan.odom = t.odom;
  } else if (check.present<msg::PoseStamped>(t.pose)) {
    plan.odom = t.pose;
    plan.odom_is_pose = true;
  } else {
    check.missing("no odometry: neither '" + t.odom + "' (" + typeOf<msg::Odometry>() + ") nor '" +
                  t.pose + "' (" + typeOf<msg::PoseStamped>() + ")");
  }
  return plan;
}

}  // namespace detail
}  // namespace lvdot::ros1
