#pragma once
// sensor_msgs/CameraInfo ↔ lvdot::PinholeCamera (intrinsics and image size).
#include <string>

#include "lvdot/core/camera.hpp"
#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1 {

// fx, fy, cx, cy from K, or from P when K is all zero (some drivers fill only P); the
// size from width and height. Distortion is ignored: lvdot expects rectified images.
// Throws ConversionError naming `topic` when the result is not a valid camera.
PinholeCamera toCamera(const msg::CameraInfo& info, const std::string& topic);

// K, P (no baseline), R = identity, plumb_bob with zero distortion.
msg::CameraInfo toCameraInfo(const PinholeCamera& camera, double stamp,
                             const std::string& frame_id);

}  // namespace lvdot::ros1
