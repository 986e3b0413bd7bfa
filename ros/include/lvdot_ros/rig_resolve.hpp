#pragma once
// The one set of rules by which the bag reader (before its first message) and the node
// (before it starts its pipeline) turn what the topics told of the sensors into the rig:
// intrinsics from each camera's camera_info, extrinsics from the static transforms along
// body frame → sensor frame, the configuration for whatever the topics did not tell.
#include <optional>
#include <string>
#include <vector>

#include "lvdot/config.hpp"
#include "lvdot/core/rig.hpp"
#include "lvdot_ros/tf_static.hpp"

namespace lvdot::ros1 {

// Which parts of a resolved rig the topics provided (the others come from the configuration).
struct CameraSources {
  bool depth_extrinsics = false, color_extrinsics = false;
  bool depth_intrinsics = false, color_intrinsics = false;
};
struct RigSources {
  bool lidar_extrinsics = false;
  std::vector<CameraSources> cameras;  // per configured camera
};

// What the topics told of one configured camera: frame names as in the messages ("" none
// seen) and intrinsics from camera_info. A stream not `used` keeps its configured mount.
struct SeenCamera {
  std::string depth_frame, color_frame;
  std::optional<PinholeCamera> depth, color;
  bool depth_used = true, color_used = true;
};
struct SeenRig {
  std::string body_frame = "base_link";  // the tf frame the mounts are relative to
  std::string lidar_frame;
  std::vector<SeenCamera> cameras;  // per configured camera (missing ones: nothing seen)
};

struct ResolvedRig {
  SensorRig rig;
  RigSources sources;
  // A sensor frame the static transforms do not reach from the body: likely a wrong frame
  // name or a missing publisher (its configured mount is used).
  std::vector<std::string> warnings;
  // A mount taken from the configuration for want of a frame name or of static transforms.
  std::vector<std::string> notes;
};

ResolvedRig resolveRig(const RigConfig& config, const SeenRig& seen, const StaticTransforms& tf);

}  // namespace lvdot::ros1
