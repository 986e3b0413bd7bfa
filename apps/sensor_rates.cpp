#include "sensor_rates.hpp"

#include <cmath>

namespace lvdot::cli {

void applyRates(const SensorRates& rates, sim::SimOptions& options) {
  options.depth.rate = options.color.rate = rates.camera_hz;
  options.lidar.rate = rates.lidar_hz;
  options.lidar.points = rates.lidar_points > 0
                             ? rates.lidar_points
                             : static_cast<int>(std::lround(200000.0 / rates.lidar_hz));
}

void addRateOptions(CLI::App& app, SensorRates& rates) {
  app.add_option("--camera-rate", rates.camera_hz, "depth and color frames per second")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 60.0));
  app.add_option("--lidar-rate", rates.lidar_hz, "LiDAR scans per second")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 50.0));
  app.add_option("--lidar-points", rates.lidar_points,
                 "rays per LiDAR scan (0: 200000 / lidar-rate, a Mid-360's points a second)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
}

}  // namespace lvdot::cli
