#pragma once
// Constant-acceleration Kalman filter on position, velocity and acceleration (paper §III-D).
//
// The three axes share the motion model, the noises and the observation pattern, so their
// 3×3 covariances of (p, v, a) are identical: one covariance serves all axes and the state
// is a 3×3 matrix (rows p, v, a; columns x, y, z). This is exactly the 9-state filter with a
// block-diagonal covariance, at a fraction of the cost.
#include <Eigen/Core>

namespace lvdot {

struct KalmanConfig {
  double p0 = 0.25;     // initial variance of p, v and a (m², (m/s)², (m/s²)²)
  double q_pos = 0.01;  // process noise variance of p per step of `q_dt_ref`
  double q_vel = 0.05;  // process noise variance of v per step of `q_dt_ref`
  double q_acc = 0.05;  // process noise variance of a per step of `q_dt_ref`
  // Whole-box centres of matched detections are off by ~0.04 m RMS per axis (simulated
  // presets); 0.01 (σ 0.1 m) leaves room for occlusion outliers. The reference's 0.04
  // (σ 0.2 m) made the track lag a walking person by about a decimetre.
  double r_pos = 0.01;  // observation noise variance of P_t, m²
  double r_vel = 0.3;   // observation noise variance of V_t, (m/s)²
  double r_acc = 0.6;   // observation noise variance of A_t, (m/s²)²
  // Observations scatter more with range (fewer points, coarser pixels): their σ grows by
  // this fraction per metre of planar range r from the sensor, σ(r) = σ · (1 + k · r) /
  // (1 + k · range_noise_ref_m), σ the one of r_pos (r_vel, r_acc), so the filter leans on
  // its motion model far out and on the detection near by. r_pos etc. are then the noise
  // at range_noise_ref_m, and apply as given when the range is unknown (det3d boxes
  // without the sensor's pose). A learned detector's centres scatter 0.04 m + 0.01 m per
  // metre (k = 0.25; lvdot sim's det3d). 0: the same σ at every range.
  double range_noise_per_m = 0.0;
  double range_noise_ref_m = 0.0;  // m
  double q_dt_ref = 0.1;  // s; Q is given per step of this length and scaled by Δt / q_dt_ref,
                          // so that the filter behaves the same at any frame rate
  // V_t and A_t from the detections of up to this long before (10 frames at 10 Hz): the
  // same baseline, and so the same noise on V_t, at any rate.
  double velocity_window_s = 1.0;
  double max_dt = 1.0;  // s; longer steps (bag gaps) are clamped to this
};

// Which parts of [P_t, V_t, A_t] an observation carries (early in a track's life there is
// no history for V_t or A_t yet).
struct KalmanObservation {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  bool has_velocity = false;
  bool has_acceleration = false;
  double noise_scale = 1.0;  // multiplies every observation variance (range_noise_per_m)
};

class KalmanFilter {
 public:
  KalmanFilter() : KalmanFilter(KalmanConfig{}, Eigen::Vector3d::Zero()) {}
  KalmanFilter(const KalmanConfig& config, const Eigen::Vector3d& position);

  // Propagates by Δt seconds; Δt is clamped into [0, max_dt] (Δt ≤ 0 or NaN: no motion).
  // `constant_velocity` drops the acceleration first (used while coasting).
  void predict(double dt, bool constant_velocity = false);
  // Fuses an observation (H = I on the observed rows, diagonal R). Non-finite parts are
  // ignored.
  void update(const KalmanObservation& z);

  Eigen::Vector3d position() const { return x_.row(0).transpose(); }
  Eigen::Vector3d velocity() const { return x_.row(1).transpose(); }
  Eigen::Vector3d acceleration() const { return x_.row(2).transpose(); }
  // Covariance of (p, v, a) along any one axis.
  const Eigen::Matrix3d& covariance() const { return P_; }

 private:
  void updateRow(int row, const Eigen::Vector3d& z, double r);

  KalmanConfig config_;
  Eigen::Matrix3d x_;  // rows p, v, a; columns x, y, z
  Eigen::Matrix3d P_;
};

}  // namespace lvdot
