#pragma once
// Reads a ROS1 bag, an MCAP file, a rosbag2 .db3 or a rosbag2 folder (docs/formats.md §1;
// ROS 2 messages in CDR, no ROS 2 needed) as lvdot sensor messages in header-stamp order, with
// the rig (intrinsics from camera_info, extrinsics from /tf_static, the configuration
// for what the bag lacks) known before the first message. No ROS master is needed.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lvdot/config.hpp"
#include "lvdot/core/messages.hpp"
#include "lvdot/core/rig.hpp"
#include "lvdot/depth/depth_image.hpp"
#include "lvdot_ros/bag_message.hpp"
#include "lvdot_ros/frames.hpp"
#include "lvdot_ros/msgs.hpp"
#include "lvdot_ros/point_times.hpp"
#include "lvdot_ros/rig_resolve.hpp"

namespace lvdot::ros1 {

// What to do with a sensor topic: skip it, use it when the bag has it, or fail without it.
enum class Use { kIgnore, kIfPresent, kRequire };

// Where the body pose comes from (PipelineConfig::pose_source): the odometry topic (else
// the pose topic), the /tf chain, none (a sensor that does not move: the pipeline is given
// a fixed pose), or the first of odometry and /tf the bag has.
enum class PoseSource { kAuto, kOdometry, kTf, kStatic };
// "auto", "odometry", "tf", "static"; throws std::invalid_argument for anything else.
PoseSource parsePoseSource(const std::string& name);
std::string toString(PoseSource source);  // the name parsePoseSource takes

struct BagReaderOptions {
  TopicsConfig topics;
  std::string tf_static = "/tf_static";
  // The cameras (with their topics), and mounts and intrinsics for whatever the bag's
  // camera_info / tf_static lack.
  RigConfig rig;
  FrameIds frames = FrameIds::fromBag();  // an empty name is taken from the bag (see frames())
  Use lidar = Use::kIfPresent, depth = Use::kIfPresent, color = Use::kIfPresent;
  double reorder_window = 0.5;  // s of bag time a message waits for earlier-stamped ones
  double depth_scale = kDefaultDepthScale;  // metres per unit of a 16UC1 depth image
  PoseSource pose_source = PoseSource::kAuto;
  std::string body_frame = "base_link";  // the body's tf frame (poses from /tf)
  std::string tf_world_frame;            // "" = the root of the tf tree above body_frame
  double tf_max_gap = 1.0;               // s, a /tf link sampled further apart is a gap
  PointTimeOptions lidar_times;          // how the LiDAR's per-point time fields read
};

struct TopicInfo {
  std::string topic, type;
  std::size_t messages = 0;
};

// What a streamed topic carries.
enum class StreamRole { kNone, kLidar, kDepth, kColor, kPose };

// Per topic of the bag, every message accounted for: delivered (read); skipped because
// its stamp came more than the reorder window late, because it could not be converted
// (first reason kept), or because the run does not use the topic (with the reason); or
// never reached, past damage in the bag.
struct TopicCounts {
  long read = 0, late = 0, invalid = 0, unused = 0, unreached = 0;
  std::string first_error, unused_reason;
};

class BagReader {
 public:
  // Opens the bag and reads its camera_info and /tf_static up front. Throws BagError,
  // naming the file, when it cannot be read, lacks a kRequire sensor topic or any
  // odometry (odom topic as nav_msgs/Odometry, else pose topic as
  // geometry_msgs/PoseStamped) — both with the bag's topics and types listed — or has a
  // used topic of the wrong type. Topics and counts come from the bag's index (rosbag); a
  // bag without one (recording cut short) or with a damaged one is scanned for them. The
  // messages are always read by a scan of the records that checks every length (rosbag
  // trusts its index and can crash on a corrupt one), in file order — the receive order
  // of a recorded bag — with memory bounded by one chunk and the reorder window.
  explicit BagReader(const std::string& path, BagReaderOptions options = {});
  ~BagReader();
  BagReader(BagReader&&) noexcept;
  BagReader& operator=(BagReader&&) noexcept;

  // The next odometry, LiDAR, depth or color message in header-stamp order; none at the
  // end. At damage (a truncated or corrupt bag), the messages before it come out first,
  // then one BagError naming the file; later calls give none.
  std::optional<SensorMessage> next();
  // As next(), with the bag topic the message came from (a pose made from /tf: the tf
  // topic; a compressed image: its /compressed or /compressedDepth topic).
  std::optional<BagMessage> nextMessage();

  const std::string& path() const;
  const std::vector<TopicInfo>& topics() const;
  const SensorRig& rig() const;
  const RigSources& rigSources() const;  // which parts of rig() the bag provided
  const FrameIds& frames() const;        // as resolved: option, else from the bag's messages
  bool hasLidar() const;                 // streamed (present and not ignored)
  bool hasDepth() const;                 // of any camera
  bool hasColor() const;
  bool hasDepth(std::size_t camera) const;
  bool hasColor(std::size_t camera) const;
  // The odom, pose or tf topic the body pose comes from ("" with PoseSource::kStatic).
  const std::string& odometryTopic() const;
  PoseSource poseSource() const;  // as resolved (never kAuto)
  const std::string& lidarTopic() const;
  StreamRole roleOf(const std::string& topic) const;  // kNone: not streamed
  // Every topic of the bag; complete once next() has returned none (or thrown).
  const std::map<std::string, TopicCounts>& counts() const;
  // Oddities that did not stop reading (an unusable camera_info or transform, …).
  const std::vector<std::string>& warnings() const;
  bool indexed() const;        // false: the bag's index was missing or unreadable
  std::string damage() const;  // what the scan of an unindexed bag found wrong, "" if none
  double progress() const;     // fraction of the bag's time span delivered, 0…1

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One line per topic: name, type, message count (for error messages and `lvdot info`).
std::string describeTopics(const std::vector<TopicInfo>& topics);

}  // namespace lvdot::ros1
