#pragma once
// `lvdot run --record results.bag|.mcap`: the results as a ROS1 bag, for RViz and `rosbag
// play`, or as ROS 2 messages (CDR, ros2msg schemas) in an MCAP, for Foxglove Studio
// (docs/formats.md §7); the file's extension decides, as for BagWriter. The backend of
// lvdot/io/result_recorder.hpp.
#include <memory>
#include <string>

#include "lvdot/config.hpp"
#include "lvdot/io/result_recorder.hpp"
#include "lvdot_ros/frames.hpp"

namespace lvdot::ros1 {

// The results' own topics.
inline constexpr const char* kObstaclesTopic = "/lvdot/obstacles";  // lvdot_msgs/ObstacleArray
inline constexpr const char* kMarkersTopic = "/lvdot/markers";      // MarkerArray
inline constexpr const char* kImageTopic = "/lvdot/image";          // Image, boxes drawn in
inline constexpr const char* kTfTopic = "/tf";  // world → body at each odometry stamp

// Writes through BagWriter: odometry and the LiDAR cloud on the input's topics
// (`topics`), tf_static from `rig` with `frames`, and the results' topics, the same
// messages in either format. Throws BagError naming the file when it cannot be created.
std::unique_ptr<RecordBackend> makeResultBag(const std::string& path, const SensorRig& rig,
                                             const TopicsConfig& topics, const FrameIds& frames);

}  // namespace lvdot::ros1
