#include "lvdot/tracking/path_prediction.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot {

namespace {

// Scales the planar part of v down to at most `limit` (z untouched).
Eigen::Vector3d capPlanar(const Eigen::Vector3d& v, double limit) {
  const double n = v.head<2>().norm();
  if (!(n > limit) || !(limit >= 0.0)) return v;
  Eigen::Vector3d out = v;
  out.head<2>() *= limit / n;
  return out;
}

}  // namespace

Eigen::Matrix3d singerTransition(double dt, double tau) {
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 1) = dt;
  if (!(tau > 0.0)) {
    F(2, 2) = 0.0;  // the acceleration is gone; p and v do not use it
    return F;
  }
  const double e = std::exp(-dt / tau);
  F(0, 2) = tau * tau * (dt / tau - 1.0 + e);
  F(1, 2) = tau * (1.0 - e);
  F(2, 2) = e;
  return F;
}

std::vector<PathPoint> predictPath(const Obstacle& o, const PredictionConfig& config,
                                   const KalmanConfig& kalman) {
  std::vector<PathPoint> path;
  if (!(config.horizon_s > 0.0) || !(config.step_s > 0.0)) return path;
  const int steps = static_cast<int>(std::floor(config.horizon_s / config.step_s + 1e-9));
  const double dt = config.step_s;
  Eigen::Matrix3d F = singerTransition(dt, config.accel_time_s);
  if (config.velocity_time_s > 0.0) F.row(1) *= std::exp(-dt / config.velocity_time_s);
  const double q_scale = dt / kalman.q_dt_ref;
  const Eigen::Vector3d q(kalman.q_pos * q_scale, kalman.q_vel * q_scale, kalman.q_acc * q_scale);
  // Rows p, v, a; columns x, y (the path is planar: the height stays the box's).
  Eigen::Matrix<double, 3, 2> x;
  x.row(0) = o.box.center.head<2>().transpose();
  if (o.dynamic) {
    const Eigen::Vector3d v = o.path_velocity.allFinite() ? o.path_velocity : o.velocity;
    x.row(1) = capPlanar(v, config.max_speed).head<2>().transpose();
    x.row(2) = capPlanar(o.acceleration, config.max_accel).head<2>().transpose();
  } else {
    x.row(1).setZero();
    x.row(2).setZero();
  }
  Eigen::Matrix3d P = o.motion_cov;
  path.reserve(static_cast<std::size_t>(std::max(steps, 0)));
  for (int k = 1; k <= steps; ++k) {
    x = F * x;
    x.row(1) =
        capPlanar(Eigen::Vector3d(x(1, 0), x(1, 1), 0.0), config.max_speed).head<2>().transpose();
    P = F * P * F.transpose();
    P.diagonal() += q;
    PathPoint point;
    point.t = k * dt;
    point.center = Eigen::Vector3d(x(0, 0), x(0, 1), o.box.center.z());
    point.cov = Eigen::Matrix2d::Identity() * P(0, 0);
    path.push_back(point);
  }
  return path;
}

void addPredictions(ObstacleFrame& frame, const PredictionConfig& config,
                    const KalmanConfig& kalman) {
  for (Obstacle& o : frame.obstacles) o.prediction = predictPath(o, config, kalman);
}

}  // namespace lvdot
