// `lvdot sim`: a simulated scenario written as a ROS1 bag (the sensors on the default
// topics, camera_info, odometry, tf_static), with its truth, its 2D person boxes, and the
// 3D boxes a learned detector would give (det3d.jsonl; det3d_clean.jsonl without noise).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>

#include "commands.hpp"
#include "lvdot/io/config_yaml.hpp"
#include "lvdot/io/det2d_jsonl.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/io/truth_json.hpp"
#include "lvdot/sim/box_detector.hpp"
#include "lvdot/sim/simulator.hpp"
#include "lvdot_ros/bag_writer.hpp"
#include "sensor_rates.hpp"

namespace lvdot::cli {

namespace {

struct SimCommandOptions {
  std::string scenario = "office";
  std::uint64_t seed = 1;
  double duration = 20.0;
  std::string out = "lvdot-sim";
  std::string config;
  SensorRates rates;
  bool compressed = false;       // images as image_transport's compressed topics
  double world_z_offset = 0.0;   // m, the odometry's world origin above the floor
  double lidar_pitch_deg = 0.0;  // the LiDAR's mount pitched (positive: forward beams down)
  std::string format = "bag";    // bag (ROS1), mcap (ROS 2 CDR in MCAP) or db3 (rosbag2 folder)
};

// Where the scene goes: scene.bag, scene.mcap, or the rosbag2 folder scene/ (its
// metadata.yaml written once the file is).
std::string scenePath(const SimCommandOptions& o) {
  if (o.format == "mcap") return o.out + "/scene.mcap";
  if (o.format == "db3") {
    std::filesystem::create_directories(o.out + "/scene");
    return o.out + "/scene/scene_0.db3";
  }
  return o.out + "/scene.bag";
}

void writeLines(const std::string& path, const std::vector<DetectionFrame>& frames) {
  std::ofstream out(path);
  for (const DetectionFrame& f : frames) out << toDet3dLine(f) << "\n";
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

// det3d.jsonl from the simulated learned detector, det3d_clean.jsonl from the truth alone:
// the same tracker on both shows what the detector's noise costs it.
void writeBoxes(const std::string& dir, const sim::Simulator& simulator, std::uint64_t seed) {
  sim::BoxDetector detector(sim::BoxDetectorOptions{}, seed);
  std::vector<DetectionFrame> noisy, clean;
  const auto& truth = simulator.truth();
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const double t = simulator.timeOf(sim::Simulator::kLidar, static_cast<std::int64_t>(k));
    const Pose body = simulator.world().robotPose(t);
    noisy.push_back(detector.detect(truth[k], body.translation()));
    clean.push_back(sim::truthBoxes(truth[k]));
  }
  writeLines(dir + "/det3d.jsonl", noisy);
  writeLines(dir + "/det3d_clean.jsonl", clean);
}

int runSim(const SimCommandOptions& o) {
  const Config config = o.config.empty() ? Config{} : loadConfig(o.config);
  sim::SimOptions options;  // as `lvdot demo` in the camera and fused modes
  options.duration = o.duration;
  applyRates(o.rates, options);
  options.lidar.fov = config.rig.lidar_fov;  // the simulated LiDAR is the configured one
  options.odometry.world_z_offset = o.world_z_offset;
  SensorRig rig = config.rig.toRig();
  // About the LiDAR's own y axis: the bag's tf_static reports the pitched mount.
  if (o.lidar_pitch_deg != 0.0)
    rig.body_from_lidar.rotate(
        Eigen::AngleAxisd(o.lidar_pitch_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()));
  sim::Simulator simulator(o.scenario, o.seed, rig, options);
  std::filesystem::create_directories(o.out);
  const std::string det2d_path = o.out + "/det2d.jsonl";
  std::ofstream det2d(det2d_path);
  if (!det2d) throw std::runtime_error(det2d_path + ": cannot open for writing");
  ros1::ImageTransport transport;
  if (o.compressed)
    transport = {ros1::DepthTransport::kCompressedDepth, ros1::ColorTransport::kJpeg};
  const std::string scene = scenePath(o);
  const auto summary = ros1::writeSimulationBag(
      scene, simulator, config.topics, {},
      [&](const Detections2D& d) { det2d << toDet2dLine(d) << "\n"; }, config.rig.cameraTopics(),
      transport);
  det2d.close();
  if (!det2d) throw std::runtime_error(det2d_path + ": write failed");
  if (o.format == "db3") ros1::writeRosbag2Metadata(o.out + "/scene", {"scene_0.db3"});
  writeTruth(o.out + "/truth.json", simulator.truth(), simulator.meta());
  writeBoxes(o.out, simulator, o.seed);
  std::cout << "lvdot sim: scenario " << o.scenario << ", seed " << o.seed << ", " << o.duration
            << " s: " << summary.scans << " LiDAR scans, " << summary.depth_frames
            << " depth frames, " << summary.odometry << " odometry, " << summary.detections
            << " frames of 2D boxes\nwrote " << o.out << "/{"
            << std::filesystem::path(scene).lexically_relative(o.out).string()
            << (o.format == "db3" ? ", scene/metadata.yaml" : "")
            << ", truth.json, det2d.jsonl, det3d.jsonl, det3d_clean.jsonl}\n";
  return 0;
}

}  // namespace

Command addSimCommand(CLI::App& app) {
  auto o = std::make_shared<SimCommandOptions>();
  app.add_option("--scenario", o->scenario, "office, corridor, crowd, moving_robot or groups")
      ->capture_default_str();
  app.add_option("--seed", o->seed, "seed of the simulated world and sensors")
      ->capture_default_str();
  app.add_option("--duration", o->duration, "seconds to simulate")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 3600.0));
  app.add_option("--out", o->out, "output folder")->capture_default_str();
  addRateOptions(app, o->rates);
  app.add_flag("--compressed", o->compressed,
               "write depth as <depth topic>/compressedDepth (16-bit PNG, lossless after the mm "
               "rounding) and color as <color topic>/compressed (JPEG), as image_transport "
               "records them, instead of raw sensor_msgs/Image");
  app.add_option("--world-z-offset", o->world_z_offset,
                 "m, the odometry's world origin this far above the floor (poses and truth in "
                 "that world; FAST-LIO's camera_init sits at the LiDAR)")
      ->capture_default_str()
      ->check(CLI::Range(-10.0, 10.0));
  app.add_option("--lidar-pitch-deg", o->lidar_pitch_deg,
                 "the LiDAR's mount pitched about its y axis (positive: forward beams down); the "
                 "camera stays level")
      ->capture_default_str()
      ->check(CLI::Range(-45.0, 45.0));
  app.add_option("--format", o->format,
                 "bag: a ROS1 bag (scene.bag); mcap: ROS 2 messages (CDR) in MCAP (scene.mcap); "
                 "db3: a rosbag2 folder (scene/ with scene_0.db3 and metadata.yaml)")
      ->capture_default_str()
      ->check(CLI::IsMember({"bag", "mcap", "db3"}));
  app.add_option("--config", o->config, "YAML configuration (topics, rig) read over the defaults");
  return [o] { return runSim(*o); };
}

}  // namespace lvdot::cli
