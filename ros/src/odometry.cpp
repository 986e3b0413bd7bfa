#include "lvdot_ros/odometry.hpp"

#include <cmath>

namespace lvdot::ros1 {

namespace {

using PoseMsg = geometry_msgs::Pose_<msg::A>;

Pose toPose(const PoseMsg& p, const std::string& type, const std::string& topic) {
  const Eigen::Vector3d t(p.position.x, p.position.y, p.position.z);
  Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  const double norm = q.norm();
  if (!t.allFinite() || !std::isfinite(norm) || norm < 1e-9)
    throw ConversionError(type + " on " + topic +
                          ": non-finite position or zero/non-finite orientation quaternion");
  q.coeffs() /= norm;
  return makePose(t, q);
}

}  // namespace

OdometryMsg toOdometry(const msg::Odometry& odom, const std::string& topic) {
  return {toSeconds(odom.header.stamp), toPose(odom.pose.pose, "Odometry", topic)};
}

OdometryMsg toOdometry(const msg::PoseStamped& pose, const std::string& topic) {
  return {toSeconds(pose.header.stamp), toPose(pose.pose, "PoseStamped", topic)};
}

msg::Odometry toOdometryMessage(const OdometryMsg& odom, const std::string& world_frame,
                                const std::string& body_frame) {
  msg::Odometry out;
  out.header.stamp = toRosTime(odom.stamp, "odometry stamp");
  out.header.frame_id = toRos(world_frame);
  out.child_frame_id = toRos(body_frame);
  const Eigen::Vector3d t = odom.pose.translation();
  const Eigen::Quaterniond q(odom.pose.rotation());
  out.pose.pose.position.x = t.x();
  out.pose.pose.position.y = t.y();
  out.pose.pose.position.z = t.z();
  out.pose.pose.orientation.w = q.w();
  out.pose.pose.orientation.x = q.x();
  out.pose.pose.orientation.y = q.y();
  out.pose.pose.orientation.z = q.z();
  return out;
}

}  // namespace lvdot::ros1
