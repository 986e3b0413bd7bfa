#include "lvdot/tracking/extrapolate.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot {

ObstacleFrame extrapolate(const ObstacleFrame& frame, double stamp, double max_dt) {
  ObstacleFrame out = frame;
  out.stamp = stamp;
  double dt = stamp - frame.stamp;
  if (!std::isfinite(dt)) dt = 0.0;
  dt = std::clamp(dt, 0.0, max_dt);
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 1) = F(1, 2) = dt;
  F(0, 2) = 0.5 * dt * dt;
  for (Obstacle& o : out.obstacles) {
    o.box.center += o.velocity * dt + 0.5 * o.acceleration * dt * dt;
    o.velocity += o.acceleration * dt;
    o.motion_cov = F * o.motion_cov * F.transpose();
  }
  return out;
}

}  // namespace lvdot
