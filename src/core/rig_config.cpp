#include "lvdot/config.hpp"
#include "lvdot/core/camera.hpp"

namespace lvdot {

namespace {

Eigen::Matrix4d mountMatrix(const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 1>() = t;
  return m;
}

PinholeCamera camera(const std::array<double, 4>& k, const std::array<int, 2>& size) {
  return PinholeCamera{k[0], k[1], k[2], k[3], size[0], size[1]};
}

Pose toPose(const Eigen::Matrix4d& m) {
  Pose p = Pose::Identity();
  p.matrix() = m;
  return p;
}

}  // namespace

RigConfig::RigConfig() {
  body_to_lidar = mountMatrix(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.0, 0.1));
  body_to_camera_depth = mountMatrix(bodyToOpticalRotation(), Eigen::Vector3d(0.1, 0.0, 0.0));
  body_to_camera_color = body_to_camera_depth;
}

SensorRig RigConfig::toRig() const {
  SensorRig rig;
  rig.body_to_lidar = toPose(body_to_lidar);
  rig.body_to_depth = toPose(body_to_camera_depth);
  rig.depth = camera(depth_intrinsics, depth_size);
  rig.body_to_color = toPose(body_to_camera_color);
  rig.color = camera(color_intrinsics, color_size);
  return rig;
}

RigConfig RigConfig::fromRig(const SensorRig& rig) {
  RigConfig c;
  c.body_to_lidar = rig.body_to_lidar.matrix();
  c.body_to_camera_depth = rig.body_to_depth.matrix();
  c.depth_intrinsics = {rig.depth.fx, rig.depth.fy, rig.depth.cx, rig.depth.cy};
  c.depth_size = {rig.depth.width, rig.depth.height};
  c.body_to_camera_color = rig.body_to_color.matrix();
  c.color_intrinsics = {rig.color.fx, rig.color.fy, rig.color.cx, rig.color.cy};
  c.color_size = {rig.color.width, rig.color.height};
  return c;
}

}  // namespace lvdot
