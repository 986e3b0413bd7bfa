#pragma once
// Which sensors a run uses: the LiDAR alone, the RGB-D camera(s) alone, or both fused.
#include <string>

namespace lvdot {

enum class Mode { kLidar, kCamera, kFused };
// "lidar", "camera", "fused"; throws std::invalid_argument for anything else.
Mode parseMode(const std::string& name);
std::string toString(Mode mode);

}  // namespace lvdot
