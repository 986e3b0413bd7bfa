#pragma once
// nav_msgs/Odometry and geometry_msgs/PoseStamped ↔ lvdot::OdometryMsg (body pose in the
// world frame).
#include <string>

#include "lvdot/core/messages.hpp"
#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1 {

// The pose part (twist and covariances are not used). The quaternion is normalised;
// throws ConversionError naming `topic` for a non-finite position or a zero or
// non-finite quaternion.
OdometryMsg toOdometry(const msg::Odometry& odom, const std::string& topic);
OdometryMsg toOdometry(const msg::PoseStamped& pose, const std::string& topic);

// header.frame_id = world_frame, child_frame_id = body_frame, zero twist.
msg::Odometry toOdometryMessage(const OdometryMsg& odom, const std::string& world_frame,
                                const std::string& body_frame);

}  // namespace lvdot::ros1
