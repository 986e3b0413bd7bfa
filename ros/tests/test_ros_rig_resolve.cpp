// resolveRig, the rules the bag reader and the node share: what the topics told, else the
// configuration, each fallback said.
#include <gtest/gtest.h>

#include "lvdot_ros/rig_resolve.hpp"

namespace lvdot::ros1 {
namespace {

Pose at(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

bool mentions(const std::vector<std::string>& lines, const std::string& part) {
  for (const std::string& line : lines)
    if (line.find(part) != std::string::npos) return true;
  return false;
}

TEST(RigResolve, TopicsFirstTheConfigurationForTheRest) {
  const RigConfig config;
  StaticTransforms tf;
  tf.add("base_link", "livox_frame", at(0, 0, 0.3));
  tf.add("base_link", "camera_link", at(0.2, 0, 0));
  tf.add("camera_link", "depth_optical", at(0, 0.01, 0));
  SeenRig seen;
  seen.lidar_frame = "livox_frame";
  SeenCamera& camera = seen.cameras.emplace_back();
  camera.depth_frame = "depth_optical";
  camera.color_frame = "elsewhere";  // not in the tree
  PinholeCamera depth = config.toRig().cameras[0].depth;
  depth.fx = 400;
  camera.depth = depth;

  const ResolvedRig r = resolveRig(config, seen, tf);
  ASSERT_EQ(r.rig.cameras.size(), 1u);
  EXPECT_EQ(r.rig.body_from_lidar.translation(), Eigen::Vector3d(0, 0, 0.3));
  EXPECT_TRUE(
      r.rig.cameras[0].body_from_depth.translation().isApprox(Eigen::Vector3d(0.2, 0.01, 0)));
  EXPECT_EQ(r.rig.cameras[0].depth.fx, 400);
  // No color camera_info and no chain to its frame: the configured intrinsics and mount.
  const CameraRig configured = config.toRig().cameras[0];
  EXPECT_EQ(r.rig.cameras[0].color.fx, configured.color.fx);
  EXPECT_TRUE(r.rig.cameras[0].body_from_color.isApprox(configured.body_from_color));
  EXPECT_TRUE(r.sources.lidar_extrinsics);
  EXPECT_TRUE(r.sources.cameras[0].depth_extrinsics);
  EXPECT_TRUE(r.sources.cameras[0].depth_intrinsics);
  EXPECT_FALSE(r.sources.cameras[0].color_extrinsics);
  EXPECT_FALSE(r.sources.cameras[0].color_intrinsics);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(mentions(r.warnings,
                       "front color camera: no chain of static transforms from "
                       "'base_link' to 'elsewhere'"));
  EXPECT_TRUE(r.notes.empty());
}

TEST(RigResolve, WithoutFramesOrTransformsTheConfiguredMountsAreNoted) {
  const RigConfig config;
  SeenRig seen;
  seen.lidar_frame = "livox_frame";
  seen.cameras.emplace_back().color_used = false;  // e.g. no color stream
  const ResolvedRig r = resolveRig(config, seen, StaticTransforms{});
  EXPECT_TRUE(r.rig.body_from_lidar.isApprox(config.toRig().body_from_lidar));
  EXPECT_FALSE(r.sources.lidar_extrinsics);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_TRUE(mentions(r.notes, "LiDAR extrinsics from the configuration (no static transforms)"));
  EXPECT_TRUE(mentions(r.notes, "front depth camera extrinsics from the configuration (no frame"));
  EXPECT_FALSE(mentions(r.notes, "color camera"));  // not used: nothing to say
}

}  // namespace
}  // namespace lvdot::ros1
