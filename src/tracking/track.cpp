#include "lvdot/tracking/track.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace lvdot {

namespace {

constexpr double kMinSpan = 1e-3;  // s; shorter baselines give no V_t / A_t
constexpr int kMaxSizeWindow = 64;
// s; a detection this much older than velocity_window_s is still in it (float stamps:
// 0.1 * 10 - 0.1 * 0 is not exactly 1.0 in every frame pair).
constexpr double kStampSlack = 1e-3;
constexpr std::size_t kMaxHistory = 256;  // bound on the velocity history (1 s at 255 Hz)

}  // namespace

Measurement measure(const Detection& detection) {
  return Measurement{detection.box,
                     static_cast<double>(detection.points.size()),
                     stddev(detection.points),
                     detection.person,
                     detection.score,
                     detection.cls};
}

bool trackable(const Measurement& m) {
  return m.box.center.allFinite() && m.box.size.allFinite() && (m.box.size.array() >= 0.0).all() &&
         std::isfinite(m.score);
}

Track::Track(int id, const Measurement& m, double stamp, const KalmanConfig& kalman,
             int size_window, double path_window_s)
    : id_(id),
      kalman_(kalman),
      filter_(kalman, m.box.center),
      path_window_s_(path_window_s),
      size_window_(std::clamp(size_window, 1, kMaxSizeWindow)),
      size_(m.box.size),
      num_points_(m.num_points),
      spread_(m.spread),
      cls_(m.cls),
      last_hit_(stamp),
      score_sum_(m.score) {
  history_.push_back(Sample{stamp, m.box.center, Eigen::Vector3d::Zero(), false});
  sizes_.push_back(m.box.size);
  fixes_.push_back(Fix{stamp, filter_.position()});
}

void Track::predict(double dt, bool constant_velocity) {
  filter_.predict(dt, constant_velocity);
  ++age_;
}

// V_t = (P_t - P_ref) / (t - t_ref) with ref the oldest detection of the last
// velocity_window_s (the newest one when all are older: a track seen again after a gap),
// which averages out per-frame centre jitter; A_t differences V_t with the oldest velocity
// observed in that window. Real stamps are used, so coasting gaps and uneven rates are
// handled.
KalmanObservation Track::observe(const Measurement& m, double stamp) const {
  KalmanObservation z;
  z.position = m.box.center;
  if (kalman_.range_noise_per_m > 0.0 && std::isfinite(m.range)) {
    const double k = kalman_.range_noise_per_m;
    const double sigma_gain = (1.0 + k * m.range) / (1.0 + k * kalman_.range_noise_ref_m);
    z.noise_scale = sigma_gain * sigma_gain;
  }
  if (history_.empty()) return z;
  std::size_t first = history_.size() - 1;
  for (std::size_t i = 0; i < history_.size(); ++i)
    if (stamp - history_[i].stamp <= kalman_.velocity_window_s + kStampSlack) {
      first = i;
      break;
    }
  const Sample& ref = history_[first];
  const double span = stamp - ref.stamp;
  if (!(span > kMinSpan)) return z;
  z.velocity = (m.box.center - ref.position) / span;
  z.has_velocity = true;
  for (std::size_t i = first; i < history_.size(); ++i) {
    const Sample& s = history_[i];
    const double dv = stamp - s.stamp;
    if (!s.has_velocity || !(dv > kMinSpan)) continue;
    z.acceleration = (z.velocity - s.velocity) / dv;
    z.has_acceleration = true;
    break;
  }
  return z;
}

void Track::update(const Measurement& m, double stamp) {
  const KalmanObservation z = observe(m, stamp);
  filter_.update(z);
  history_.push_back(Sample{stamp, m.box.center, z.velocity, z.has_velocity});
  // Detections already older than the window can be no later reference (stamps only grow).
  std::size_t old = 0;
  while (old + 1 < history_.size() &&
         (history_.size() - old > kMaxHistory ||
          stamp - history_[old].stamp > kalman_.velocity_window_s + kStampSlack))
    ++old;
  history_.erase(history_.begin(), history_.begin() + static_cast<std::ptrdiff_t>(old));
  smoothSize(m.box.size);
  fixes_.push_back(Fix{stamp, filter_.position()});
  std::size_t stale = 0;
  while (stale + 1 < fixes_.size() && (fixes_.size() - stale > kMaxHistory ||
                                       stamp - fixes_[stale].stamp > path_window_s_ + kStampSlack))
    ++stale;
  fixes_.erase(fixes_.begin(), fixes_.begin() + static_cast<std::ptrdiff_t>(stale));
  num_points_ = m.num_points;
  spread_ = m.spread;
  ++hits_;
  missed_ = 0;
  last_hit_ = stamp;
  score_sum_ += m.score;
}

// Whole-object sizes jitter from frame to frame (occlusion, leg cut-off); the per-axis
// median of the last size_window sizes follows real changes and ignores outliers.
void Track::smoothSize(const Eigen::Vector3d& size) {
  sizes_.push_back(size);
  if (static_cast<int>(sizes_.size()) > size_window_)
    sizes_.erase(sizes_.begin(), sizes_.end() - size_window_);
  std::array<double, kMaxSizeWindow> axis;
  const std::size_t n = sizes_.size(), mid = n / 2;
  for (int a = 0; a < 3; ++a) {
    for (std::size_t i = 0; i < n; ++i) axis[i] = sizes_[i](a);
    std::nth_element(axis.begin(), axis.begin() + mid, axis.begin() + n);
    double median = axis[mid];
    if (n % 2 == 0) median = 0.5 * (median + *std::max_element(axis.begin(), axis.begin() + mid));
    size_(a) = median;
  }
}

Eigen::Vector3d Track::pathVelocity() const {
  if (fixes_.size() < 3 || fixes_.back().stamp - fixes_.front().stamp < path_window_s_ / 6.0)
    return velocity();
  double mean_t = 0.0;
  Eigen::Vector3d mean_p = Eigen::Vector3d::Zero();
  for (const Fix& f : fixes_) {
    mean_t += f.stamp;
    mean_p += f.position;
  }
  const auto n = static_cast<double>(fixes_.size());
  mean_t /= n;
  mean_p /= n;
  double stt = 0.0;
  Eigen::Vector3d stp = Eigen::Vector3d::Zero();
  for (const Fix& f : fixes_) {
    stt += (f.stamp - mean_t) * (f.stamp - mean_t);
    stp += (f.stamp - mean_t) * (f.position - mean_p);
  }
  return stt > 0.0 ? Eigen::Vector3d(stp / stt) : velocity();
}

}  // namespace lvdot
