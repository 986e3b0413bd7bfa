#include "node_shell.hpp"

#include <chrono>

#include "lvdot/io/run_report.hpp"
#include "lvdot_ros/camera_info.hpp"
#include "lvdot_ros/image.hpp"
#include "lvdot_ros/odometry.hpp"
#include "lvdot_ros/pointcloud.hpp"
#include "obstacle_msg.hpp"
#include "service_query.hpp"

namespace lvdot::ros1 {

namespace {

// Deep enough that a 2-core machine busy with a LiDAR scan does not drop camera frames
// (rosbag play publishes at the bag's rate whatever the node does).
constexpr std::uint32_t kImageQueue = 50, kCloudQueue = 20, kOdomQueue = 1000, kInfoQueue = 50;
// A planner wants the obstacles within a tenth of a second of their measurement.
constexpr double kLatencyTarget = 0.1;  // s, stamp to publication (the diagnostics' OK)

}  // namespace

LvdotNode::LvdotNode(ros::NodeHandle& nh, NodeOptions options)
    : options_(options), core_(std::move(options)) {
  const TopicsConfig& t = options_.config.topics;
  const Mode mode = options_.mode;
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  if (mode != Mode::kCamera)
    subs_.push_back(nh.subscribe(t.lidar, kCloudQueue, &LvdotNode::onCloud, this, hints));
  const auto& cameras = options_.config.rig.cameras;
  for (int i = 0; mode != Mode::kLidar && i < static_cast<int>(cameras.size()); ++i) {
    const CameraTopics& c = cameras[static_cast<std::size_t>(i)].topics;
    subscribe<msg::Image>(nh, c.depth, kImageQueue, [this, i](const auto& m) { onDepth(m, i); });
    subscribe<msg::CameraInfo>(nh, c.depth_info, kInfoQueue,
                               [this, i](const auto& m) { onDepthInfo(m, i); });
    subscribe<msg::CameraInfo>(nh, c.color_info, kInfoQueue,
                               [this, i](const auto& m) { onColorInfo(m, i); });
    if (options_.det2d.empty())  // replayed boxes replace the color detector
      subscribe<msg::Image>(nh, c.color, kImageQueue, [this, i](const auto& m) { onColor(m, i); });
  }
  const bool moving = options_.config.pipeline.pose_source != "static";
  if (moving) {
    subs_.push_back(nh.subscribe(t.odom, kOdomQueue, &LvdotNode::onOdom, this, hints));
    subs_.push_back(nh.subscribe(t.pose, kOdomQueue, &LvdotNode::onPose, this, hints));
  }
  subs_.push_back(nh.subscribe("/tf_static", 10, &LvdotNode::onStatic, this, hints));
  obstacles_pub_ = nh.advertise<msg::ObstacleArray>("/lvdot/obstacles", 100);
  markers_pub_ = nh.advertise<msg::MarkerArray>("/lvdot/markers", 10);
  debug_pub_ = nh.advertise<msg::MarkerArray>("/lvdot/debug_markers", 10);
  diagnostics_pub_ = nh.advertise<msg::DiagnosticArray>("/diagnostics", 10);
  query_srv_ = nh.advertiseService("/lvdot/get_dynamic_obstacles", &LvdotNode::onQuery, this);
  ROS_INFO("lvdot_node: mode %s, lidar %s, %zu camera(s), odom %s%s%s", toString(mode).c_str(),
           t.lidar.c_str(), cameras.size(), moving ? t.odom.c_str() : "none (static)",
           options_.det2d.empty() ? "" : ", 2D boxes from ", options_.det2d.c_str());
}

template <typename M, typename F>
void LvdotNode::subscribe(ros::NodeHandle& nh, const std::string& topic, std::uint32_t queue,
                          F&& callback) {
  const boost::function<void(const boost::shared_ptr<const M>&)> f = std::forward<F>(callback);
  subs_.push_back(
      nh.subscribe<M>(topic, queue, f, ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
}

template <typename Convert>
void LvdotNode::handle(const char* topic, Convert&& convert) {
  const auto t0 = std::chrono::steady_clock::now();
  const double pipeline_before = core_.pipelineMs();
  ++messages_;
  try {
    publish(core_.push(convert()));
  } catch (const std::exception& e) {  // a bad message is skipped, not fatal
    ++invalid_;
    ROS_WARN_THROTTLE(5.0, "lvdot_node: skipped a message on %s: %s", topic, e.what());
  }
  for (const std::string& note : core_.takeSyncNotes()) ROS_WARN("lvdot_node: %s", note.c_str());
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const double added = ms - (core_.pipelineMs() - pipeline_before);
  latency_.add("callback", ms);
  latency_.add("added", added);
  latency_.add(std::string("added ") + topic, added);
}

void LvdotNode::onCloud(const boost::shared_ptr<const msg::PointCloud2>& m) {
  core_.setFrame(Sensor::kLidar, toStd(m->header.frame_id));
  handle("lidar", [&] { return SensorMessage(toLidarScan(*m, options_.config.topics.lidar)); });
}

const CameraTopics& LvdotNode::topicsOf(int camera) const {
  return options_.config.rig.cameras[static_cast<std::size_t>(camera)].topics;
}

void LvdotNode::onDepth(const boost::shared_ptr<const msg::Image>& m, int camera) {
  core_.setFrame(Sensor::kDepth, toStd(m->header.frame_id), camera);
  handle("depth", [&] {
    DepthFrame frame = toDepthFrame(*m, topicsOf(camera).depth);
    frame.camera = camera;
    return SensorMessage(std::move(frame));
  });
}

void LvdotNode::onColor(const boost::shared_ptr<const msg::Image>& m, int camera) {
  core_.setFrame(Sensor::kColor, toStd(m->header.frame_id), camera);
  handle("color", [&] {
    ColorImage image = toColorImage(*m, topicsOf(camera).color);
    image.camera = camera;
    return SensorMessage(std::move(image));
  });
}

void LvdotNode::onInfo(Sensor sensor, const msg::CameraInfo& m, const std::string& topic,
                       int camera) {
  if (core_.started()) return;  // the rig is fixed once the pipeline runs
  try {
    core_.setFrame(sensor, toStd(m.header.frame_id), camera);
    core_.setCamera(sensor, toCamera(m, topic), camera);
  } catch (const ConversionError& e) {
    ROS_WARN_ONCE("lvdot_node: %s; using the configured intrinsics", e.what());
  }
}

void LvdotNode::onDepthInfo(const boost::shared_ptr<const msg::CameraInfo>& m, int camera) {
  onInfo(Sensor::kDepth, *m, topicsOf(camera).depth_info, camera);
}

void LvdotNode::onColorInfo(const boost::shared_ptr<const msg::CameraInfo>& m, int camera) {
  onInfo(Sensor::kColor, *m, topicsOf(camera).color_info, camera);
}

void LvdotNode::onOdom(const boost::shared_ptr<const msg::Odometry>& m) {
  odom_seen_ = true;
  if (world_frame_.empty()) world_frame_ = stripSlash(toStd(m->header.frame_id));
  core_.setBodyFrame(toStd(m->child_frame_id));
  handle("odom", [&] { return SensorMessage(toOdometry(*m, options_.config.topics.odom)); });
}

// The pose topic is the alternative to odometry (as for a bag): unused once odometry came.
void LvdotNode::onPose(const boost::shared_ptr<const msg::PoseStamped>& m) {
  if (odom_seen_) return;
  if (world_frame_.empty()) world_frame_ = stripSlash(toStd(m->header.frame_id));
  handle("pose", [&] { return SensorMessage(toOdometry(*m, options_.config.topics.pose)); });
}

void LvdotNode::onStatic(const boost::shared_ptr<const msg::TFMessage>& m) {
  if (core_.started()) {
    ROS_WARN_ONCE("lvdot_node: /tf_static after the first processed message is ignored");
    return;
  }
  try {
    core_.addStatic(*m);
  } catch (const ConversionError& e) {
    ROS_WARN("lvdot_node: %s", e.what());
  }
}

bool LvdotNode::onQuery(msg::GetDynamicObstaclesRequest& req,
                        msg::GetDynamicObstaclesResponse& res) {
  const Eigen::Vector3d at(req.position.x, req.position.y, req.position.z);
  for (const Obstacle& o : dynamicWithin(latest_, at, req.range))
    res.obstacles.push_back(toObstacleMsg(o));
  return true;
}

void LvdotNode::publish(const std::vector<ObstacleFrame>& frames) {
  if (core_.started() && !notes_logged_) {
    notes_logged_ = true;
    for (const std::string& n : core_.notes()) ROS_INFO("lvdot_node: %s", n.c_str());
    if (!options_.det2d.empty())
      ROS_INFO("lvdot_node: %ld frames of 2D boxes from %s", core_.det2dFrames(),
               options_.det2d.c_str());
  }
  for (ObstacleFrame f : frames) {
    if (!world_frame_.empty()) f.frame_id = world_frame_;  // the world the poses are in
    obstacles_pub_.publish(toObstacleArray(f));
    if (markers_pub_.getNumSubscribers() > 0) markers_pub_.publish(markers_.update(f));
    latest_ = f;
    ++frames_out_;
    age_.add(ros::Time::now().toSec() - f.stamp);
    if (f.stamp - last_diagnostics_ >= 1.0) {
      last_diagnostics_ = f.stamp;
      diagnostics_pub_.publish(
          age_.diagnostics(f.stamp, kLatencyTarget, frames_out_, core_.late()));
      const TimingSummary r = age_.recent();
      ROS_INFO_THROTTLE(
          10.0, "lvdot_node: stamp to publication, last %zu frames: median %.1f ms, p95 %.1f ms",
          r.count, r.median_ms, r.p95_ms);
    }
  }
  const Pipeline* p = core_.pipeline();
  if (p && p->last().stamp != last_debug_stamp_ && debug_pub_.getNumSubscribers() > 0) {
    last_debug_stamp_ = p->last().stamp;
    debug_pub_.publish(detectionMarkers(p->last().detections, p->last().stamp, worldFrame()));
  }
}

void LvdotNode::finish() {
  try {
    publish(core_.flush());
  } catch (const std::exception& e) {
    ROS_ERROR("lvdot_node: at the end of input: %s", e.what());
  }
}

void LvdotNode::logSummary() const {
  const TimingSummary added = latency_.summary("added");
  const TimingSummary whole = latency_.summary("callback");
  ROS_INFO(
      "lvdot_node: %ld messages (%ld skipped as invalid, %ld for their stamps), %ld frames out",
      messages_, invalid_, core_.late(), frames_out_);
  const TimingSummary age = age_.whole();
  ROS_INFO(
      "lvdot_node: stamp to publication (ROS clock minus stamp), %zu frames: median %.3f ms, "
      "p95 %.3f ms",
      age.count, age.median_ms, age.p95_ms);
  ROS_INFO(
      "lvdot_node: added latency per message (callback minus pipeline): median %.3f ms, "
      "mean %.3f ms, p95 %.3f ms; whole callback median %.3f ms, p95 %.3f ms",
      added.median_ms, added.mean_ms, added.p95_ms, whole.median_ms, whole.p95_ms);
  for (const char* topic : {"lidar", "depth", "color", "odom", "pose"}) {
    const TimingSummary t = latency_.summary(std::string("added ") + topic);
    if (t.count > 0)
      ROS_INFO("lvdot_node: added latency on %s: %zu messages, median %.3f ms, p95 %.3f ms", topic,
               t.count, t.median_ms, t.p95_ms);
  }
  if (const Pipeline* p = core_.pipeline())
    ROS_INFO("lvdot_node: pipeline per-stage timing\n%s", formatTimingTable(p->timings()).c_str());
}

}  // namespace lvdot::ros1
