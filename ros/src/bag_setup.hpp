#pragma once
// BagReader's set-up: which of the configured topics it uses (checked against the bag's
// topics and types), and the rig, frames and intrinsics it reads up front.
#include <string>
#include <vector>

#include "bag_source.hpp"
#include "lvdot_ros/bag_reader.hpp"

namespace lvdot::ros1::detail {

struct CameraPlan {
  bool depth = false, color = false;  // streamed
  bool depth_info = false, color_info = false;
};

struct TopicPlan {
  bool lidar = false;               // streamed
  std::vector<CameraPlan> cameras;  // per camera of the configured rig
  bool tf_static = false;
  std::string odom;           // the odometry topic streamed
  bool odom_is_pose = false;  // geometry_msgs/PoseStamped rather than nav_msgs/Odometry
};

// Throws BagError naming `path` for a missing required sensor or odometry (listing the
// bag's topics) or a used topic of the wrong type or definition.
TopicPlan planTopics(const BagSource& source, const BagReaderOptions& options,
                     const std::string& path);

struct BagRig {
  SensorRig rig;
  RigSources sources;
  FrameIds frames;
  std::vector<std::string> warnings;
};

BagRig readRig(BagSource& source, const TopicPlan& plan, const BagReaderOptions& options);

}  // namespace lvdot::ros1::detail
