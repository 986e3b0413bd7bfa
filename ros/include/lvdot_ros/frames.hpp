#pragma once
// The tf frame names of a bag: world, robot body and each sensor's own frame.
#include <string>

namespace lvdot::ros1 {

// What the writer puts in headers and tf_static. For the reader an empty name means
// "take it from the bag" (see BagReaderOptions).
struct FrameIds {
  std::string world = "map";
  std::string body = "base_link";
  std::string lidar = "livox_frame";
  std::string depth = "camera_depth_optical_frame";
  std::string color = "camera_color_optical_frame";

  static FrameIds fromBag() { return {"", "", "", "", ""}; }
};

}  // namespace lvdot::ros1
