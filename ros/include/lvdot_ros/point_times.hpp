#pragma once
// Per-point capture times of LiDAR drivers' messages: what the fields mean.
//
// Times end up absolute, on the header stamp's clock (LidarScan::times). Relative times are
// placed by `stamp_at_end`: start → stamp + t; end → stamp + t − max(t) (the sweep's last
// point at the stamp). Absolute times more than kSameClock from the stamp are on another
// clock (a sensor not synchronised with the recorder): their offsets within the sweep are
// kept and placed at the stamp the same way.
#include <string>
#include <vector>

namespace lvdot::ros1 {

struct PointTimeOptions {
  std::string field;          // the time field's name; "" = recognise common drivers'
  bool stamp_at_end = false;  // relative times: the header stamp marks the sweep's end
  bool enabled = true;        // false: no times are read (LidarScan::times stays empty)
};

// Absolute times within this of the header stamp are taken to share its clock (a sweep
// lasts ~0.1 s; drivers stamp its start or end).
inline constexpr double kSameClock = 1.0;  // s
// Times spanning more than this in one scan are not one sweep: a unit or layout error.
inline constexpr double kMaxSweep = 1.0;  // s

// One scan's raw times (seconds, relative to the stamp or `absolute` on some clock) placed
// on the stamp's clock as described above; non-finite values stay as they are, and a scan
// without a finite time gets none. Throws ConversionError ("`context`: …") when the finite
// times span more than kMaxSweep.
std::vector<double> placeTimes(std::vector<double> raw, bool absolute, double stamp,
                               bool stamp_at_end, const std::string& context);

}  // namespace lvdot::ros1
