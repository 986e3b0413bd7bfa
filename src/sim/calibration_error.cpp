#include "lvdot/sim/calibration_error.hpp"

#include <algorithm>
#include <numbers>

namespace lvdot::sim {

namespace {

// A direction uniform on the sphere, its components drawn in a fixed order.
Eigen::Vector3d unitVector(Rng& rng) {
  for (;;) {
    const double x = rng.normal(), y = rng.normal(), z = rng.normal();
    const Eigen::Vector3d v(x, y, z);
    if (v.norm() > 1e-6) return v.normalized();
  }
}

}  // namespace

Pose moduleError(const Pose& body_from_depth, const CalibrationErrorOptions& o, Rng& rng) {
  const Eigen::Vector3d axis = unitVector(rng), shift = unitVector(rng);
  const double angle = std::max(0.0, o.rotation_deg) * std::numbers::pi / 180.0;
  const Eigen::Vector3d c = body_from_depth.translation();
  Pose error = Pose::Identity();
  error.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  error.translation() = c - error.linear() * c + std::max(0.0, o.translation) * shift;
  return error;
}

SensorRig miscalibrated(const SensorRig& nominal, const CalibrationErrorOptions& options,
                        const std::function<Rng(int)>& rng_for) {
  SensorRig out = nominal;
  if (!(options.translation > 0.0) && !(options.rotation_deg > 0.0)) return out;
  for (std::size_t i = 0; i < out.cameras.size(); ++i) {
    Rng rng = rng_for(static_cast<int>(i));
    const Pose error = moduleError(out.cameras[i].body_from_depth, options, rng);
    out.cameras[i].body_from_depth = error * out.cameras[i].body_from_depth;
    out.cameras[i].body_from_color = error * out.cameras[i].body_from_color;
  }
  return out;
}

}  // namespace lvdot::sim
