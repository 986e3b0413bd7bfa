#include "lvdot/lidar/deskew.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace lvdot {

namespace {

constexpr std::size_t kMaxCells = 20000;

// The rigid motion from the LiDAR frame at one time to the frame at the stamp, as floats
// (the points' type).
struct Motion {
  Eigen::Matrix3f r;
  Eigen::Vector3f t;
  bool known = false;
};

// Lazily filled motions on the time grid.
class MotionGrid {
 public:
  MotionGrid(double t0, double t1, const Pose& lidar_from_world, const LidarPoseAt& pose_at)
      : t0_(t0), lidar_from_world_(lidar_from_world), pose_at_(pose_at) {
    step_ = std::max(kDeskewStep, (t1 - t0) / static_cast<double>(kMaxCells - 1));
    cells_.resize(static_cast<std::size_t>((t1 - t0) / step_) + 1);
    filled_.assign(cells_.size(), false);
  }

  const Motion& at(double t) {
    const auto i = std::min(cells_.size() - 1, static_cast<std::size_t>((t - t0_) / step_));
    if (!filled_[i]) {
      filled_[i] = true;
      const auto world_from_lidar = pose_at_(t0_ + (static_cast<double>(i) + 0.5) * step_);
      if (world_from_lidar) {
        const Pose stamp_from_t = lidar_from_world_ * *world_from_lidar;
        cells_[i] = {stamp_from_t.linear().cast<float>(), stamp_from_t.translation().cast<float>(),
                     true};
      }
    }
    return cells_[i];
  }

 private:
  double t0_, step_ = kDeskewStep;
  Pose lidar_from_world_;
  const LidarPoseAt& pose_at_;
  std::vector<Motion> cells_;
  std::vector<bool> filled_;
};

}  // namespace

LidarScan deskewScan(const LidarScan& scan, const Pose& world_from_lidar,
                     const LidarPoseAt& pose_at, DeskewCounters* counters) {
  DeskewCounters local;
  DeskewCounters& c = counters ? *counters : local;
  ++c.scans;
  c.points += static_cast<long>(scan.points.size());
  if (scan.times.size() != scan.points.size()) {
    c.fallback_points += static_cast<long>(scan.points.size());
    return scan;
  }
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const double t : scan.times) {
    if (!std::isfinite(t)) continue;
    t0 = std::min(t0, t);
    t1 = std::max(t1, t);
  }
  LidarScan out = scan;
  if (!(t0 <= t1)) {
    c.fallback_points += static_cast<long>(scan.points.size());
    return out;
  }
  MotionGrid grid(t0, t1, world_from_lidar.inverse(), pose_at);
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    const double t = scan.times[i];
    const Motion* m = std::isfinite(t) ? &grid.at(t) : nullptr;
    if (!m || !m->known) {
      ++c.fallback_points;
      continue;
    }
    out.points[i] = m->r * scan.points[i] + m->t;
  }
  return out;
}

}  // namespace lvdot
