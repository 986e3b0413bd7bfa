// The rig of a bag, read before its first sensor message: intrinsics from the first
// usable camera_info, extrinsics from /tf_static along the chain body → sensor frame, the
// configuration for the rest. Sensor frame names come from the messages themselves.
#include "bag_setup.hpp"
#include "lvdot_ros/camera_info.hpp"
#include "lvdot_ros/tf_static.hpp"

namespace lvdot::ros1::detail {

namespace {

constexpr std::size_t kMaxStaticMessages = 1000;  // /tf_static is latched: a few per publisher

// The first message of `topic`, if there is one and it decodes.
template <typename M>
std::optional<M> firstMessage(BagSource& source, const std::string& topic, BagRig& out) {
  for (const RawMessage& raw : source.first(topic, 1)) {
    try {
      return decode<M>(raw);
    } catch (const std::exception& e) {
      out.warnings.push_back("cannot decode the first message on " + topic + ": " + e.what());
    }
  }
  return std::nullopt;
}

std::string pick(const std::string& option, const std::string& from_bag,
                 const std::string& fallback = "") {
  if (!option.empty()) return option;
  const std::string frame = stripSlash(from_bag);
  return frame.empty() ? fallback : frame;
}

void readBodyFrames(BagSource& source, const TopicPlan& plan, const BagReaderOptions& o,
                    BagRig& out) {
  std::string world, body;
  if (plan.odom_is_pose) {
    if (auto m = firstMessage<msg::PoseStamped>(source, plan.odom, out))
      world = toStd(m->header.frame_id);
  } else if (auto m = firstMessage<msg::Odometry>(source, plan.odom, out)) {
    world = toStd(m->header.frame_id);
    body = toStd(m->child_frame_id);
  }
  out.frames.world = pick(o.frames.world, world, "map");
  out.frames.body = pick(o.frames.body, body, "base_link");
}

struct CameraRead {
  std::optional<PinholeCamera> camera;
  std::string frame;  // as in the bag
};

// Intrinsics and frame name of one camera: camera_info first, else the image's frame.
CameraRead readCamera(BagSource& source, bool has_info, const std::string& info_topic,
                      bool has_image, const std::string& image_topic, BagRig& out) {
  CameraRead read;
  if (has_info) {
    if (auto info = firstMessage<msg::CameraInfo>(source, info_topic, out)) {
      read.frame = toStd(info->header.frame_id);
      try {
        read.camera = toCamera(*info, info_topic);
      } catch (const ConversionError& e) {
        out.warnings.push_back(std::string(e.what()) + "; using the configured intrinsics");
      }
    }
  }
  if (stripSlash(read.frame).empty() && has_image)
    if (auto image = firstMessage<msg::Image>(source, image_topic, out))
      read.frame = toStd(image->header.frame_id);
  return read;
}

StaticTransforms readStatic(BagSource& source, const TopicPlan& plan, const std::string& topic,
                            BagRig& out) {
  StaticTransforms tf;
  if (!plan.tf_static) return tf;
  for (const RawMessage& raw : source.first(topic, kMaxStaticMessages)) {
    try {
      tf.add(decode<msg::TFMessage>(raw), topic);
    } catch (const std::exception& e) {
      out.warnings.push_back(std::string("skipped part of a ") + topic + " message: " + e.what());
    }
  }
  return tf;
}

void extrinsics(const StaticTransforms& tf, const std::string& body, const std::string& frame,
                const std::string& topic, Pose& pose, bool& from_bag, BagRig& out) {
  if (frame.empty() || tf.empty()) return;
  if (const auto found = tf.lookup(body, frame)) {
    pose = *found;
    from_bag = true;
    return;
  }
  out.warnings.push_back(topic + " has no chain of static transforms from '" + body + "' to '" +
                         frame + "'; using the configured extrinsics");
}

// Intrinsics and frames of camera `i`; its extrinsics come once /tf_static is read.
void readCameraStreams(BagSource& source, const TopicPlan& plan, const BagReaderOptions& o,
                       std::size_t i, BagRig& out) {
  const CameraTopics& t = o.rig.cameras[i].topics;
  const CameraPlan& p = plan.cameras[i];
  CameraRig& rig = out.rig.cameras[i];
  CameraSources& from = out.sources.cameras[i];
  const CameraFrames given = i < o.frames.cameras.size() ? o.frames.cameras[i] : CameraFrames{};
  CameraFrames& frames = out.frames.cameras[i];
  const CameraRead depth = readCamera(source, p.depth_info, t.depth_info, p.depth, t.depth, out);
  if (depth.camera) rig.depth = *depth.camera;
  from.depth_intrinsics = depth.camera.has_value();
  frames.depth = pick(given.depth, depth.frame);
  const CameraRead color = readCamera(source, p.color_info, t.color_info, p.color, t.color, out);
  if (color.camera) rig.color = *color.camera;
  from.color_intrinsics = color.camera.has_value();
  frames.color = pick(given.color, color.frame);
}

// Two cameras in one frame would get one mount: most likely a misconfigured driver.
void warnSharedFrames(BagRig& out) {
  const auto& f = out.frames.cameras;
  const auto& rig = out.rig.cameras;
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      for (const std::string& frame : {f[i].depth, f[i].color})
        if (!frame.empty() && (frame == f[j].depth || frame == f[j].color))
          out.warnings.push_back("cameras '" + rig[j].name + "' and '" + rig[i].name +
                                 "' are both in frame '" + frame + "': they get one mount");
}

}  // namespace

BagRig readRig(BagSource& source, const TopicPlan& plan, const BagReaderOptions& o) {
  BagRig out;
  out.rig = o.rig.toRig();
  readBodyFrames(source, plan, o, out);
  std::string lidar_frame;
  if (plan.lidar && o.frames.lidar.empty())
    if (auto cloud = firstMessage<msg::PointCloud2>(source, o.topics.lidar, out))
      lidar_frame = toStd(cloud->header.frame_id);
  out.frames.lidar = pick(o.frames.lidar, lidar_frame);
  const std::size_t cameras = out.rig.cameras.size();
  out.sources.cameras.resize(cameras);
  out.frames.cameras.resize(cameras);
  for (std::size_t i = 0; i < cameras; ++i) readCameraStreams(source, plan, o, i, out);
  warnSharedFrames(out);
  const StaticTransforms tf = readStatic(source, plan, o.tf_static, out);
  const std::string& body = out.frames.body;
  extrinsics(tf, body, out.frames.lidar, o.tf_static, out.rig.body_to_lidar,
             out.sources.lidar_extrinsics, out);
  for (std::size_t i = 0; i < cameras; ++i) {
    CameraRig& rig = out.rig.cameras[i];
    CameraSources& from = out.sources.cameras[i];
    extrinsics(tf, body, out.frames.cameras[i].depth, o.tf_static, rig.body_to_depth,
               from.depth_extrinsics, out);
    extrinsics(tf, body, out.frames.cameras[i].color, o.tf_static, rig.body_to_color,
               from.color_extrinsics, out);
  }
  return out;
}

}  // namespace lvdot::ros1::detail
