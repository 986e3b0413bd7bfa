#pragma once
// Obstacles carried forward to a later stamp on their own motion: the output between two
// tracker updates (a camera-rate tick between LiDAR scans).
#include "lvdot/core/types.hpp"

namespace lvdot {

// `frame` moved to `stamp` (constant acceleration over stamp - frame.stamp, which is
// clamped to [0, max_dt]); ids, sizes and labels unchanged.
ObstacleFrame extrapolate(const ObstacleFrame& frame, double stamp, double max_dt = 0.2);

}  // namespace lvdot
