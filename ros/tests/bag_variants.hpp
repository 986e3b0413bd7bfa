#pragma once
// One simulated run written the ways real tools write bags: in stamp order (a recorder),
// topic by topic (dataset converters), and with the body pose on /tf instead of /odom.
// Each is read back through BagReader and Pipeline like `lvdot run` does.
#include <rosbag/bag.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot_ros/camera_info.hpp"
#include "lvdot_ros/image.hpp"
#include "lvdot_ros/livox_msg.hpp"
#include "lvdot_ros/odometry.hpp"
#include "lvdot_ros/pointcloud.hpp"
#include "lvdot_ros/tf_static.hpp"
#include "ros_fixtures.hpp"

namespace lvdot::ros1::testing {

struct SimulatedRun {
  std::vector<SensorMessage> messages;  // in the simulator's (stamp) order, no 2D boxes
  std::vector<TruthFrame> truth;
  SensorRig rig;
};

inline SimulatedRun simulate(sim::Simulator simulator) {
  SimulatedRun run;
  run.rig = simulator.rig();
  while (auto m = simulator.next())
    if (!std::holds_alternative<Detections2D>(*m)) run.messages.push_back(std::move(*m));
  run.truth = simulator.truth();
  return run;
}

// Stamp order, or grouped by stream (odometry, scans, depth, color) as kitti2bag does.
inline void writeBag(const std::string& path, const SimulatedRun& run, bool by_topic) {
  std::vector<const SensorMessage*> order;
  for (const SensorMessage& m : run.messages) order.push_back(&m);
  if (by_topic)
    std::stable_sort(
        order.begin(), order.end(),
        [](const SensorMessage* a, const SensorMessage* b) { return a->index() < b->index(); });
  BagWriter writer(path, run.rig);
  for (const SensorMessage* m : order) writer.write(*m);
  writer.close();
}

// map -> odom drifting 1 cm/s (on /tf at 5 Hz), odom -> base_link at the odometry's stamps:
// together the simulated body pose.
inline Pose mapFromOdom(double t) {
  return makePose(2.0 + 0.01 * t, -1.0, 0.0, 0.3);
}

template <typename M>
void put(rosbag::Bag& bag, const std::string& topic, double stamp, const M& message) {
  bag.write(topic, toRosTime(stamp), message);
}

inline msg::TransformStamped transform(const Pose& pose, double stamp, const std::string& parent,
                                       const std::string& child) {
  msg::TFMessage m = rigTransforms(SensorRig{pose, {}}, FrameIds{parent, parent, child, {}}, stamp);
  return m.transforms.front();
}

// How writeVariantBag stores the run.
struct Variant {
  bool tf = false;     // poses on /tf (map -> odom -> base_link), no odometry topic
  bool livox = false;  // the scans as livox_ros_driver2/CustomMsg, not PointCloud2
};

inline livox::CustomMsg2 toCustomMsg(const LidarScan& scan, const std::string& frame) {
  livox::CustomMsg2 m;
  m.header.stamp = toRosTime(scan.stamp);
  m.header.frame_id = toRos(frame);
  m.timebase = static_cast<std::uint64_t>(m.header.stamp.toNSec());
  m.point_num = static_cast<std::uint32_t>(scan.points.size());
  for (const Point& p : scan.points) {
    livox::CustomPoint q;
    q.x = p.x();
    q.y = p.y();
    q.z = p.z();
    m.points.push_back(q);
  }
  return m;
}

// The run written with rosbag directly, sensors as BagWriter writes them.
inline void writeVariantBag(const std::string& path, const SimulatedRun& run, Variant v) {
  const FrameIds frames;
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  const double t0 = stampOf(run.messages.front());
  put(bag, "/tf_static", t0, rigTransforms(run.rig, frames, t0));
  double next_map = t0;
  for (const SensorMessage& m : run.messages) {
    const double t = stampOf(m);
    if (const auto* odom = std::get_if<OdometryMsg>(&m)) {
      if (!v.tf) {
        put(bag, "/odom", t, toOdometryMessage(*odom, frames.world, frames.body));
        continue;
      }
      msg::TFMessage tf;
      if (t >= next_map) {
        tf.transforms.push_back(transform(mapFromOdom(t), t, "map", "odom"));
        next_map = t + 0.2;
      }
      tf.transforms.push_back(
          transform(mapFromOdom(t).inverse() * odom->pose, t, "odom", frames.body));
      put(bag, "/tf", t, tf);
    } else if (const auto* scan = std::get_if<LidarScan>(&m)) {
      if (v.livox)
        put(bag, "/livox/lidar", t, toCustomMsg(*scan, frames.lidar));
      else
        put(bag, "/livox/lidar", t, toPointCloud2(*scan, frames.lidar));
    } else if (const auto* depth = std::get_if<DepthFrame>(&m)) {
      const CameraFrames f = frames.camera(0, "front");
      msg::Image image = toDepthImage(*depth, f.depth);
      image.header.stamp = toRosTime(t);
      put(bag, "/camera/depth/image_rect_raw", t, image);
      put(bag, "/camera/depth/camera_info", t, toCameraInfo(run.rig.cameras[0].depth, t, f.depth));
    }
  }
  bag.close();
}

inline void writeTfBag(const std::string& path, const SimulatedRun& run) {
  writeVariantBag(path, run, {true, false});
}

// `lvdot run`'s loop in brief: tracks.jsonl's text and the reader's counts.
struct TrackedBag {
  std::string tracks;
  std::vector<ObstacleFrame> frames;
  std::map<std::string, TopicCounts> counts;
  std::vector<TopicInfo> topics;
  long odometry = 0;
};

inline TrackedBag track(const std::string& bag, const std::string& tracks_path,
                        Mode mode = Mode::kFused, BagReaderOptions options = {}) {
  BagReader reader(bag, options);
  Config config;
  config.rig.update(reader.rig());
  Pipeline pipeline(config, mode);
  TrackedBag out;
  {
    TracksWriter writer(tracks_path);
    const auto take = [&](std::vector<ObstacleFrame> frames) {
      for (ObstacleFrame& f : frames) {
        writer.write(f);
        out.frames.push_back(std::move(f));
      }
    };
    while (auto m = reader.next()) {
      out.odometry += std::holds_alternative<OdometryMsg>(*m) ? 1 : 0;
      take(pipeline.process(*m));
    }
    take(pipeline.flush());
  }
  std::ifstream in(tracks_path);
  std::stringstream text;
  text << in.rdbuf();
  out.tracks = text.str();
  out.counts = reader.counts();
  out.topics = reader.topics();
  return out;
}

}  // namespace lvdot::ros1::testing
