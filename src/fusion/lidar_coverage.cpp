#include "lvdot/fusion/lidar_coverage.hpp"

#include <algorithm>
#include <cmath>

#include "lvdot/core/beam_edge.hpp"

namespace lvdot {

bool LidarCoverage::covers(const Box3& box) const {
  if (!std::isfinite(box.center.sum()) || !std::isfinite(box.size.sum())) return false;
  // The nearest horizontal distance of the box's footprint to the LiDAR: its beams reach
  // the near face first.
  const Eigen::Vector3d lo = box.min(), hi = box.max();
  const Eigen::Vector2d near(std::clamp(origin.x(), lo.x(), hi.x()),
                             std::clamp(origin.y(), lo.y(), hi.y()));
  const double range = (near - origin.head<2>()).norm();
  if (range < min_range || range > max_range) return false;
  // At the near face the beam band spans [z_lo, z_hi] in height.
  const double z_lo = beamEdgeHeight(origin, world_from_lidar, near, fov.min_elevation_deg);
  const double z_hi = beamEdgeHeight(origin, world_from_lidar, near, fov.max_elevation_deg);
  const double seen = std::min(hi.z(), z_hi) - std::max(lo.z(), z_lo);
  return seen >= std::min(min_visible_height, box.size.z());
}

}  // namespace lvdot
