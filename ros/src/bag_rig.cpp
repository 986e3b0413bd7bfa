// The rig of a bag, read before its first sensor message: intrinsics from the first
// usable camera_info, extrinsics from /tf_static along the chain body → sensor frame, the
// configuration for the rest. Sensor frame names come from the messages themselves.
#include <map>
#include <set>

#include "bag_setup.hpp"
#include "lvdot_ros/camera_info.hpp"
#include "lvdot_ros/rig_resolve.hpp"
#include "lvdot_ros/tf_static.hpp"

namespace lvdot::ros1::detail {

namespace {

constexpr std::size_t kMaxStaticMessages = 1000;  // /tf_static is latched: a few per publisher
// The first /tf messages give the tree's shape (which links exist, which never move):
// a few seconds of a 50-100 Hz tf stream.
constexpr std::size_t kTfShapeMessages = 500;

// The first message of `topic`, if there is one and it decodes.
template <typename M>
std::optional<M> firstMessage(MessageSource& source, const std::string& topic, BagRig& out) {
  for (const RawMessage& raw : source.first(topic, 1)) {
    try {
      return decode<M>(raw);
    } catch (const std::exception& e) {
      out.warnings.push_back("cannot decode the first message on " + topic + ": " + e.what());
    }
  }
  return std::nullopt;
}

// Every stamped message starts with a std_msgs/Header: the frame of any of them.
std::string firstFrame(MessageSource& source, const std::string& topic, BagRig& out) {
  const auto header = firstMessage<msg::Header>(source, topic, out);
  return header ? toStd(header->frame_id) : "";
}

std::string pick(const std::string& option, const std::string& from_bag,
                 const std::string& fallback = "") {
  if (!option.empty()) return option;
  const std::string frame = stripSlash(from_bag);
  return frame.empty() ? fallback : frame;
}

// The first /tf transforms (skipping undecodable messages, with a warning).
std::vector<FrameTransform> readTfShape(MessageSource& source, const TopicPlan& plan,
                                        const std::string& topic, BagRig& out) {
  std::vector<FrameTransform> seen;
  if (!plan.tf) return seen;
  for (const RawMessage& raw : source.first(topic, kTfShapeMessages)) {
    try {
      for (FrameTransform& t : toTransforms(decode<msg::TFMessage>(raw), topic))
        seen.push_back(std::move(t));
    } catch (const std::exception& e) {
      out.warnings.push_back(std::string("skipped a ") + topic + " message: " + e.what());
    }
  }
  return seen;
}

void readBodyFrames(MessageSource& source, const TopicPlan& plan, const BagReaderOptions& o,
                    const StaticTransforms& fixed, const std::vector<FrameTransform>& tf,
                    BagRig& out) {
  std::string world, body;
  if (plan.pose == PoseStream::kPose) {
    world = firstFrame(source, plan.odom, out);
  } else if (plan.pose == PoseStream::kOdometry) {
    if (auto m = firstMessage<msg::Odometry>(source, plan.odom, out)) {
      world = toStd(m->header.frame_id);
      body = toStd(m->child_frame_id);
    }
  } else if (plan.pose == PoseStream::kTf) {
    body = pick(o.frames.body, o.body_frame);
    try {
      out.chain = findChain(stripSlash(o.tf_world_frame), body, fixed, tf);
    } catch (const ConversionError& e) {
      throw BagError("bag '" + source.path() + "': " + plan.odom + ": " + e.what());
    }
    world = out.chain->world();
  }
  out.frames.world = pick(o.frames.world, world, "map");
  out.frames.body = pick(o.frames.body, body, "base_link");
}

struct CameraRead {
  std::optional<PinholeCamera> camera;
  std::string frame;  // as in the bag
};

// Intrinsics and frame name of one camera: camera_info first, else the image's frame.
CameraRead readCamera(MessageSource& source, bool has_info, const std::string& info_topic,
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
    read.frame = firstFrame(source, image_topic, out);
  return read;
}

StaticTransforms readStatic(MessageSource& source, const TopicPlan& plan, const std::string& topic,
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

// The /tf links whose samples never change, added to `tf` where it has no such link.
void addFixedLinks(StaticTransforms& tf, const std::vector<FrameTransform>& seen) {
  std::map<std::string, const FrameTransform*> first;
  std::set<std::string> moving;
  for (const FrameTransform& t : seen) {
    const auto [it, added] = first.emplace(t.child, &t);
    if (!added && !it->second->pose.isApprox(t.pose, 1e-9)) moving.insert(t.child);
  }
  for (const auto& [child, t] : first)
    if (!moving.count(child) && !tf.edge(child)) tf.add(t->parent, child, t->pose);
}

// Intrinsics and frame names of camera `i`.
void readCameraStreams(MessageSource& source, const TopicPlan& plan, const BagReaderOptions& o,
                       std::size_t i, SeenCamera& seen, BagRig& out) {
  const CameraTopics& t = o.rig.cameras[i].topics;
  const CameraPlan& p = plan.cameras[i];
  const CameraFrames given = i < o.frames.cameras.size() ? o.frames.cameras[i] : CameraFrames{};
  CameraFrames& frames = out.frames.cameras[i];
  const CameraRead depth =
      readCamera(source, p.depth_info, t.depth_info, bool(p.depth), p.depth.topic, out);
  seen.depth = depth.camera;
  frames.depth = pick(given.depth, depth.frame);
  const CameraRead color =
      readCamera(source, p.color_info, t.color_info, bool(p.color), p.color.topic, out);
  seen.color = color.camera;
  frames.color = pick(given.color, color.frame);
  seen.depth_frame = frames.depth;
  seen.color_frame = frames.color;
}

// Two cameras in one frame would get one mount: most likely a misconfigured driver.
void warnSharedFrames(const RigConfig& rig, BagRig& out) {
  const auto& f = out.frames.cameras;
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      for (const std::string& frame : {f[i].depth, f[i].color})
        if (!frame.empty() && (frame == f[j].depth || frame == f[j].color))
          out.warnings.push_back("cameras '" + rig.cameras[j].name + "' and '" +
                                 rig.cameras[i].name + "' are both in frame '" + frame +
                                 "': they get one mount");
}

}  // namespace

BagRig readRig(MessageSource& source, const TopicPlan& plan, const BagReaderOptions& o) {
  BagRig out;
  StaticTransforms tf = readStatic(source, plan, o.tf_static, out);
  const std::vector<FrameTransform> tf_shape = readTfShape(source, plan, o.topics.tf, out);
  readBodyFrames(source, plan, o, tf, tf_shape, out);
  // Transforms on /tf that never change (some drivers publish their mounts there) serve
  // as extrinsics where /tf_static has none.
  addFixedLinks(tf, tf_shape);
  std::string lidar_frame;
  if (plan.lidar && o.frames.lidar.empty()) lidar_frame = firstFrame(source, o.topics.lidar, out);
  out.frames.lidar = pick(o.frames.lidar, lidar_frame);
  SeenRig seen;
  seen.body_frame = out.frames.body;
  seen.lidar_frame = out.frames.lidar;
  seen.cameras.resize(o.rig.cameras.size());
  out.frames.cameras.resize(o.rig.cameras.size());
  for (std::size_t i = 0; i < seen.cameras.size(); ++i)
    readCameraStreams(source, plan, o, i, seen.cameras[i], out);
  warnSharedFrames(o.rig, out);
  ResolvedRig resolved = resolveRig(o.rig, seen, tf);
  out.rig = std::move(resolved.rig);
  out.sources = std::move(resolved.sources);
  for (std::string& w : resolved.warnings) out.warnings.push_back(std::move(w));
  return out;
}

}  // namespace lvdot::ros1::detail
