#include "lvdot/core/lidar_fov.hpp"

#include <cmath>

namespace lvdot {

double LidarFov::solidAngle() const {
  const double deg = M_PI / 180.0;
  return 2.0 * M_PI * (std::sin(max_elevation_deg * deg) - std::sin(min_elevation_deg * deg));
}

}  // namespace lvdot
