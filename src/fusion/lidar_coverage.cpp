#include "lvdot/fusion/lidar_coverage.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot {

bool LidarCoverage::covers(const Box3& box) const {
  if (!std::isfinite(box.center.sum()) || !std::isfinite(box.size.sum())) return false;
  // The nearest horizontal distance of the box's footprint to the LiDAR: its beams reach
  // the near face first.
  const Eigen::Vector3d lo = box.min(), hi = box.max();
  const double dx = std::max({lo.x() - origin.x(), 0.0, origin.x() - hi.x()});
  const double dy = std::max({lo.y() - origin.y(), 0.0, origin.y() - hi.y()});
  const double range = std::hypot(dx, dy);
  if (range < min_range || range > max_range) return false;
  constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
  // At the near face the beam band spans [z_lo, z_hi] in height.
  const double z_lo = origin.z() + range * std::tan(min_elevation_deg * kDegToRad);
  const double z_hi = origin.z() + range * std::tan(max_elevation_deg * kDegToRad);
  const double seen = std::min(hi.z(), z_hi) - std::max(lo.z(), z_lo);
  return seen >= std::min(min_visible_height, box.size.z());
}

}  // namespace lvdot
