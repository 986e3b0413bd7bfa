#pragma once
// Pinhole camera model: projection of points and boxes, back-projection of pixels.
#include <Eigen/Core>
#include <array>
#include <optional>

#include "lvdot/core/box.hpp"
#include "lvdot/core/pose.hpp"

namespace lvdot {

// Intrinsics in pixels; optical frame: x right, y down, z forward.
struct PinholeCamera {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;

  bool valid() const { return fx > 0 && fy > 0 && width > 0 && height > 0; }
  // Pixel of a point in the camera frame; none when it is behind the camera (z <= 0).
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_cam) const;
  // Point in the camera frame at pixel (u, v) and depth z (metres along the optical axis).
  Eigen::Vector3d backProject(double u, double v, double z) const;
  // Image rectangle of a world box seen from `cam_from_world`, clipped to the image; none
  // when the box lies wholly behind the camera or outside the image.
  std::optional<Box2> projectBox(const Box3& box_world, const Pose& cam_from_world) const;
  bool inImage(double u, double v) const { return u >= 0 && v >= 0 && u < width && v < height; }
};

// Body frame (x forward, y left, z up) to optical frame (x right, y down, z forward).
Eigen::Matrix3d bodyToOpticalRotation();

}  // namespace lvdot
