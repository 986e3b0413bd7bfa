#pragma once
// Stamped sensor messages as they arrive from a bag, a live node or the simulator.
#include <variant>

#include "lvdot/core/pose.hpp"
#include "lvdot/core/types.hpp"

namespace lvdot {

// Body pose in the world frame (odometry or a pose topic).
struct OdometryMsg {
  double stamp = 0.0;
  Pose pose = Pose::Identity();
};

using SensorMessage = std::variant<OdometryMsg, LidarScan, DepthFrame, ColorImage, Detections2D>;

double stampOf(const SensorMessage& msg);

}  // namespace lvdot
