#pragma once
// The robot's sensors: where each sits on the body and the cameras' intrinsics.
#include <string>
#include <vector>

#include "lvdot/core/camera.hpp"
#include "lvdot/core/pose.hpp"

namespace lvdot {

// Transforms are named a_from_b: `body_from_X` is the pose of sensor X in the body frame,
// mapping points given in the sensor's frame into the body frame (p_body = body_from_X *
// p_X), the matrix of the reference's parameter file. Camera frames are optical (x right,
// y down, z forward).

// One RGB-D camera (a D435i): a depth stream and a color stream, each with its own mount.
struct CameraRig {
  std::string name = "front";
  Pose body_from_depth = Pose::Identity();
  PinholeCamera depth;
  Pose body_from_color = Pose::Identity();
  PinholeCamera color;
};

struct SensorRig {
  Pose body_from_lidar = Pose::Identity();
  // Any number of cameras (none: a LiDAR-only robot). Messages name theirs by index. The
  // first is the primary camera: its depth frames pace the output between LiDAR scans.
  std::vector<CameraRig> cameras;
};

}  // namespace lvdot
