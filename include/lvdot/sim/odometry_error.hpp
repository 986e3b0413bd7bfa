#pragma once
// The error of a simulated LiDAR-inertial odometry: a slow drift (a random walk of
// position and yaw) plus white noise on every message. The walk is drawn once, as knots a
// second apart from the seed, and interpolated between them, so the error at any instant
// is a pure function of (seed, time) and costs nothing to look up.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "lvdot/core/pose.hpp"
#include "lvdot/core/rng.hpp"

namespace lvdot::sim {

struct OdometryOptions {
  bool enabled = true;
  double rate = 100.0;
  // White noise on every message: FAST-LIO-like odometry indoors jitters at the centimetre
  // level from scan to scan (the low end of 1–2 cm, since it is per message at 100 Hz).
  double position_sigma = 0.01;  // metres per axis
  double yaw_sigma = 0.002;      // radians (0.11°)
  // Drift, σ·√t after t seconds: 1 cm/√s gives 4.5 cm after 20 s, about 0.5 % of the
  // 10 m the moving robot flies in that time; 0.001 rad/√s about 0.25° after 20 s. Height
  // drifts half as fast (gravity is observed).
  double position_walk = 0.01;  // m/√s per horizontal axis
  double yaw_walk = 0.001;      // rad/√s
  // Height of the odometry's world origin above the floor: the reported poses and the
  // truth are this much lower (FAST-LIO's camera_init starts at the LiDAR: its height).
  double world_z_offset = 0.0;  // m
};

class OdometryError {
 public:
  OdometryError() = default;  // no error
  // `knot_rng(j)` is the generator of the walk's j-th step; knots cover [0, duration + 1].
  OdometryError(const OdometryOptions& options, double duration,
                const std::function<Rng(std::int64_t)>& knot_rng);

  // The reported pose at time t (relative seconds) of a true pose; `white` draws the
  // message's own noise (three normals and one more, always, when its sigmas are set).
  Pose apply(const Pose& truth, double t, Rng& white) const;
  // The drift alone at time t: x, y, z (m) and yaw (rad).
  Eigen::Vector4d drift(double t) const;
  // A world point as the drifted odometry's world has it at time t, the body truly at
  // `body`: the world turned by the yaw drift about the body and shifted by the position
  // drift. Truth is given in this frame, as a dataset labelled relative to the robot is:
  // the detector is scored on what it found around the robot, not on the odometry's drift.
  // The world_z_offset applies too.
  Eigen::Vector3d toOdometryWorld(const Eigen::Vector3d& point, const Pose& body, double t) const;

 private:
  OdometryOptions options_;
  std::vector<Eigen::Vector4d> knots_;  // drift at t = 0, 1, 2, … s
};

}  // namespace lvdot::sim
