#pragma once
// Per-point capture times of LiDAR drivers' messages: what the fields mean.
#include <string>

namespace lvdot::ros1 {

struct PointTimeOptions {
  std::string field;          // the time field's name; "" = recognise common drivers'
  bool stamp_at_end = false;  // relative times: the header stamp marks the sweep's end
};

}  // namespace lvdot::ros1
