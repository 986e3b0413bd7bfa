#pragma once
// A rig as it really is, against the rig as calibrated: every camera module (its depth and
// color sensors together, as a D435i's factory calibration ties them) sits a little off
// its nominal mount. The simulator renders with the true rig and reports the nominal one
// (bag tf, meta, Simulator::rig()), so the pipeline works with a calibration error, as on
// a real robot. The LiDAR stays where it is: the odometry tracks the LiDAR, so its mount
// is the body frame's definition rather than a calibration.
#include <functional>

#include "lvdot/core/rig.hpp"
#include "lvdot/core/rng.hpp"

namespace lvdot::sim {

struct CalibrationErrorOptions {
  // A LiDAR-camera calibration by target is good to about a centimetre and half a degree;
  // each camera gets an error of exactly these sizes about a random axis (per seed).
  double translation = 0.01;  // m
  double rotation_deg = 0.5;  // degrees
};

// The true rig of a nominal one: `rng_for(camera)` draws that camera's error.
SensorRig miscalibrated(const SensorRig& nominal, const CalibrationErrorOptions& options,
                        const std::function<Rng(int)>& rng_for);

// One module's error: a rotation about the depth sensor's origin, then a shift, both in
// the body frame; applied to both sensors of the module.
Pose moduleError(const Pose& body_from_depth, const CalibrationErrorOptions& options, Rng& rng);

}  // namespace lvdot::sim
