#pragma once
// A message read from a bag with the topic it came from, so that an error met later (in
// the pipeline) can name the bag's topic: a camera's /compressed or /compressedDepth
// variant, the pose topic or /tf the body poses were taken from.
#include <string>

#include "lvdot/core/messages.hpp"

namespace lvdot::ros1 {

struct BagMessage {
  SensorMessage message;
  std::string topic;
};

}  // namespace lvdot::ros1
