#include "lvdot/pipeline/mode.hpp"

#include <stdexcept>

namespace lvdot {

Mode parseMode(const std::string& name) {
  if (name == "lidar") return Mode::kLidar;
  if (name == "camera") return Mode::kCamera;
  if (name == "fused") return Mode::kFused;
  throw std::invalid_argument("unknown mode '" + name + "' (expected lidar, camera or fused)");
}

std::string toString(Mode mode) {
  switch (mode) {
    case Mode::kLidar:
      return "lidar";
    case Mode::kCamera:
      return "camera";
    case Mode::kFused:
      return "fused";
  }
  return "?";
}

}  // namespace lvdot
