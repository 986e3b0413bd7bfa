#include <stdexcept>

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

CameraConfig::CameraConfig() {
  body_from_depth = mountMatrix(bodyToOpticalRotation(), Eigen::Vector3d(0.1, 0.0, 0.0));
  body_from_color = body_from_depth;
}

CameraRig CameraConfig::toRig() const {
  return CameraRig{name, toPose(body_from_depth), camera(depth_intrinsics, depth_size),
                   toPose(body_from_color), camera(color_intrinsics, color_size)};
}

RigConfig::RigConfig() {
  body_from_lidar = mountMatrix(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.0, 0.1));
}

SensorRig RigConfig::toRig() const {
  SensorRig rig;
  rig.body_from_lidar = toPose(body_from_lidar);
  for (const CameraConfig& c : cameras) rig.cameras.push_back(c.toRig());
  return rig;
}

void RigConfig::update(const SensorRig& rig) {
  if (rig.cameras.size() != cameras.size())
    throw std::invalid_argument("rig of " + std::to_string(rig.cameras.size()) +
                                " cameras for a configuration of " +
                                std::to_string(cameras.size()));
  body_from_lidar = rig.body_from_lidar.matrix();
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    CameraConfig& c = cameras[i];
    const CameraRig& r = rig.cameras[i];
    c.body_from_depth = r.body_from_depth.matrix();
    c.depth_intrinsics = {r.depth.fx, r.depth.fy, r.depth.cx, r.depth.cy};
    c.depth_size = {r.depth.width, r.depth.height};
    c.body_from_color = r.body_from_color.matrix();
    c.color_intrinsics = {r.color.fx, r.color.fy, r.color.cx, r.color.cy};
    c.color_size = {r.color.width, r.color.height};
  }
}

std::vector<CameraTopics> RigConfig::cameraTopics() const {
  std::vector<CameraTopics> out;
  for (const CameraConfig& c : cameras) out.push_back(c.topics);
  return out;
}

}  // namespace lvdot
