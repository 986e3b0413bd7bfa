// The node's rig with two cameras: frames, intrinsics and static transforms told per camera
// land in that camera, and facts for a camera the configuration does not have are ignored.
#include <gtest/gtest.h>

#include "../tests/camera_expect.hpp"
#include "node_core.hpp"

namespace lvdot::ros1 {
namespace {

using test::expectSameCamera;

constexpr double kT0 = 1700000000.0;

OdometryMsg odom(double stamp) {
  OdometryMsg m;
  m.stamp = stamp;
  return m;
}

NodeOptions twoCameras(Mode mode) {
  NodeOptions o;
  o.mode = mode;
  o.config.rig.cameras.resize(2);
  o.config.rig.cameras[1].name = "rear";
  o.config.rig.cameras[1].topics.depth = "/rear/depth/image_rect_raw";
  o.config.rig.cameras[1].topics.color = "/rear/color/image_raw";
  return o;
}

const PinholeCamera kFrontDepth{400.0, 410.0, 320.0, 240.0, 640, 480};
const PinholeCamera kRearDepth{211.5, 212.25, 212.0, 120.5, 424, 240};
const PinholeCamera kRearColor{305.0, 306.0, 160.0, 120.0, 320, 240};
const PinholeCamera kBogus{999.0, 999.0, 5.0, 5.0, 10, 10};

Pose rearMount() {
  Pose p = Pose::Identity();
  p.linear() << 0, 0, -1, 1, 0, 0, 0, -1, 0;  // looking back
  p.translation() = Eigen::Vector3d(-0.12, 0.0, 0.05);
  return p;
}

cv::Mat depthImage(const PinholeCamera& k) {
  return cv::Mat(k.height, k.width, CV_32FC1, cv::Scalar(0.0f));
}

}  // namespace

TEST(NodeCoreMultiCamera, FramesAndIntrinsicsLandInTheirCamera) {
  NodeCore core(twoCameras(Mode::kCamera));
  core.setBodyFrame("base_link");
  core.setFrame(Sensor::kDepth, "/front_depth", 0);
  core.setFrame(Sensor::kDepth, "rear_depth", 1);
  core.setCamera(Sensor::kDepth, kFrontDepth, 0);
  core.setCamera(Sensor::kDepth, kRearDepth, 1);
  core.setCamera(Sensor::kColor, kRearColor, 1);
  core.setCamera(Sensor::kDepth, kBogus, 1);  // the first one counts, per camera
  core.setFrame(Sensor::kDepth, "other", 1);
  Pose front = Pose::Identity();
  front.translation() = Eigen::Vector3d(0.2, 0.01, 0.0);
  core.addStatic(std::string("base_link"), std::string("front_depth"), front);
  core.addStatic(std::string("base_link"), std::string("rear_depth"), rearMount());
  // The rear camera's 424×240 frame goes through the pipeline only with its intrinsics.
  core.push(odom(kT0));
  core.push(DepthFrame{kT0 + 0.03, depthImage(kRearDepth), 1});
  core.push(DepthFrame{kT0 + 0.03, depthImage(kFrontDepth), 0});
  core.push(odom(kT0 + 0.06));
  core.flush();
  ASSERT_TRUE(core.started());
  const SensorRig& rig = core.rig();
  ASSERT_EQ(rig.cameras.size(), 2u);
  const SensorRig configured = twoCameras(Mode::kCamera).config.rig.toRig();
  expectSameCamera(rig.cameras[0].depth, kFrontDepth, "front depth");
  expectSameCamera(rig.cameras[1].depth, kRearDepth, "rear depth");
  expectSameCamera(rig.cameras[1].color, kRearColor, "rear color");
  expectSameCamera(rig.cameras[0].color, configured.cameras[0].color, "front color");
  EXPECT_TRUE(rig.cameras[0].body_from_depth.isApprox(front, 1e-12));
  EXPECT_TRUE(rig.cameras[1].body_from_depth.isApprox(rearMount(), 1e-12));
  // No color image, no det2d: the color mounts stay the configured ones.
  EXPECT_EQ(rig.cameras[1].body_from_color.matrix(),
            configured.cameras[1].body_from_color.matrix());
  const PipelineCounters& c = core.pipeline()->counters();
  EXPECT_EQ(c.depth_frames, 2);
  EXPECT_EQ(c.depth_processed, 2);
}

TEST(NodeCoreMultiCamera, CameraOutOfRangeIsIgnored) {
  NodeCore core(twoCameras(Mode::kCamera));
  // First, so that facts mapped onto a real camera would count as its first ones.
  for (const int camera : {2, -1, 1000}) {
    core.setFrame(Sensor::kDepth, "bogus_depth", camera);
    core.setFrame(Sensor::kColor, "bogus_color", camera);
    core.setCamera(Sensor::kDepth, kBogus, camera);
    core.setCamera(Sensor::kColor, kBogus, camera);
  }
  core.setCamera(Sensor::kLidar, kBogus, 0);  // a LiDAR has no intrinsics
  core.setBodyFrame("base_link");
  core.addStatic(std::string("base_link"), std::string("bogus_depth"), rearMount());
  core.setCamera(Sensor::kDepth, kRearDepth, 1);
  core.push(odom(kT0));
  core.push(DepthFrame{kT0 + 0.03, depthImage(kRearDepth), 1});
  core.push(odom(kT0 + 0.06));
  core.flush();
  ASSERT_TRUE(core.started());
  const SensorRig& rig = core.rig();
  const SensorRig configured = twoCameras(Mode::kCamera).config.rig.toRig();
  ASSERT_EQ(rig.cameras.size(), 2u);
  expectSameCamera(rig.cameras[0].depth, configured.cameras[0].depth, "front depth");
  expectSameCamera(rig.cameras[0].color, configured.cameras[0].color, "front color");
  expectSameCamera(rig.cameras[1].depth, kRearDepth, "rear depth");
  expectSameCamera(rig.cameras[1].color, configured.cameras[1].color, "rear color");
  for (std::size_t i = 0; i < 2; ++i)  // no frame name reached a camera
    EXPECT_EQ(rig.cameras[i].body_from_depth.matrix(),
              configured.cameras[i].body_from_depth.matrix());
  // The rear frame reached the pipeline; with no front (primary) frame to tick on, no tick
  // took it.
  EXPECT_EQ(core.pipeline()->counters().depth_frames, 1);
  EXPECT_EQ(core.pipeline()->sync().depth.unused, 1);
}

}  // namespace lvdot::ros1
