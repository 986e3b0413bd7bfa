#pragma once
// The node's latency, stamp to publication: each output frame's age when it is published
// (the ROS clock — under `rosbag play --clock` the bag's — minus the frame's stamp), over
// the whole run and over a recent window for the diagnostics topic.
#include <cstddef>
#include <deque>
#include <string>

#include "lvdot/core/timing.hpp"
#include "node_msgs.hpp"

namespace lvdot::ros1 {

class LatencyMonitor {
 public:
  explicit LatencyMonitor(std::size_t window = 200) : window_(window) {}

  void add(double seconds);
  TimingSummary whole() const { return all_.summary("stamp to publication"); }
  TimingSummary recent() const;  // the last `window` frames

  // A /diagnostics status: OK while the recent p95 is within `target_s`, WARN above it.
  msg::DiagnosticArray diagnostics(double stamp, double target_s, long frames, long late) const;

 private:
  std::size_t window_;
  std::deque<double> recent_ms_;
  StageTimings all_;
};

}  // namespace lvdot::ros1
