// Keys described twice that are one setting now: the old keys load as the new one, with
// one warning each naming it, and a file cannot give the same setting two values.
#include <gtest/gtest.h>

#include "config_error_of.hpp"
#include "lvdot/io/config_yaml.hpp"

using namespace lvdot;

namespace {

std::string errorOf(const std::string& yaml) {
  return configErrorOf(yaml);
}

}  // namespace

TEST(ConfigDeprecated, LidarFovIsOneRigSetting) {
  const Config c =
      parseConfig("rig:\n  lidar_fov: {min_elevation_deg: -15, max_elevation_deg: 15}\n");
  EXPECT_EQ(c.rig.lidar_fov.min_elevation_deg, -15.0);
  EXPECT_EQ(c.rig.lidar_fov.max_elevation_deg, 15.0);
  EXPECT_TRUE(c.lidar.keep_fov_cut);
  EXPECT_NE(dumpConfig(c).find("lidar_fov:"), std::string::npos);
  EXPECT_EQ(dumpConfig(c).find("lidar_min_elevation_deg"), std::string::npos);
  EXPECT_EQ(errorOf("rig: {lidar_fov: {min_elevation_deg: 20, max_elevation_deg: 10}}\n"),
            "rig.lidar_fov.min_elevation_deg | test.yaml: rig.lidar_fov.min_elevation_deg: must "
            "be less than rig.lidar_fov.max_elevation_deg");
}

TEST(ConfigDeprecated, OldElevationKeysLoadAsTheFovWithOneWarningEach) {
  std::vector<std::string> warnings;
  const Config c = parseConfig(
      "lidar: {min_elevation_deg: -15}\n"
      "fusion: {lidar_min_elevation_deg: -15, lidar_max_elevation_deg: 15, iou_threshold: 0.2}\n",
      "old.yaml", &warnings);
  EXPECT_EQ(c.rig.lidar_fov.min_elevation_deg, -15.0);
  EXPECT_EQ(c.rig.lidar_fov.max_elevation_deg, 15.0);
  EXPECT_EQ(c.fusion.iou_threshold, 0.2);  // the section's other keys still load
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_EQ(warnings[0].rfind("old.yaml: lidar.min_elevation_deg is deprecated: read as "
                              "rig.lidar_fov.min_elevation_deg",
                              0),
            0u)
      << warnings[0];
  EXPECT_NE(warnings[1].find("fusion.lidar_min_elevation_deg is deprecated: read as "
                             "rig.lidar_fov.min_elevation_deg"),
            std::string::npos);
  EXPECT_NE(warnings[2].find("fusion.lidar_max_elevation_deg is deprecated: read as "
                             "rig.lidar_fov.max_elevation_deg"),
            std::string::npos);
}

TEST(ConfigDeprecated, OldLidarOffValueIsKeepFovCutFalse) {
  std::vector<std::string> warnings;
  const Config c = parseConfig("lidar: {min_elevation_deg: -90}\n", "old.yaml", &warnings);
  EXPECT_FALSE(c.lidar.keep_fov_cut);
  EXPECT_EQ(c.rig.lidar_fov.min_elevation_deg, LidarFov{}.min_elevation_deg);  // untouched
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("lidar.keep_fov_cut: false"), std::string::npos) << warnings[0];
}

TEST(ConfigDeprecated, WarningGoesToStderrWhenNotCollected) {
  testing::internal::CaptureStderr();
  parseConfig("fusion: {lidar_max_elevation_deg: 40}\n", "old.yaml");
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err,
            "lvdot: warning: old.yaml: fusion.lidar_max_elevation_deg is deprecated: read as "
            "rig.lidar_fov.max_elevation_deg, the LiDAR's elevation band for the detector and "
            "the fusion alike\n");
}

TEST(ConfigDeprecated, OneSettingCannotGetTwoValues) {
  EXPECT_NE(errorOf("lidar: {min_elevation_deg: -10}\nfusion: {lidar_min_elevation_deg: -7}\n")
                .find("differ"),
            std::string::npos);
  EXPECT_NE(errorOf("fusion: {lidar_max_elevation_deg: 40}\nrig: {lidar_fov: "
                    "{max_elevation_deg: 40}}\n")
                .find("keep only rig.lidar_fov.max_elevation_deg"),
            std::string::npos);
  EXPECT_NE(errorOf("fusion: {lidar_max_elevation_deg: 95}\n").find("out of range"),
            std::string::npos);
}
