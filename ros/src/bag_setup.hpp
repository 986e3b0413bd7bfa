#pragma once
// BagReader's set-up: which of the configured topics it uses (checked against the bag's
// topics and types), and the rig, frames and intrinsics it reads up front.
#include <optional>
#include <string>
#include <vector>

#include "bag_source.hpp"
#include "lvdot_ros/bag_reader.hpp"
#include "lvdot_ros/tf_poses.hpp"

namespace lvdot::ros1::detail {

// An image stream: the configured topic T as sensor_msgs/Image, or image_transport's
// T/compressed (color) or T/compressedDepth (depth) as sensor_msgs/CompressedImage.
struct ImagePlan {
  std::string topic;  // as in the bag; "" = not streamed
  bool compressed = false;
  explicit operator bool() const { return !topic.empty(); }
};

struct CameraPlan {
  ImagePlan depth, color;  // streamed
  bool depth_info = false, color_info = false;
};

enum class PoseStream { kOdometry, kPose, kTf, kStatic };

struct TopicPlan {
  bool lidar = false;               // streamed
  bool lidar_livox = false;         // Livox CustomMsg rather than sensor_msgs/PointCloud2
  std::vector<CameraPlan> cameras;  // per camera of the configured rig
  bool tf_static = false;
  bool tf = false;   // the bag has topics.tf (a TFMessage topic)
  std::string odom;  // the pose topic streamed (odometry, pose or tf); "" when static
  PoseStream pose = PoseStream::kOdometry;
};

// Throws BagError naming `path` for a missing required sensor or pose source (listing the
// bag's topics) or a used topic of the wrong type or definition.
TopicPlan planTopics(const MessageSource& source, const BagReaderOptions& options,
                     const std::string& path);

struct BagRig {
  SensorRig rig;
  RigSources sources;
  FrameIds frames;
  std::vector<std::string> warnings;
  std::optional<TfChain> chain;  // the world -> body chain when poses come from /tf
};

BagRig readRig(MessageSource& source, const TopicPlan& plan, const BagReaderOptions& options);

}  // namespace lvdot::ros1::detail
