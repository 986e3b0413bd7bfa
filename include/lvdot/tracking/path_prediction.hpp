#pragma once
// Where each obstacle will be: its track's motion carried forward in steps to a horizon,
// with the filter's covariance propagated, for planners (docs/design.md "Predicted paths").
//
// The path starts from the slope of the track's recent positions (Track::pathVelocity),
// which follows a walker's turn sooner than the filter's velocity does, and goes on at that
// velocity, its speed bounded. The filter's acceleration is right for a tenth of a second
// and noise for a second: on the crowd preset every way of keeping it (the Singer model's
// decaying acceleration, time constants 0.15 to 1 s) made the error 1 s ahead larger than
// none, so accel_time_s is 0 by default. A static obstacle stays where it is.
#include "lvdot/core/types.hpp"
#include "lvdot/tracking/kalman_filter.hpp"

namespace lvdot {

struct PredictionConfig {
  double horizon_s = 2.0;  // s ahead of the last point; 0 turns prediction off
  double step_s = 0.25;    // s between points
  // The acceleration decays like exp(-t / accel_time_s); 0 drops it (constant velocity).
  double accel_time_s = 0.0;
  // The velocity decays like exp(-t / velocity_time_s); 0 keeps it. A walker's heading is
  // uncertain seconds ahead, and the point that is nearest on average is then short of the
  // straight line's end.
  double velocity_time_s = 0.0;
  double max_accel = 2.0;  // m/s², planar; a larger filtered acceleration is scaled down
  double max_speed = 2.5;  // m/s, planar; the path does not speed up beyond it
};

// The path of one obstacle from its state (box centre, velocity, acceleration and
// motion_cov) at 0 s: one point per step up to the horizon. The height stays the box's;
// `kalman` gives the process noise the covariance grows by.
std::vector<PathPoint> predictPath(const Obstacle& obstacle, const PredictionConfig& config,
                                   const KalmanConfig& kalman);

// Sets every obstacle's prediction (none when config.horizon_s is 0).
void addPredictions(ObstacleFrame& frame, const PredictionConfig& config,
                    const KalmanConfig& kalman);

// The 3×3 per-axis transition of (p, v, a) over dt under the Singer model with time
// constant tau (tau 0: the acceleration is dropped).
Eigen::Matrix3d singerTransition(double dt, double tau);

}  // namespace lvdot
