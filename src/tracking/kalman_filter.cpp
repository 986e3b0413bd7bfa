#include "lvdot/tracking/kalman_filter.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot {

KalmanFilter::KalmanFilter(const KalmanConfig& config, const Eigen::Vector3d& position)
    : config_(config) {
  x_.setZero();
  if (position.allFinite()) x_.row(0) = position.transpose();
  P_ = Eigen::Matrix3d::Identity() * config_.p0;
}

void KalmanFilter::predict(double dt, bool constant_velocity) {
  if (!std::isfinite(dt) || dt < 0.0) dt = 0.0;
  dt = std::min(dt, config_.max_dt);
  if (constant_velocity) x_.row(2).setZero();
  Eigen::Matrix3d F;
  F << 1.0, dt, 0.5 * dt * dt, 0.0, 1.0, dt, 0.0, 0.0, 1.0;
  x_ = F * x_;
  const double scale = config_.q_dt_ref > 0.0 ? dt / config_.q_dt_ref : 1.0;
  const Eigen::Vector3d q(config_.q_pos, config_.q_vel, config_.q_acc);
  P_ = F * P_ * F.transpose();
  P_.diagonal() += q * scale;
}

// With diagonal R, fusing the observed rows one at a time equals the batch update, and
// each step is a scalar division instead of a matrix inverse.
void KalmanFilter::updateRow(int row, const Eigen::Vector3d& z, double r) {
  if (!z.allFinite()) return;
  const double s = P_(row, row) + std::max(r, 1e-12);
  const Eigen::Vector3d k = P_.col(row) / s;
  const Eigen::RowVector3d innovation = z.transpose() - x_.row(row);
  x_ += k * innovation;
  P_ -= k * P_.row(row);
  P_ = 0.5 * (P_ + P_.transpose());  // keep it symmetric against round-off
}

void KalmanFilter::update(const KalmanObservation& z) {
  const double k = std::isfinite(z.noise_scale) && z.noise_scale > 0.0 ? z.noise_scale : 1.0;
  updateRow(0, z.position, k * config_.r_pos);
  if (z.has_velocity) updateRow(1, z.velocity, k * config_.r_vel);
  if (z.has_acceleration) updateRow(2, z.acceleration, k * config_.r_acc);
}

}  // namespace lvdot
