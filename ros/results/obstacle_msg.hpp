#pragma once
// lvdot::ObstacleFrame ↔ lvdot_msgs/ObstacleArray (docs/formats.md §4 as a message).
#include "lvdot/core/types.hpp"
#include "result_msgs.hpp"

namespace lvdot::ros1 {

msg::Obstacle toObstacleMsg(const Obstacle& obstacle);
Obstacle fromObstacleMsg(const msg::Obstacle& obstacle);

// header.stamp from the frame's stamp (ConversionError for a stamp ROS cannot hold),
// header.frame_id from its frame.
msg::ObstacleArray toObstacleArray(const ObstacleFrame& frame);
// The reverse; the stamp comes back bit-identical (see toRosTime).
ObstacleFrame fromObstacleArray(const msg::ObstacleArray& array);

}  // namespace lvdot::ros1
