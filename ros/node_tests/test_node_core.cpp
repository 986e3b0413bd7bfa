#include <gtest/gtest.h>

#include "node_core.hpp"

namespace lvdot::ros1 {
namespace {

OdometryMsg odom(double stamp) {
  OdometryMsg m;
  m.stamp = stamp;
  return m;
}

TEST(NodeCore, HoldsTheFirstMessagesUntilStartWaitWithoutStaticTransforms) {
  NodeOptions o;
  o.mode = Mode::kLidar;
  o.start_wait = 0.5;
  NodeCore core(o);
  const double t0 = 1700000000.0;
  for (double dt : {0.0, 0.2, 0.1, 0.3}) core.push(odom(t0 + dt));
  EXPECT_FALSE(core.started());  // no /tf_static yet, and 0.3 s of stamps
  core.push(odom(t0 + 0.6));
  ASSERT_TRUE(core.started());
  // All five went in, in arrival order: t0 + 0.1 after t0 + 0.2 is out of its stream's order.
  EXPECT_EQ(core.pipeline()->counters().odometry, 5);
  EXPECT_EQ(core.pipeline()->counters().odometry_rejected, 1);
  EXPECT_EQ(core.late(), 1);
}

TEST(NodeCore, StartsAtOnceWhenTheRigIsKnown) {
  NodeOptions o;
  o.mode = Mode::kLidar;
  NodeCore core(o);
  core.addStatic("base_link", "lidar", Pose::Identity());
  core.push(odom(1700000000.0));
  EXPECT_TRUE(core.started());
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
  EXPECT_EQ(core.rig().body_from_lidar.translation(), Eigen::Vector3d(0.0, 0.0, 0.3));
  // No depth frame name: its extrinsics stay the configured ones, and a note says so.
  EXPECT_TRUE(core.rig().cameras[0].body_from_depth.isApprox(
      RigConfig{}.toRig().cameras[0].body_from_depth));
  EXPECT_FALSE(core.notes().empty());
}

TEST(NodeCore, FlushWithoutInputGivesNothing) {
  NodeCore core(NodeOptions{});
  EXPECT_TRUE(core.flush().empty());
  EXPECT_FALSE(core.started());
}

}  // namespace
}  // namespace lvdot::ros1
