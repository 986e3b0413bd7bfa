#include <gtest/gtest.h>

#include "node_core.hpp"

namespace lvdot::ros1 {
namespace {

OdometryMsg odom(double stamp) {
  OdometryMsg m;
  m.stamp = stamp;
  return m;
}

TEST(NodeCore, PutsMessagesWithinTheWindowIntoStampOrder) {
  NodeOptions o;
  o.mode = Mode::kLidar;
  o.reorder_window = 0.5;
  NodeCore core(o);
  const double t0 = 1700000000.0;
  for (double dt : {0.0, 0.2, 0.1, 0.3}) core.push(odom(t0 + dt));
  EXPECT_FALSE(core.started());  // nothing held for 0.5 s of stamps yet
  // Releases t0 only: t0+0.1 came when the stamps had reached t0+0.2, so it waits till t0+0.7.
  core.push(odom(t0 + 0.6));
  ASSERT_TRUE(core.started());
  EXPECT_EQ(core.pipeline()->counters().odometry, 1);
  core.push(odom(t0 - 0.1));  // older than the released stamp: late, dropped
  EXPECT_EQ(core.late(), 1);
  core.flush();
  EXPECT_EQ(core.pipeline()->counters().odometry, 5);
  EXPECT_EQ(core.pipeline()->counters().odometry_rejected, 0);  // all in order
}

TEST(NodeCore, RigFromCameraInfoAndStaticTransforms) {
  NodeOptions o;
  NodeCore core(o);
  PinholeCamera depth;
  depth.fx = 400;
  depth.fy = 410;
  depth.cx = 320;
  depth.cy = 240;
  depth.width = 640;
  depth.height = 480;
  core.setCamera(Sensor::kDepth, depth);
  PinholeCamera other = depth;
  other.fx = 999;
  core.setCamera(Sensor::kDepth, other);  // the first one counts
  core.setBodyFrame("/base_link");
  core.setFrame(Sensor::kLidar, "livox_frame");
  Pose lidar = Pose::Identity();
  lidar.translation() = Eigen::Vector3d(0.0, 0.0, 0.3);
  core.addStatic(std::string("base_link"), std::string("livox_frame"), lidar);
  core.push(odom(1700000000.0));
  core.flush();
  ASSERT_TRUE(core.started());
  EXPECT_EQ(core.rig().cameras[0].depth.fx, 400);
  EXPECT_EQ(core.rig().cameras[0].depth.fy, 410);
  EXPECT_EQ(core.rig().body_to_lidar.translation(), Eigen::Vector3d(0.0, 0.0, 0.3));
  // No depth frame name: its extrinsics stay the configured ones, and a note says so.
  EXPECT_TRUE(
      core.rig().cameras[0].body_to_depth.isApprox(RigConfig{}.toRig().cameras[0].body_to_depth));
  EXPECT_FALSE(core.notes().empty());
}

TEST(NodeCore, FlushWithoutInputGivesNothing) {
  NodeCore core(NodeOptions{});
  EXPECT_TRUE(core.flush().empty());
  EXPECT_FALSE(core.started());
}

}  // namespace
}  // namespace lvdot::ros1
