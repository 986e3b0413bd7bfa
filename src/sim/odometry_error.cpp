#include "lvdot/sim/odometry_error.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot::sim {

namespace {

// Four normals drawn in this order (argument evaluation order is unspecified).
Eigen::Vector4d normals(Rng& rng, double position, double z, double yaw) {
  const double x = rng.normal(0, position), y = rng.normal(0, position);
  const double h = rng.normal(0, z);
  return {x, y, h, rng.normal(0, yaw)};
}

}  // namespace

OdometryError::OdometryError(const OdometryOptions& options, double duration,
                             const std::function<Rng(std::int64_t)>& knot_rng)
    : options_(options) {
  const double p = std::max(0.0, options.position_walk), y = std::max(0.0, options.yaw_walk);
  if (!(p > 0.0) && !(y > 0.0)) return;
  const auto count = static_cast<std::int64_t>(std::ceil(
                         std::isfinite(duration) ? std::clamp(duration, 0.0, 1e6) : 0.0)) +
                     2;
  knots_.assign(1, Eigen::Vector4d::Zero());
  for (std::int64_t j = 1; j < count; ++j) {
    Rng rng = knot_rng(j);
    knots_.push_back(knots_.back() + normals(rng, p, 0.5 * p, y));  // steps of 1 s
  }
}

Eigen::Vector4d OdometryError::drift(double t) const {
  if (knots_.empty() || !std::isfinite(t) || t <= 0.0) return Eigen::Vector4d::Zero();
  const double last = static_cast<double>(knots_.size() - 1);
  const double s = std::min(t, last);
  const std::size_t j = std::min(static_cast<std::size_t>(s), knots_.size() - 2);
  const double a = s - static_cast<double>(j);
  return (1.0 - a) * knots_[j] + a * knots_[j + 1];
}

Eigen::Vector3d OdometryError::toOdometryWorld(const Eigen::Vector3d& point, const Pose& body,
                                               double t) const {
  const Eigen::Vector4d e = drift(t);
  const Eigen::Vector3d at = body.translation();
  Eigen::Vector3d out =
      Eigen::AngleAxisd(e[3], Eigen::Vector3d::UnitZ()) * (point - at) + at + e.head<3>();
  out.z() -= options_.world_z_offset;
  return out;
}

Pose OdometryError::apply(const Pose& truth, double t, Rng& white) const {
  Eigen::Vector4d e = drift(t);
  const OdometryOptions& o = options_;
  if (o.position_sigma > 0.0 || o.yaw_sigma > 0.0) {
    e += normals(white, o.position_sigma, o.position_sigma, o.yaw_sigma);
  }
  Pose out = truth;
  out.translation() += e.head<3>();
  out.translation().z() -= o.world_z_offset;
  // Yaw about the body's own position, as the odometry's heading error turns the world
  // around the robot, not around the world's origin.
  out.linear() =
      Eigen::AngleAxisd(e[3], Eigen::Vector3d::UnitZ()).toRotationMatrix() * out.linear();
  return out;
}

}  // namespace lvdot::sim
