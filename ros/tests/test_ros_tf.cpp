// Static tf chains: composition through intermediate frames and common ancestors, leading
// slashes, replacement, cycles; the rig written as a TFMessage and read back.
#include <gtest/gtest.h>

#include <cmath>

#include "lvdot_ros/tf_static.hpp"

using namespace lvdot;
using namespace lvdot::ros1;

namespace {

msg::TransformStamped transform(const std::string& parent, const std::string& child,
                                const Eigen::Vector3d& t, double yaw) {
  msg::TransformStamped m;
  m.header.frame_id = toRos(parent);
  m.child_frame_id = toRos(child);
  m.transform.translation.x = t.x();
  m.transform.translation.y = t.y();
  m.transform.translation.z = t.z();
  m.transform.rotation.w = std::cos(yaw / 2);
  m.transform.rotation.z = std::sin(yaw / 2);
  return m;
}

}  // namespace

TEST(RosTf, ComposesAChainByHand) {
  // base_link → mount: 1 m ahead, turned 90° left; mount → camera: 0.5 m along mount's x.
  msg::TFMessage m;
  m.transforms = {transform("base_link", "mount", {1, 0, 0}, M_PI / 2),
                  transform("/mount", "camera", {0.5, 0, 0.2}, 0.0)};
  StaticTransforms tf;
  tf.add(m);
  const auto pose = tf.lookup("base_link", "camera");
  ASSERT_TRUE(pose);
  // The camera origin: (1, 0, 0) + R(90°)·(0.5, 0, 0.2) = (1, 0.5, 0.2).
  EXPECT_TRUE(pose->translation().isApprox(Eigen::Vector3d(1, 0.5, 0.2), 1e-12));
  // A point 1 m along the camera's x lies at (1, 1.5, 0.2) in the body.
  EXPECT_TRUE((*pose * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1, 1.5, 0.2), 1e-12));
  // The reverse lookup is the inverse.
  const auto back = tf.lookup("camera", "base_link");
  ASSERT_TRUE(back);
  EXPECT_TRUE((*back * *pose).isApprox(Pose::Identity(), 1e-12));
}

TEST(RosTf, SiblingsMeetAtTheirCommonAncestor) {
  StaticTransforms tf;
  tf.add("base_link", "lidar", makePose(0, 0, 0.3, 0.0));
  tf.add("base_link", "camera", makePose(0.2, 0, 0.1, 0.0));
  const auto lidar_from_camera = tf.lookup("lidar", "camera");
  ASSERT_TRUE(lidar_from_camera);
  EXPECT_TRUE(lidar_from_camera->translation().isApprox(Eigen::Vector3d(0.2, 0, -0.2), 1e-12));
  EXPECT_TRUE(tf.lookup("base_link", "base_link")->isApprox(Pose::Identity()));
}

TEST(RosTf, UnknownFramesCyclesAndReplacement) {
  StaticTransforms tf;
  tf.add("base_link", "lidar", makePose(0, 0, 0.3, 0.0));
  tf.add("odom", "other", makePose(1, 0, 0, 0.0));
  EXPECT_FALSE(tf.lookup("base_link", "other"));           // two separate trees
  EXPECT_FALSE(tf.lookup("base_link", "camera"));          // unknown frame
  tf.add("base_link", "lidar", makePose(0, 0, 0.5, 0.0));  // a later transform replaces
  EXPECT_DOUBLE_EQ(tf.lookup("base_link", "lidar")->translation().z(), 0.5);
  tf.add("a", "b", Pose::Identity());
  tf.add("b", "a", Pose::Identity());
  EXPECT_FALSE(tf.lookup("a", "lidar"));  // a cycle is connected to nothing, and ends
}

TEST(RosTf, BadTransformsAreRejectedByName) {
  msg::TFMessage m;
  m.transforms = {transform("base_link", "ok", {0, 0, 1}, 0.0),
                  transform("base_link", "bad", {0, 0, 0}, 0.0)};
  m.transforms[1].transform.rotation.w = 0.0;
  StaticTransforms tf;
  try {
    tf.add(m, "/tf_static");
    FAIL();
  } catch (const ConversionError& e) {
    EXPECT_NE(std::string(e.what()).find("base_link -> bad"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(tf.lookup("base_link", "ok"));  // the transforms before it are kept
}

TEST(RosTf, RigRoundTripsThroughATFMessage) {
  SensorRig rig;
  rig.cameras.emplace_back();
  rig.body_from_lidar = makePose(0.0, 0.0, 0.1, 0.3);
  rig.cameras[0].body_from_depth.linear() = bodyToOpticalRotation();
  rig.cameras[0].body_from_depth.translation() = Eigen::Vector3d(0.1, 0.02, 0.0);
  rig.cameras[0].body_from_color = rig.cameras[0].body_from_depth;
  rig.cameras[0].body_from_color.translation().y() = -0.03;
  const FrameIds frames;
  const msg::TFMessage m = rigTransforms(rig, frames, 1700000000.0);
  ASSERT_EQ(m.transforms.size(), 3u);
  EXPECT_EQ(m.transforms[0].header.stamp, ros::Time(1700000000, 0));
  StaticTransforms tf;
  tf.add(m);
  EXPECT_TRUE(tf.lookup("base_link", frames.lidar)->isApprox(rig.body_from_lidar, 1e-12));
  EXPECT_TRUE(tf.lookup("base_link", frames.cameras[0].depth)
                  ->isApprox(rig.cameras[0].body_from_depth, 1e-12));
  EXPECT_TRUE(tf.lookup("base_link", frames.cameras[0].color)
                  ->isApprox(rig.cameras[0].body_from_color, 1e-12));
  // Depth and color may share a frame only when they share the pose.
  FrameIds shared;
  shared.cameras[0].color = shared.cameras[0].depth;
  EXPECT_THROW(rigTransforms(rig, shared, 1.0), ConversionError);
  rig.cameras[0].body_from_color = rig.cameras[0].body_from_depth;
  EXPECT_EQ(rigTransforms(rig, shared, 1.0).transforms.size(), 2u);
}
