// lvdot_node: LV-DOT on live ROS1 topics. Private parameters: ~config (YAML file read over
// the defaults; "" for the defaults), ~mode (fused | lidar | camera), ~det2d (det2d.jsonl
// of an outside 2D detector, replayed in stamp order), ~start_wait (s of stamps to collect
// camera_info and /tf_static before starting), ~static (true: the sensors do not move, as
// pipeline.pose_source: static). On SIGINT/SIGTERM it processes what it still holds, publishes it
// and logs its timings.
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <atomic>
#include <csignal>
#include <fstream>

#include "lvdot/core/memory.hpp"
#include "lvdot/io/config_yaml.hpp"
#include "node_shell.hpp"

namespace {

std::atomic<bool> g_stop{false};

void onSignal(int) {
  g_stop = true;
}

lvdot::ros1::NodeOptions readOptions(ros::NodeHandle& pnh) {
  lvdot::ros1::NodeOptions o;
  std::string config, mode = "fused";
  pnh.param<std::string>("config", config, "");
  pnh.param<std::string>("mode", mode, mode);
  pnh.param<std::string>("det2d", o.det2d, "");
  pnh.param("start_wait", o.start_wait, o.start_wait);
  o.config = config.empty() ? lvdot::Config{} : lvdot::loadConfig(config);
  bool fixed = false;
  pnh.param("static", fixed, false);
  if (fixed) o.config.pipeline.pose_source = "static";
  o.mode = lvdot::parseMode(mode);
  if (!o.det2d.empty() && !std::ifstream(o.det2d))
    throw std::runtime_error("~det2d: cannot open " + o.det2d);
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  lvdot::keepFreedMemory();  // as the lvdot command: frames' buffers stay mapped
  ros::init(argc, argv, "lvdot_node", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  ros::NodeHandle nh, pnh("~");
  lvdot::ros1::NodeOptions options;
  try {
    options = readOptions(pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("lvdot_node: %s", e.what());
    return 2;
  }
  lvdot::ros1::LvdotNode node(nh, std::move(options));
  ros::CallbackQueue& queue = *ros::getGlobalCallbackQueue();
  while (ros::ok() && !g_stop) queue.callAvailable(ros::WallDuration(0.05));
  queue.callAvailable();  // what already arrived belongs to the input
  node.finish();
  node.logSummary();
  ros::WallDuration(0.5).sleep();  // let the publisher threads send the last frames
  ros::shutdown();
  return 0;
}
