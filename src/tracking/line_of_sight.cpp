#include "lvdot/tracking/line_of_sight.hpp"

#include <algorithm>

namespace lvdot {

bool hiddenBehind(const Eigen::Vector3d& origin, const Box3& target,
                  const std::vector<Box3>& occluders, double margin) {
  const Eigen::Vector2d ray = (target.center - origin).head<2>();
  const double range = ray.norm();
  if (range < 1e-9) return false;
  const Eigen::Vector2d dir = ray / range;
  for (const Box3& q : occluders) {
    const Eigen::Vector2d rel = (q.center - origin).head<2>();
    const double along = rel.dot(dir);
    if (along <= 0.0 || along >= range - margin) continue;  // behind the sensor or the target
    const double across = std::abs(rel.x() * dir.y() - rel.y() * dir.x());
    if (across < 0.5 * std::max(q.size.x(), q.size.y()) + margin) return true;
  }
  return false;
}

}  // namespace lvdot
