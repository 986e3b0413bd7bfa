#pragma once
// The data that flows between stages: sensor frames in, detections, tracked obstacles out.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "lvdot/core/box.hpp"
#include "lvdot/core/cloud.hpp"

namespace lvdot {

// One LiDAR sweep, points in the LiDAR's own frame.
struct LidarScan {
  double stamp = 0.0;
  Cloud points;
  // Each point's capture time (s, on the stamp's clock), parallel to `points`; empty when
  // the driver gave none. A sweep takes ~0.1 s: deskewing moves each point with the body
  // pose at its own time.
  std::vector<double> times;
};

// One depth image along the optical axis, 0 where there is no return: CV_32FC1 metres, or
// CV_16UC1 units of `metres_per_unit` metres (a 16UC1 image as it came, see
// lvdot/core/depth_pixels.hpp: a pixel's metres are static_cast<float>(units) * scale).
struct DepthFrame {
  double stamp = 0.0;
  cv::Mat depth;
  int camera = 0;                // index of the camera in the rig's camera list
  float metres_per_unit = 0.0f;  // CV_16UC1's scale; 0 (unused) for CV_32FC1
};

// One color image: CV_8UC3 in BGR order (OpenCV's), full resolution of the color camera.
struct ColorImage {
  double stamp = 0.0;
  cv::Mat image;
  int camera = 0;  // index of the camera in the rig's camera list
};

// A 2D detection in the color image.
struct Detection2D {
  Box2 box;
  double score = 0.0;
  std::string label = "person";
};

// One color frame's 2D detections (from YOLO, a det2d.jsonl replay or the simulator).
struct Detections2D {
  double stamp = 0.0;
  std::vector<Detection2D> boxes;
  int camera = 0;  // index of the camera in the rig's camera list
};

// Which sensors contributed to a 3D detection (bit mask).
enum SourceBits : std::uint8_t { kFromLidar = 1, kFromDepth = 2, kFromColor = 4 };

// A 3D detection in the world frame, before tracking.
struct Detection {
  Box3 box;      // whole-object estimate
  Box3 visible;  // tight box around the observed points
  Cloud points;  // the cluster's points, world frame
  std::uint8_t sources = 0;
  bool person = false;  // confirmed by a 2D person box
  double score = 1.0;
  std::string cls;  // another detector's class (det3d.jsonl); "" for lvdot's own clusters
};

struct DetectionFrame {
  double stamp = 0.0;
  std::vector<Detection> detections;
  // Where the scene was seen from (world); NaN when unknown (det3d boxes without --bag),
  // which turns off what needs the sensor's position (in-view coasting, range noise).
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::string frame_id = "map";  // the boxes' frame (the world frame once detected)
};

// A point of an obstacle's predicted path (docs/formats.md §4).
struct PathPoint {
  double t = 0.0;                                    // s after the frame's stamp
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // world frame
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();     // bird's-eye (x, y) covariance, m²
};

// A tracked obstacle as reported to users (docs/formats.md §4).
struct Obstacle {
  int id = 0;
  Box3 box;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  bool dynamic = false;
  bool person = false;
  int age = 0;  // frames since the track was born
  // Covariance of (position, velocity, acceleration) along one axis, from the track's
  // filter (the axes share it): what the predicted path's uncertainty grows from.
  Eigen::Matrix3d motion_cov = Eigen::Matrix3d::Zero();
  // The velocity its predicted path starts with (the slope of the track's recent positions);
  // NaN: `velocity`.
  Eigen::Vector3d path_velocity =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::vector<PathPoint> prediction;  // where it will be; empty when prediction is off
};

struct ObstacleFrame {
  double stamp = 0.0;
  std::string frame_id = "map";
  std::vector<Obstacle> obstacles;
};

// Ground truth (docs/formats.md §5): whole-object boxes of the dynamic obstacles.
struct TruthObject {
  int id = 0;
  std::string cls = "person";
  Box3 box;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  bool observable = true;
};

struct TruthFrame {
  double stamp = 0.0;
  std::vector<TruthObject> objects;
};

}  // namespace lvdot
