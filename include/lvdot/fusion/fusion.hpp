#pragma once
// LiDAR-visual fusion, the paper's Algorithm 1 (§III-C), following its text where the
// pseudo-code slips: a visual box with any LiDAR match is fused with its matches into one
// box; an unmatched visual box inside the LiDAR's coverage is a false positive; each fused
// box is reprojected into the color images, and when several 2D person boxes fall in it
// the box is split into one per person; LiDAR boxes nobody matched are kept as they are.
#include <optional>
#include <string>
#include <vector>

#include "lvdot/core/camera.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot/core/types.hpp"
#include "lvdot/detection/whole_box.hpp"
#include "lvdot/fusion/lidar_coverage.hpp"

namespace lvdot {

// How a matched group of LiDAR and visual boxes becomes one box.
enum class FusedBox {
  kEnclosing,  // the minimal enclosing box of the group's whole boxes (the paper)
  kPoints,     // the whole box re-estimated from the group's pooled points
  kLidar,      // the LiDAR boxes' enclosing box: the visual boxes only confirm
};

// "enclosing", "points", "lidar"; nullopt for anything else.
std::optional<FusedBox> parseFusedBox(const std::string& name);
std::string toString(FusedBox box);

struct FusionConfig {
  double iou_threshold = 0.2;  // 3D IoU of whole boxes a visual and a LiDAR box must exceed
  // Keep visual boxes no LiDAR box confirms inside the LiDAR's coverage (the reference
  // code does). Measured on the simulated presets (README Results): dropping them is
  // better (fewer false positives, equal recall).
  bool keep_unconfirmed_visual = false;
  FusedBox fused_box = FusedBox::kPoints;
  // 2D person check (§III-D): the reprojected box and a person box overlap this much.
  double person_iou = 0.5;
  // Splitting: a 2D person box belongs to a 3D box when this fraction of it lies inside the
  // box's reprojection; two or more such boxes split it.
  double split_coverage = 0.7;
  double split_max_overlap = 0.3;  // column overlap (of the narrower) of people side by side
  int split_min_points = 8;        // a person's part keeps at least this many points
  // Where the LiDAR would see a box; its origin is FusionInput::viewpoint.
  LidarCoverage lidar_coverage;
};

// One color camera's newest 2D boxes, with its pose at their stamp.
struct CameraView {
  PinholeCamera camera;
  Pose camera_from_world = Pose::Identity();
  std::vector<Detection2D> boxes;  // person boxes (the dynamic classes)
};

struct FusionInput {
  std::vector<Detection> lidar;   // LiDAR detector boxes
  std::vector<Detection> visual;  // depth detector boxes (all depth cameras)
  std::vector<CameraView> views;  // color cameras with fresh 2D boxes
  bool have_lidar = true;         // false (camera mode): no visual box is judged by coverage
  // The LiDAR's centre (world frame; the camera's in camera mode): the origin of the
  // coverage test and the viewpoint of re-estimated whole boxes.
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();
  Eigen::Matrix3d lidar_rotation = Eigen::Matrix3d::Identity();  // world_from_lidar's
  LidarFov lidar_fov;  // the band of its beams (rig.lidar_fov), for the coverage test
};

struct FusionStats {
  int fused = 0;           // visual boxes merged with LiDAR boxes
  int dropped_visual = 0;  // unconfirmed visual boxes inside the LiDAR's coverage
  int kept_visual = 0;     // unconfirmed visual boxes kept (outside coverage, or config)
  int split = 0;           // boxes split by 2D person boxes
  int persons = 0;         // boxes confirmed by the 2D person check
};

struct FusionResult {
  std::vector<Detection> detections;
  FusionStats stats;
};

FusionResult fuse(const FusionInput& input, const FusionConfig& config,
                  const WholeBoxConfig& whole_box);

}  // namespace lvdot
