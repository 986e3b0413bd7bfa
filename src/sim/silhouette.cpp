#include "lvdot/sim/silhouette.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot::sim {

namespace {
constexpr int kHeights = 24;  // 7 cm steps on a 1.7 m person: finer than the box jitter
constexpr int kAngles = 13;
}  // namespace

Silhouette visibleSilhouette(const Scene& scene, const Cylinder& body, const Pose& world_from_cam,
                             const PinholeCamera& cam) {
  Silhouette out;
  const Eigen::Vector3d eye = world_from_cam.translation();
  const Eigen::Vector2d to_eye = eye.head<2>() - body.center;
  const double d = to_eye.norm();
  if (!cam.valid() || !(d > body.radius) || !(body.z_max > body.z_min)) return out;
  const double facing = std::atan2(to_eye.y(), to_eye.x());
  const double tangent = std::acos(body.radius / d);  // the silhouette's edges
  const Pose cam_from_world = world_from_cam.inverse();
  double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
  int visible_in_image = 0;
  for (int i = 0; i < kHeights; ++i) {
    // Floor to top, 1 mm inside so that the top sample's ray meets the side, not the cap.
    const double z = body.z_min + 0.001 +
                     (body.z_max - body.z_min - 0.002) * static_cast<double>(i) / (kHeights - 1);
    for (int j = 0; j < kAngles; ++j) {
      const double phi = facing + tangent * (2.0 * j / (kAngles - 1) - 1.0);
      const Eigen::Vector2d dir(std::cos(phi), std::sin(phi));
      // The visibility test aims slightly inside the surface; the box uses the surface.
      const Eigen::Vector2d inside = body.center + 0.97 * body.radius * dir;
      const Eigen::Vector3d target(inside.x(), inside.y(), z);
      const double own = intersectCylinder(body, eye, target - eye);
      if (!std::isfinite(own) || scene.cast(eye, target - eye).t < own * (1.0 - 1e-9)) continue;
      const Eigen::Vector2d surface = body.center + body.radius * dir;
      const auto px = cam.project(cam_from_world * Eigen::Vector3d(surface.x(), surface.y(), z));
      if (!px) continue;
      u0 = std::min(u0, px->x());
      u1 = std::max(u1, px->x());
      v0 = std::min(v0, px->y());
      v1 = std::max(v1, px->y());
      visible_in_image += cam.inImage(px->x(), px->y());
    }
  }
  out.fraction = static_cast<double>(visible_in_image) / (kHeights * kAngles);
  const Box2 box{std::clamp(u0, 0.0, double(cam.width)), std::clamp(v0, 0.0, double(cam.height)),
                 std::clamp(u1, 0.0, double(cam.width)), std::clamp(v1, 0.0, double(cam.height))};
  if (visible_in_image > 0 && box.valid()) out.box = box;
  return out;
}

}  // namespace lvdot::sim
