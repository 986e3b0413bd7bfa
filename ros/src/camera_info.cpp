#include "lvdot_ros/camera_info.hpp"

#include <cmath>

namespace lvdot::ros1 {

PinholeCamera toCamera(const msg::CameraInfo& info, const std::string& topic) {
  const bool use_p = info.K[0] == 0.0 && info.K[4] == 0.0;
  PinholeCamera camera;
  camera.fx = use_p ? info.P[0] : info.K[0];
  camera.fy = use_p ? info.P[5] : info.K[4];
  camera.cx = use_p ? info.P[2] : info.K[2];
  camera.cy = use_p ? info.P[6] : info.K[5];
  camera.width = static_cast<int>(info.width);
  camera.height = static_cast<int>(info.height);
  const bool finite = std::isfinite(camera.fx) && std::isfinite(camera.fy) &&
                      std::isfinite(camera.cx) && std::isfinite(camera.cy);
  if (!finite || !camera.valid())
    throw ConversionError("CameraInfo on " + topic + ": not a valid camera (fx " +
                          std::to_string(camera.fx) + ", fy " + std::to_string(camera.fy) +
                          ", size " + std::to_string(info.width) + "x" +
                          std::to_string(info.height) + ")");
  return camera;
}

msg::CameraInfo toCameraInfo(const PinholeCamera& camera, double stamp,
                             const std::string& frame_id) {
  msg::CameraInfo info;
  info.header.stamp = toRosTime(stamp, "camera_info stamp");
  info.header.frame_id = toRos(frame_id);
  info.width = static_cast<std::uint32_t>(camera.width);
  info.height = static_cast<std::uint32_t>(camera.height);
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {camera.fx, 0.0, camera.cx, 0.0, 0.0, camera.fy, camera.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return info;
}

}  // namespace lvdot::ros1
