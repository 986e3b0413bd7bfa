#pragma once
// LiDAR scan preprocessing (paper §III-A): range filter, world transform, height band and
// distance-probability thinning. Each is a plain function from cloud to cloud.
#include <cstddef>

#include "lvdot/core/cloud.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot/core/rng.hpp"

namespace lvdot {

// Drops non-finite points (counted in *non_finite) and points outside [min, max] metres
// from the sensor origin.
Cloud rangeFilter(const Cloud& sensor_cloud, double min_range, double max_range,
                  std::size_t* non_finite = nullptr);

// Applies `pose` (sensor → world) to every point.
Cloud transformCloud(const Cloud& cloud, const Pose& pose);

// Keeps points whose height lies strictly between `ground` and `roof`: drops the floor,
// the ceiling and what hangs from it.
Cloud heightBand(const Cloud& cloud, double ground, double roof);

// Keeps each point with probability exp(−d / σ²), d its distance from `origin` (paper
// eq. 1): nearby points, the ones that matter for avoidance, are kept most often.
Cloud thinByDistance(const Cloud& cloud, const Eigen::Vector3d& origin, double sigma, Rng& rng);

struct ScanFilterConfig {
  double min_range = 0.3, max_range = 15.0;  // m, sensor frame
  double ground = 0.2, roof = 2.0;           // m above the floor
  double sigma = 6.0;                        // m, thinning
};

// The four steps above in one pass over the scan, appending to `out` (cleared first): a
// 20,000-point scan is read once and never copied whole.
void preprocessScan(const Cloud& sensor_cloud, const Pose& world_from_sensor,
                    const ScanFilterConfig& config, Rng& rng, Cloud& out,
                    std::size_t* non_finite = nullptr);

}  // namespace lvdot
