// Stamps, CameraInfo ↔ PinholeCamera, Odometry / PoseStamped ↔ OdometryMsg.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lvdot_ros/camera_info.hpp"
#include "lvdot_ros/odometry.hpp"

using namespace lvdot;
using namespace lvdot::ros1;

TEST(RosStamp, DoubleStampsSurviveExactly) {
  for (double t : {1700000000.0, 1700000000.0333333333, 1700000012.345, 0.5, 4294967294.999999})
    EXPECT_EQ(toSeconds(toRosTime(t)), t) << t;
  const ros::Time t = toRosTime(1700000000.25);
  EXPECT_EQ(t.sec, 1700000000u);
  EXPECT_EQ(t.nsec, 250000000u);
  EXPECT_EQ(toSeconds(ros::Time(3, 5)), 3.000000005);
  // A fraction that rounds up to a whole second carries into sec.
  const ros::Time carry = toRosTime(std::nextafter(2.0, 0.0));
  EXPECT_EQ(carry.sec, 2u);
  EXPECT_EQ(carry.nsec, 0u);
}

TEST(RosStamp, InvalidStampsAreRejected) {
  EXPECT_THROW(toRosTime(-0.1), ConversionError);
  EXPECT_THROW(toRosTime(std::numeric_limits<double>::quiet_NaN()), ConversionError);
  EXPECT_THROW(toRosTime(5e9), ConversionError);
}

TEST(RosCameraInfo, RoundTrip) {
  const PinholeCamera cam{337.2, 432.9, 320.5, 239.5, 640, 480};
  const msg::CameraInfo info = toCameraInfo(cam, 1700000000.1, "camera_depth_optical_frame");
  EXPECT_EQ(info.K[0], 337.2);
  EXPECT_EQ(info.K[5], 239.5);
  EXPECT_EQ(info.P[5], 432.9);
  EXPECT_EQ(info.K[8], 1.0);
  EXPECT_EQ(info.header.frame_id, "camera_depth_optical_frame");
  const PinholeCamera back = toCamera(info, "/camera/depth/camera_info");
  EXPECT_EQ(back.fx, cam.fx);
  EXPECT_EQ(back.fy, cam.fy);
  EXPECT_EQ(back.cx, cam.cx);
  EXPECT_EQ(back.cy, cam.cy);
  EXPECT_EQ(back.width, 640);
  EXPECT_EQ(back.height, 480);
}

TEST(RosCameraInfo, FallsBackToPAndRejectsInvalid) {
  msg::CameraInfo info;
  info.width = 320;
  info.height = 240;
  info.P = {300, 0, 160, 0, 0, 310, 120, 0, 0, 0, 1, 0};  // K left zero
  const PinholeCamera cam = toCamera(info, "/c");
  EXPECT_EQ(cam.fx, 300.0);
  EXPECT_EQ(cam.fy, 310.0);
  EXPECT_EQ(cam.cx, 160.0);
  EXPECT_EQ(cam.cy, 120.0);
  info.width = 0;
  try {
    toCamera(info, "/camera/color/camera_info");
    FAIL();
  } catch (const ConversionError& e) {
    EXPECT_NE(std::string(e.what()).find("/camera/color/camera_info"), std::string::npos);
  }
  info.width = 320;
  info.P[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(toCamera(info, "/c"), ConversionError);
}

TEST(RosOdometry, RoundTripThroughOdometry) {
  OdometryMsg odom;
  odom.stamp = 1700000000.01;
  odom.pose =
      makePose(Eigen::Vector3d(1, -2, 0.5),
               Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())));
  const msg::Odometry m = toOdometryMessage(odom, "map", "base_link");
  EXPECT_EQ(m.header.frame_id, "map");
  EXPECT_EQ(m.child_frame_id, "base_link");
  EXPECT_EQ(m.pose.pose.position.y, -2.0);
  const OdometryMsg back = toOdometry(m, "/odom");
  EXPECT_EQ(back.stamp, odom.stamp);
  EXPECT_TRUE(back.pose.isApprox(odom.pose, 1e-12));
}

TEST(RosOdometry, PoseStampedNormalisesTheQuaternion) {
  msg::PoseStamped p;
  p.header.stamp = ros::Time(10, 0);
  p.pose.position.x = 3;
  // Yaw 90° scaled by 2: (w, z) = (√2, √2).
  p.pose.orientation.w = std::sqrt(2.0);
  p.pose.orientation.z = std::sqrt(2.0);
  const OdometryMsg o = toOdometry(p, "/pose");
  EXPECT_EQ(o.stamp, 10.0);
  const Eigen::Vector3d x = o.pose.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x.x(), 0.0, 1e-12);
  EXPECT_NEAR(x.y(), 1.0, 1e-12);
  EXPECT_NEAR(o.pose.linear().determinant(), 1.0, 1e-12);
  EXPECT_EQ(o.pose.translation().x(), 3.0);
}

TEST(RosOdometry, RejectsZeroQuaternionAndNaNPosition) {
  msg::Odometry m;
  m.pose.pose.orientation.w = 0.0;
  try {
    toOdometry(m, "/odom");
    FAIL();
  } catch (const ConversionError& e) {
    EXPECT_NE(std::string(e.what()).find("/odom"), std::string::npos);
  }
  m.pose.pose.orientation.w = 1.0;
  m.pose.pose.position.z = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(toOdometry(m, "/odom"), ConversionError);
}
