#pragma once
// The LiDAR points of the last `integration_s` seconds, clustered together: a 20 Hz scan
// holds half the points of a 10 Hz one, and DBSCAN's core points, the structure check's
// top band and the whole boxes were tuned on 0.1 s of a Mid-360 (20k points). Clustering
// a 20 Hz scan with the one before it gives them the same density at every rate; a moving
// robot's earlier points are in the world frame already (each scan went there with its own
// pose), and a walker moves 5 cm in the 0.05 s between them, less than a sweep smears.
#include <deque>

#include "lvdot/core/cloud.hpp"

namespace lvdot {

class ScanWindow {
 public:
  // Adds the filtered world points of the scan at `stamp` (a clock that never runs
  // backwards) and returns them with those of the earlier scans that fall inside the
  // window: a scan `age` seconds older counts while age < integration_s − 0.45 of the scan
  // period, so that at 10 Hz a 0.1 s window holds one scan whatever the stamps' jitter, at
  // 20 Hz two, at 30 Hz three. integration_s <= 0: the scan alone.
  // `returns`: the scan's finite returns before any filter (its density, returns()).
  const Cloud& add(double stamp, Cloud points, double integration_s, std::size_t returns = 0);
  // The finite returns of the scans in the window: what the sensor measured in it.
  std::size_t returns() const;
  void clear() {
    scans_.clear();
    merged_.clear();
  }

 private:
  static constexpr std::size_t kMaxScans = 16;  // 0.1 s at 160 Hz
  struct Scan {
    double stamp;
    Cloud points;
    std::size_t returns;
  };
  std::deque<Scan> scans_;  // newest last
  Cloud merged_;
};

}  // namespace lvdot
