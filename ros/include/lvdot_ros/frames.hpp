#pragma once
// The tf frame names of a bag: world, robot body and each sensor's own frame.
#include <string>
#include <vector>

namespace lvdot::ros1 {

struct CameraFrames {
  std::string depth, color;
};

// What the writer puts in headers and tf_static. For the reader an empty name (or a camera
// past the end of `cameras`) means "take it from the bag" (see BagReaderOptions).
struct FrameIds {
  std::string world = "map";
  std::string body = "base_link";
  std::string lidar = "livox_frame";
  std::vector<CameraFrames> cameras{{"camera_depth_optical_frame", "camera_color_optical_frame"}};

  static FrameIds fromBag() { return {"", "", "", {}}; }
  // Camera `index`'s frames: from the list, else named after the camera.
  CameraFrames camera(std::size_t index, const std::string& name) const {
    if (index < cameras.size()) return cameras[index];
    return {name + "_depth_optical_frame", name + "_color_optical_frame"};
  }
};

}  // namespace lvdot::ros1
