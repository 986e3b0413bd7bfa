#include "service_query.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot::ros1 {

std::vector<Obstacle> dynamicWithin(const ObstacleFrame& frame, const Eigen::Vector3d& position,
                                    double range) {
  std::vector<std::pair<double, Obstacle>> near;
  if (!(range >= 0.0) || !position.allFinite()) return {};
  for (const Obstacle& o : frame.obstacles) {
    if (!o.dynamic) continue;
    const double d = (o.box.center - position).norm();
    if (d <= range) near.emplace_back(d, o);  // a NaN centre compares false: skipped
  }
  std::stable_sort(near.begin(), near.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second.id < b.second.id;
  });
  std::vector<Obstacle> out;
  out.reserve(near.size());
  for (auto& [d, o] : near) out.push_back(std::move(o));
  return out;
}

}  // namespace lvdot::ros1
