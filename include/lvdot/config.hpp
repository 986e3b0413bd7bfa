#pragma once
// Every parameter of lvdot in one struct, grouped by stage; each stage's defaults live
// next to the stage. io/config_yaml.hpp reads and writes it as YAML. What each key means,
// its range and its YAML name are described once, in src/io/config_fields.hpp: the dump
// (`lvdot config --dump`) and docs/config.md's table (`lvdot config --keys`) are made
// from there; comments in the headers say why a default is what it is.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "lvdot/color/yolo_config.hpp"
#include "lvdot/core/floor.hpp"
#include "lvdot/core/lidar_fov.hpp"
#include "lvdot/core/rig.hpp"
#include "lvdot/depth/depth_dbscan_detector.hpp"
#include "lvdot/depth/ensemble.hpp"
#include "lvdot/depth/udepth_config.hpp"
#include "lvdot/detection/structure.hpp"
#include "lvdot/detection/whole_box.hpp"
#include "lvdot/fusion/fusion.hpp"
#include "lvdot/lidar/lidar_detector.hpp"
#include "lvdot/tracking/path_prediction.hpp"
#include "lvdot/tracking/tracker.hpp"

namespace lvdot {

// Topic names of docs/formats.md §1 (the cameras' are in their CameraConfig).
struct TopicsConfig {
  std::string lidar = "/livox/lidar";
  std::string odom = "/odom";
  std::string pose = "/pose";
  std::string tf = "/tf";  // tf2_msgs/TFMessage: the body pose when there is no odometry
};

// One RGB-D camera's topics (a RealSense driver's defaults).
struct CameraTopics {
  std::string depth = "/camera/depth/image_rect_raw";
  std::string depth_info = "/camera/depth/camera_info";
  std::string color = "/camera/color/image_raw";
  std::string color_info = "/camera/color/camera_info";
};

// One RGB-D camera: its topics, and the mounts and intrinsics used when the bag has no
// tf_static / camera_info. Matrices are row-major 4×4 poses of the sensor's optical frame
// in the body frame (p_body = T · p_sensor).
struct CameraConfig {
  std::string name = "front";  // for messages and debug pictures; unique
  CameraTopics topics;
  Eigen::Matrix4d body_from_depth = Eigen::Matrix4d::Identity();
  std::array<double, 4> depth_intrinsics{337.2, 432.9, 320.0, 240.0};  // fx, fy, cx, cy
  std::array<int, 2> depth_size{640, 480};                             // width, height
  Eigen::Matrix4d body_from_color = Eigen::Matrix4d::Identity();
  std::array<double, 4> color_intrinsics{615.0, 615.0, 320.0, 240.0};
  std::array<int, 2> color_size{640, 480};

  CameraConfig();  // a D435i 10 cm ahead of the body origin, looking forward
  CameraRig toRig() const;
};

// Where the sensors sit. Matrices as in CameraConfig.
struct RigConfig {
  Eigen::Matrix4d body_from_lidar = Eigen::Matrix4d::Identity();
  // The LiDAR's elevation band: the one description of where its beams are, for the
  // detector, the fusion's coverage, the density scaling and the simulator.
  LidarFov lidar_fov;
  // The cameras, the primary first (see SensorRig::cameras); an empty list: no camera.
  std::vector<CameraConfig> cameras{CameraConfig{}};
  // World z of the floor (pipeline.floor fixed; with auto, the height used until the first
  // fit). The odometry's world must be gravity-aligned; its origin need not be on the floor
  // (FAST-LIO's camera_init is at the LiDAR: floor_z = -(LiDAR's height above the floor)).
  double floor_z = 0.0;  // m

  RigConfig();  // a Mid-360 10 cm above the body origin and one forward D435i
  SensorRig toRig() const;
  // Takes mounts and intrinsics from `rig` (e.g. read from a bag), keeping names and
  // topics; `rig` must have as many cameras.
  void update(const SensorRig& rig);
  std::vector<CameraTopics> cameraTopics() const;
};

struct PipelineConfig {
  std::string world_frame = "map";  // when the poses name none (static, simulator)
  // Where the body pose comes from: "odometry" (topics.odom, else topics.pose), "tf" (the
  // chain tf_world_frame -> body_frame on topics.tf), "static" (static_pose at every stamp:
  // a sensor that does not move), or "auto": odometry, else tf, else an error.
  std::string pose_source = "auto";
  Eigen::Matrix4d static_pose = Eigen::Matrix4d::Identity();  // body in the world, "static"
  std::string body_frame = "base_link";                       // the tf frame of the body ("tf")
  std::string tf_world_frame;  // "" = the root of the tf tree above body_frame
  double max_pose_gap = 0.1;   // s, a sensor message with no body pose this close is skipped
  // Multi-rate fusion is by stamp (the Synchronizer): a frame goes out once every stream
  // it needs has passed its stamp. A stream that lags waits the frame at most max_wait of
  // input time (odometry max_pose_wait: its pose is needed, while a frame without a camera
  // message is still a frame); a stream quiet for silent_after is not waited for at all
  // until it speaks again (a dead camera costs no latency).
  double max_wait = 0.1;       // s
  double max_pose_wait = 0.3;  // s, LiDAR-inertial odometry lags its scan by ~0.05-0.2 s
  double silent_after = 1.0;   // s
  // A stamp this far from the input's clock is wrong (or, when every stream's jumps
  // together, a new clock: a restarted or looped recording).
  double max_stamp_jump = 10.0;  // s
  double max_visual_gap = 0.05;  // s, a depth frame this close to a LiDAR scan is fused with it
  // 2D boxes this far from the tick's stamp are stale and ignored (the reference keeps the
  // last YOLO result forever). About 1.5 frames of a 15 Hz detector.
  double boxes_lifetime = 0.1;  // s
  // Height bands are measured from the floor: "fixed" at rig.floor_z, or "auto": fitted
  // per scan to the lowest flat returns near the robot (core/floor.hpp, section floor).
  std::string floor = "fixed";
  // Threads of a fusion tick's detectors (LiDAR, depth, color side by side; the output is
  // the same with any count): 1 runs them one after the other on the caller's thread, 0 as
  // many as there are detectors and cores. Bag reading has its own thread either way.
  int threads = 0;
};

struct Config {
  TopicsConfig topics;
  RigConfig rig;
  PipelineConfig pipeline;
  FloorConfig floor;
  // Height band, structure and split settings of the three detectors, one block: the
  // pipeline gives it to each (withStructure), over the same fields of lidar, depth and
  // udepth, which the configuration file no longer has.
  StructureConfig structure;
  LidarDetectorConfig lidar;
  WholeBoxConfig whole_box;
  DepthDetectorConfig depth;
  UDepthConfig udepth;
  EnsembleConfig ensemble;
  YoloConfig color;
  FusionConfig fusion;
  TrackerConfig tracker;
  AssociationConfig association;
  KalmanConfig kalman;
  DynamicConfig dynamic;
  PredictionConfig prediction;
};

}  // namespace lvdot
