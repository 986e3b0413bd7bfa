#include "lvdot/lidar/scan_window.hpp"

#include <algorithm>

namespace lvdot {

const Cloud& ScanWindow::add(double stamp, Cloud points, double integration_s,
                             std::size_t returns) {
  // A stamp that goes back (a restarted recording) starts the window again.
  if (!scans_.empty() && !(stamp > scans_.back().stamp)) scans_.clear();
  const double period = scans_.empty() ? 0.0 : stamp - scans_.back().stamp;
  const double reach = integration_s - 0.45 * period;
  while (!scans_.empty() && (scans_.size() >= kMaxScans || !(stamp - scans_.front().stamp < reach)))
    scans_.pop_front();
  scans_.push_back({stamp, std::move(points), returns});
  merged_.clear();
  for (const Scan& s : scans_) merged_.insert(merged_.end(), s.points.begin(), s.points.end());
  return merged_;
}

std::size_t ScanWindow::returns() const {
  std::size_t n = 0;
  for (const Scan& s : scans_) n += s.returns;
  return n;
}

}  // namespace lvdot
