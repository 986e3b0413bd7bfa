#pragma once
// The message types of lvdot's results, usable from C++20: lvdot_msgs (generated into the
// build tree by cmake/ros_node.cmake) and visualization_msgs, instantiated with
// lvdot::ros1::Allocator as in lvdot_ros/msgs.hpp. Never use the generated typedefs
// (lvdot_msgs::ObstacleArray …). Shared by the node and `lvdot run --record`.
#include <lvdot_msgs/Obstacle.h>
#include <lvdot_msgs/ObstacleArray.h>
#include <visualization_msgs/MarkerArray.h>

#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1::msg {
using PathPoint = lvdot_msgs::PathPoint_<A>;
using Obstacle = lvdot_msgs::Obstacle_<A>;
using ObstacleArray = lvdot_msgs::ObstacleArray_<A>;
using Marker = visualization_msgs::Marker_<A>;
using MarkerArray = visualization_msgs::MarkerArray_<A>;
}  // namespace lvdot::ros1::msg
