#pragma once
// Static transforms (tf2_msgs/TFMessage on /tf_static) → sensor extrinsics, and the
// rig's extrinsics → a TFMessage for writing.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lvdot/core/pose.hpp"
#include "lvdot/core/rig.hpp"
#include "lvdot_ros/frames.hpp"
#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1 {

// One transform of a TFMessage: the pose of `child` in `parent` at `stamp`.
struct FrameTransform {
  std::string parent, child;
  double stamp = 0.0;
  Pose pose = Pose::Identity();
};

// Every transform of the message, frame names without a leading '/'. Throws
// ConversionError (naming `topic`) for an empty frame, a non-finite translation or a zero
// quaternion.
std::vector<FrameTransform> toTransforms(const msg::TFMessage& message, const std::string& topic);
FrameTransform toFrameTransform(const msg::TransformStamped& transform, const std::string& topic);

// The static tf tree: each child frame has one parent and the pose of the child in the
// parent (p_parent = T · p_child). A later transform of the same child replaces the
// earlier one, as tf2 does. Leading '/' in frame names is ignored.
class StaticTransforms {
 public:
  // Throws ConversionError (naming `topic`) for a transform with an empty frame, a
  // non-finite translation or a zero quaternion; the transforms before it are kept.
  void add(const msg::TFMessage& message, const std::string& topic = "/tf_static");
  void add(const std::string& parent, const std::string& child, const Pose& parent_from_child);

  // The pose of `frame` in `base` (p_base = T · p_frame), composed along the tree through
  // their common ancestor; none when they are not connected. Identity when equal.
  std::optional<Pose> lookup(const std::string& base, const std::string& frame) const;
  // The frames from `frame` up to the root of its tree, `frame` first.
  std::vector<std::string> pathToRoot(const std::string& frame) const;
  // The pose of `child` in its parent, when `child` has one.
  std::optional<Pose> edge(const std::string& child) const;
  // Every link: child frame -> (parent frame, pose).
  std::map<std::string, std::pair<std::string, Pose>> edges() const;
  bool empty() const { return edges_.empty(); }
  std::size_t size() const { return edges_.size(); }

 private:
  struct Edge {
    std::string parent;
    Pose pose;  // child in parent
  };
  // Pose of `frame` in the root of its tree, and that root's name.
  std::pair<Pose, std::string> toRoot(const std::string& frame) const;

  std::map<std::string, Edge> edges_;  // by child frame
};

// body → lidar, body → depth, body → color (one transform for depth and color when they
// share a frame name and a pose). Throws ConversionError when they share a name but not a
// pose, or for an invalid stamp.
msg::TFMessage rigTransforms(const SensorRig& rig, const FrameIds& frames, double stamp);

}  // namespace lvdot::ros1
