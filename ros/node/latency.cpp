#include "latency.hpp"

#include <cstdio>

namespace lvdot::ros1 {

namespace {
msg::KeyValue keyValue(const std::string& key, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  msg::KeyValue kv;
  kv.key = key.c_str();
  kv.value = text;
  return kv;
}
}  // namespace

void LatencyMonitor::add(double seconds) {
  const double ms = 1000.0 * seconds;
  all_.add("stamp to publication", ms);
  recent_ms_.push_back(ms);
  while (recent_ms_.size() > window_) recent_ms_.pop_front();
}

TimingSummary LatencyMonitor::recent() const {
  StageTimings t;
  for (const double ms : recent_ms_) t.add("recent", ms);
  return t.summary("recent");
}

msg::DiagnosticArray LatencyMonitor::diagnostics(double stamp, double target_s, long frames,
                                                 long late) const {
  const TimingSummary r = recent();
  msg::DiagnosticStatus status;
  status.name = "lvdot: latency";
  status.hardware_id = "lvdot_node";
  const bool ok = r.count == 0 || r.p95_ms <= 1000.0 * target_s;
  status.level = ok ? msg::DiagnosticStatus::OK : msg::DiagnosticStatus::WARN;
  status.message = ok ? "stamp to publication within target" : "stamp to publication above target";
  status.values.push_back(keyValue("median_ms", r.median_ms));
  status.values.push_back(keyValue("p95_ms", r.p95_ms));
  status.values.push_back(keyValue("window_frames", static_cast<double>(r.count)));
  status.values.push_back(keyValue("frames_out", static_cast<double>(frames)));
  status.values.push_back(keyValue("messages_dropped_for_stamps", static_cast<double>(late)));
  msg::DiagnosticArray array;
  array.header.stamp = ros::Time(stamp);
  array.status.push_back(std::move(status));
  return array;
}

}  // namespace lvdot::ros1
