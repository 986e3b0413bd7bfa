// lvdot_listen: writes each /lvdot/obstacles message as a tracks.jsonl line (docs/formats.md §4),
// for the integration test. Usage: lvdot_listen OUT.jsonl [IDLE_S [WAIT_S [LATENCY]]]: exits once
// IDLE_S (default 3) passed without a message after the first one, or WAIT_S (default 60)
// without any, or on SIGINT/SIGTERM; every line is flushed as it is written.
// It also calls /lvdot/get_dynamic_obstacles once, at the first frames with a dynamic
// obstacle after the 50th, and prints "query: N obstacles, ordered|UNORDERED". With
// use_sim_time under `rosbag play --clock` it prints the latency seen from outside the
// node: each frame's receipt on the ROS clock (the bag's) minus its stamp; LATENCY, if given,
// gets a line "stamp latency_ms" per frame (the node soak reads it).
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "lvdot/core/timing.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "node_msgs.hpp"
#include "obstacle_msg.hpp"

namespace {

std::atomic<bool> g_stop{false};

void onSignal(int) {
  g_stop = true;
}

// Asks for the dynamic obstacles within 50 m of `frame`'s first dynamic one; true once asked.
bool query(const lvdot::ObstacleFrame& frame) {
  namespace msg = lvdot::ros1::msg;
  const auto it = std::find_if(frame.obstacles.begin(), frame.obstacles.end(),
                               [](const lvdot::Obstacle& o) { return o.dynamic; });
  if (it == frame.obstacles.end()) return false;
  msg::GetDynamicObstaclesRequest req;
  msg::GetDynamicObstaclesResponse res;
  req.position.x = it->box.center.x();
  req.position.y = it->box.center.y();
  req.position.z = it->box.center.z();
  req.range = 50.0;
  if (!ros::service::call("/lvdot/get_dynamic_obstacles", req, res)) {
    std::cout << "lvdot_listen: query: FAILED" << std::endl;
    return true;
  }
  bool ordered = true;
  double previous = -1.0;
  for (const msg::Obstacle& o : res.obstacles) {
    const double d = std::hypot(o.center.x - req.position.x, o.center.y - req.position.y,
                                o.center.z - req.position.z);
    ordered = ordered && o.dynamic && d >= previous && d <= req.range;
    previous = d;
  }
  std::cout << "lvdot_listen: query: " << res.obstacles.size() << " obstacles, "
            << (ordered ? "ordered" : "UNORDERED") << std::endl;
  return !res.obstacles.empty();
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "lvdot_listen", ros::init_options::NoSigintHandler);
  if (argc < 2) {
    std::cerr << "usage: lvdot_listen OUT.jsonl [IDLE_S [WAIT_S [LATENCY]]]\n";
    return 2;
  }
  const double idle = argc > 2 ? std::stod(argv[2]) : 3.0;
  const double wait = argc > 3 ? std::stod(argv[3]) : 60.0;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  lvdot::TracksWriter tracks(argv[1]);
  std::ofstream per_frame;
  if (argc > 4) per_frame.open(argv[4]);
  per_frame.precision(15);
  long received = 0;
  bool queried = false;
  lvdot::StageTimings latency;
  ros::WallTime last = ros::WallTime::now();
  ros::NodeHandle nh;
  const auto on_array = [&](const boost::shared_ptr<const lvdot::ros1::msg::ObstacleArray>& m) {
    const ros::Time now = ros::Time::now();
    if (!now.isZero()) {
      const double ms = 1000.0 * (now - m->header.stamp).toSec();
      latency.add("receipt", ms);
      if (per_frame.is_open()) per_frame << m->header.stamp.toSec() << " " << ms << "\n";
    }
    const lvdot::ObstacleFrame frame = lvdot::ros1::fromObstacleArray(*m);
    tracks.write(frame);
    ++received;
    if (!queried && received >= 50) queried = query(frame);
    last = ros::WallTime::now();
  };
  ros::Subscriber sub = nh.subscribe<lvdot::ros1::msg::ObstacleArray>(
      "/lvdot/obstacles", 1000, on_array, ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::CallbackQueue& queue = *ros::getGlobalCallbackQueue();
  while (ros::ok() && !g_stop) {
    queue.callAvailable(ros::WallDuration(0.05));
    const double quiet = (ros::WallTime::now() - last).toSec();
    if (quiet > (received > 0 ? idle : wait)) break;
  }
  queue.callAvailable();
  std::cout << "lvdot_listen: " << received << " frames to " << argv[1] << "\n";
  const lvdot::TimingSummary age = latency.summary("receipt");
  if (age.count > 0)
    std::printf(
        "lvdot_listen: latency (receipt on the ROS clock minus stamp), %zu frames: "
        "median %.1f ms, p95 %.1f ms\n",
        age.count, age.median_ms, age.p95_ms);
  ros::shutdown();
  return 0;
}
