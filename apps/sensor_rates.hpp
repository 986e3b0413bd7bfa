#pragma once
// The simulated sensors' rates: options of `lvdot sim` and `lvdot sweep`, so that the
// same scene can be scored at a 20 Hz LiDAR or a 30 Hz camera.
#include <CLI/CLI.hpp>

#include "lvdot/sim/simulator.hpp"

namespace lvdot::cli {

struct SensorRates {
  double lidar_hz = 10.0;   // LiDAR scans per second
  int lidar_points = 0;     // rays per scan; 0: a Mid-360's 200k a second over the rate
  double camera_hz = 15.0;  // depth and color frames per second
};

// Sets the simulator's LiDAR, depth and color rates (and rays per scan) from `rates`.
void applyRates(const SensorRates& rates, sim::SimOptions& options);

// --lidar-rate, --lidar-points and --camera-rate on `app`.
void addRateOptions(CLI::App& app, SensorRates& rates);

}  // namespace lvdot::cli
