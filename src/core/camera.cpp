#include "lvdot/core/camera.hpp"

#include <algorithm>
#include <limits>

namespace lvdot {

std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& p) const {
  if (p.z() <= 1e-6) return std::nullopt;
  return Eigen::Vector2d(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy);
}

Eigen::Vector3d PinholeCamera::backProject(double u, double v, double z) const {
  return Eigen::Vector3d((u - cx) * z / fx, (v - cy) * z / fy, z);
}

std::optional<Box2> PinholeCamera::projectBox(const Box3& box, const Pose& cam_from_world) const {
  const Eigen::Vector3d lo = box.min(), hi = box.max();
  double u1 = std::numeric_limits<double>::max(), v1 = u1;
  double u2 = std::numeric_limits<double>::lowest(), v2 = u2;
  int in_front = 0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                                 (i & 4) ? hi.z() : lo.z());
    // Corners behind the camera are clamped to a near plane so a box straddling the
    // camera still projects to the part of the image it covers.
    Eigen::Vector3d c = cam_from_world * corner;
    if (c.z() > 0.05) ++in_front;
    c.z() = std::max(c.z(), 0.05);
    const Eigen::Vector2d px(fx * c.x() / c.z() + cx, fy * c.y() / c.z() + cy);
    u1 = std::min(u1, px.x());
    v1 = std::min(v1, px.y());
    u2 = std::max(u2, px.x());
    v2 = std::max(v2, px.y());
  }
  if (in_front == 0) return std::nullopt;
  Box2 b{std::clamp(u1, 0.0, double(width)), std::clamp(v1, 0.0, double(height)),
         std::clamp(u2, 0.0, double(width)), std::clamp(v2, 0.0, double(height))};
  if (!b.valid()) return std::nullopt;
  return b;
}

Eigen::Matrix3d bodyToOpticalRotation() {
  // Columns: optical axes expressed in the body frame.
  Eigen::Matrix3d r;
  r << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  return r;  // maps optical coordinates to body coordinates
}

}  // namespace lvdot
