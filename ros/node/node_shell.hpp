#pragma once
// The node shell: roscpp subscribers and publishers around a NodeCore, single-threaded
// (callbacks run one at a time from the global queue, so nothing is locked).
#include <ros/ros.h>

#include <string>

#include "latency.hpp"
#include "lvdot/core/timing.hpp"
#include "markers.hpp"
#include "node_core.hpp"
#include "node_msgs.hpp"

namespace lvdot::ros1 {

class LvdotNode {
 public:
  // Subscribes to the configuration's topics (those the mode uses), advertises
  // /lvdot/obstacles, /lvdot/markers, /lvdot/debug_markers, /diagnostics (the latency,
  // once a second of stamps) and the service /lvdot/get_dynamic_obstacles.
  LvdotNode(ros::NodeHandle& nh, NodeOptions options);

  // End of input: processes what is still held and publishes it.
  void finish();
  // ROS_INFO: messages, frames, the node's added latency and the pipeline's stage timings.
  void logSummary() const;

 private:
  void onCloud(const boost::shared_ptr<const msg::PointCloud2>& m);
  // Camera messages carry the index of their camera in the configuration's list.
  void onDepth(const boost::shared_ptr<const msg::Image>& m, int camera);
  void onColor(const boost::shared_ptr<const msg::Image>& m, int camera);
  void onDepthInfo(const boost::shared_ptr<const msg::CameraInfo>& m, int camera);
  void onColorInfo(const boost::shared_ptr<const msg::CameraInfo>& m, int camera);
  void onInfo(Sensor sensor, const msg::CameraInfo& m, const std::string& topic, int camera);
  const CameraTopics& topicsOf(int camera) const;
  void onOdom(const boost::shared_ptr<const msg::Odometry>& m);
  void onPose(const boost::shared_ptr<const msg::PoseStamped>& m);
  void onStatic(const boost::shared_ptr<const msg::TFMessage>& m);
  bool onQuery(msg::GetDynamicObstaclesRequest& req, msg::GetDynamicObstaclesResponse& res);

  template <typename M, typename F>
  void subscribe(ros::NodeHandle& nh, const std::string& topic, std::uint32_t queue, F&& callback);
  // Converts (may throw ConversionError), pushes, publishes and times one message.
  template <typename Convert>
  void handle(const char* topic, Convert&& convert);
  void publish(const std::vector<ObstacleFrame>& frames);
  // The odometry's frame once seen, else the configured one.
  const std::string& worldFrame() const {
    return world_frame_.empty() ? options_.config.pipeline.world_frame : world_frame_;
  }

  NodeOptions options_;
  NodeCore core_;
  ObstacleMarkers markers_;
  std::vector<ros::Subscriber> subs_;
  ros::Publisher obstacles_pub_, markers_pub_, debug_pub_, diagnostics_pub_;
  ros::ServiceServer query_srv_;
  ObstacleFrame latest_;
  double last_debug_stamp_ = -1.0;
  long messages_ = 0, invalid_ = 0, frames_out_ = 0;
  bool notes_logged_ = false, odom_seen_ = false;
  std::string world_frame_;  // of the first odometry or pose message
  StageTimings latency_;     // "callback" (whole) and "added" (callback minus pipeline), ms
  LatencyMonitor age_;       // stamp to publication
  double last_diagnostics_ = -1e300;
};

}  // namespace lvdot::ros1
