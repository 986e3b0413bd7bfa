#pragma once
// One tracked obstacle: its filter, a short detection history for the V_t / A_t
// observations, a smoothed size, its life counters and its dynamic vote.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "lvdot/core/types.hpp"
#include "lvdot/tracking/dynamic_classifier.hpp"
#include "lvdot/tracking/features.hpp"
#include "lvdot/tracking/kalman_filter.hpp"

namespace lvdot {

// A detection reduced to what tracking uses (the points stay with the caller).
struct Measurement {
  Box3 box;
  double num_points = 0.0;
  Eigen::Vector3d spread = Eigen::Vector3d::Zero();
  bool person = false;
  double score = 1.0;
  std::string cls;
  double range = 0.0;  // m, planar, from the frame's origin; NaN when the origin is unknown
};
Measurement measure(const Detection& detection);
// What the association compares of a measurement.
inline FeatureInput featureOf(const Measurement& m) {
  return FeatureInput{m.box.center, m.box.size, m.num_points, m.spread, m.cls};
}
// Finite centre and finite, non-negative size: anything else cannot be tracked.
bool trackable(const Measurement& m);

class Track {
 public:
  // `path_window_s`: how far back pathVelocity() looks.
  Track(int id, const Measurement& m, double stamp, const KalmanConfig& kalman, int size_window,
        double path_window_s = 0.5);

  // Start of a frame: propagate by dt and grow one frame older.
  void predict(double dt, bool constant_velocity);
  // The track's detection this frame: fuse P_t, V_t, A_t and update the size.
  void update(const Measurement& m, double stamp);
  void markMissed() { ++missed_; }

  int id() const { return id_; }
  int age() const { return age_; }                         // frames since birth
  int hits() const { return hits_; }                       // frames with a detection
  int missed() const { return missed_; }                   // consecutive frames without one
  double lastHit() const { return last_hit_; }             // stamp of the last detection
  double meanScore() const { return score_sum_ / hits_; }  // of its detections so far
  const std::string& cls() const { return cls_; }
  Eigen::Vector3d position() const { return filter_.position(); }
  // The filter's position right after its last detection.
  Eigen::Vector3d lastSeen() const { return fixes_.empty() ? position() : fixes_.back().position; }
  Eigen::Vector3d velocity() const { return filter_.velocity(); }
  Eigen::Vector3d acceleration() const { return filter_.acceleration(); }
  // The slope of the filter's positions after its updates of the last path_window_s (least
  // squares; the filter's velocity until they span a sixth of it): what a predicted path
  // starts with. The filter's own velocity leans on V_t, the mean velocity of the last
  // kalman.velocity_window_s, and so lags a walker's turn by half of that.
  Eigen::Vector3d pathVelocity() const;
  // The filter's covariance of (p, v, a) along one axis.
  const Eigen::Matrix3d& covariance() const { return filter_.covariance(); }
  const Eigen::Vector3d& size() const { return size_; }  // smoothed
  Box3 box() const { return Box3{filter_.position(), size_}; }
  // The feature the track expects its next detection to have, anchored at its prediction.
  FeatureInput expected() const {
    return FeatureInput{position(), size_, num_points_, spread_, cls_};
  }

  DynamicState& dynamic() { return dynamic_; }
  const DynamicState& dynamic() const { return dynamic_; }

 private:
  struct Sample {
    double stamp;
    Eigen::Vector3d position;  // as detected
    Eigen::Vector3d velocity;  // the V_t observed with it
    bool has_velocity;
  };
  KalmanObservation observe(const Measurement& m, double stamp) const;
  void smoothSize(const Eigen::Vector3d& size);

  int id_;
  KalmanConfig kalman_;
  KalmanFilter filter_;
  std::vector<Sample> history_;         // newest last, those of the last velocity_window_s
  std::vector<Eigen::Vector3d> sizes_;  // newest last, at most size_window entries
  struct Fix {
    double stamp;
    Eigen::Vector3d position;  // the filter's, after the update
  };
  std::vector<Fix> fixes_;  // newest last, those of the last path_window_s
  double path_window_s_;
  int size_window_;
  Eigen::Vector3d size_;
  double num_points_;
  Eigen::Vector3d spread_;
  std::string cls_;
  double last_hit_;
  double score_sum_;
  int age_ = 0, hits_ = 1, missed_ = 0;
  DynamicState dynamic_;
};

}  // namespace lvdot
