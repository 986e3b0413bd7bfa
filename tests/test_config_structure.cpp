// The structure settings (height band, structure margin, object size limits, splits) are
// one block shared by the LiDAR, depth DBSCAN and U-depth detectors; their old per-detector
// keys load as that block's, with a warning each, and cannot give one setting two values.
#include <gtest/gtest.h>

#include "config_error_of.hpp"
#include "lvdot/io/config_yaml.hpp"

using namespace lvdot;

namespace {

std::string errorOf(const std::string& yaml) {
  return configErrorOf(yaml);
}

StructureConfig unusual() {
  StructureConfig s;
  s.ground_height = 0.15;
  s.roof_height = 1.9;
  s.top_margin = 0.07;
  s.max_object_size = {2.5, 2.6, 1.8};
  s.min_object_height = 0.25;
  s.split.enabled = false;
  s.split.split_height = 1.1;
  s.split.margin = 0.04;
  s.split.min_points = 6;
  s.group_split.enabled = false;
  s.group_split.min_gap = 0.2;
  s.group_split.max_people = 3;
  return s;
}

template <class C>
void expectStructure(const C& c, const StructureConfig& s) {
  EXPECT_EQ(c.ground_height, s.ground_height);
  EXPECT_EQ(c.roof_height, s.roof_height);
  EXPECT_EQ(c.structure_top_margin, s.top_margin);
  EXPECT_EQ(c.max_object_size, s.max_object_size);
  EXPECT_EQ(c.min_object_height, s.min_object_height);
  EXPECT_EQ(c.split.enabled, s.split.enabled);
  EXPECT_EQ(c.split.split_height, s.split.split_height);
  EXPECT_EQ(c.split.margin, s.split.margin);
  EXPECT_EQ(c.split.min_points, s.split.min_points);
  EXPECT_EQ(c.group_split.enabled, s.group_split.enabled);
  EXPECT_EQ(c.group_split.min_gap, s.group_split.min_gap);
  EXPECT_EQ(c.group_split.max_people, s.group_split.max_people);
}

}  // namespace

TEST(ConfigStructure, DefaultsAreTheDetectorsOwn) {
  // The block replaced three copies with the same defaults: the output did not change.
  const Config c;
  expectStructure(LidarDetectorConfig{}, c.structure);
  expectStructure(DepthDetectorConfig{}, c.structure);
  expectStructure(UDepthConfig{}, c.structure);
}

TEST(ConfigStructure, EverySettingReachesAllThreeDetectors) {
  const StructureConfig s = unusual();
  expectStructure(withStructure(LidarDetectorConfig{}, s), s);
  expectStructure(withStructure(DepthDetectorConfig{}, s), s);
  expectStructure(withStructure(UDepthConfig{}, s), s);
  LidarDetectorConfig lidar;
  lidar.max_points = 1234;  // the rest of a detector's settings stay its own
  EXPECT_EQ(withStructure(lidar, s).max_points, 1234);
}

TEST(ConfigStructure, OneBlockInTheFile) {
  std::vector<std::string> warnings;
  const Config c = parseConfig(
      "structure:\n  ground_height: 0.15\n  top_margin: 0.07\n  max_object_size: [2.5, 2.6, 1.8]\n"
      "  split: {enabled: false}\n  group_split: {max_people: 3}\n",
      "new.yaml", &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(c.structure.ground_height, 0.15);
  EXPECT_EQ(c.structure.top_margin, 0.07);
  EXPECT_EQ(c.structure.max_object_size, Eigen::Vector3d(2.5, 2.6, 1.8));
  EXPECT_FALSE(c.structure.split.enabled);
  EXPECT_EQ(c.structure.group_split.max_people, 3);
  EXPECT_EQ(c.structure.roof_height, 2.0);
  EXPECT_NE(errorOf("structure: {ground_height: 2.0}\n").find("structure.ground_height | "),
            std::string::npos);
}

TEST(ConfigStructure, OldKeysLoadAsTheBlockWithOneWarningEach) {
  std::vector<std::string> warnings;
  const Config c = parseConfig(
      "lidar: {ground_height: 0.15, structure_top_margin: 0.07, max_points: 2000}\n"
      "depth: {group_split: {max_people: 3, min_gap: 0.2}}\n"
      "udepth: {split: {enabled: false}, max_object_size: [2.5, 2.6, 1.8]}\n",
      "old.yaml", &warnings);
  EXPECT_EQ(c.structure.ground_height, 0.15);
  EXPECT_EQ(c.structure.top_margin, 0.07);
  EXPECT_EQ(c.lidar.max_points, 2000);
  EXPECT_EQ(c.structure.group_split.max_people, 3);
  EXPECT_EQ(c.structure.group_split.min_gap, 0.2);
  EXPECT_FALSE(c.structure.split.enabled);
  EXPECT_EQ(c.structure.max_object_size, Eigen::Vector3d(2.5, 2.6, 1.8));
  ASSERT_EQ(warnings.size(), 6u);
  EXPECT_EQ(warnings[0],
            "old.yaml: lidar.ground_height is deprecated: read as structure.ground_height, one "
            "setting of the lidar, depth and udepth detectors");
  EXPECT_NE(warnings[1].find("lidar.structure_top_margin is deprecated: read as "
                             "structure.top_margin"),
            std::string::npos);
  EXPECT_NE(warnings[2].find("depth.group_split.max_people is deprecated: read as "
                             "structure.group_split.max_people"),
            std::string::npos);
  EXPECT_NE(warnings[5].find("udepth.split.enabled is deprecated: read as "
                             "structure.split.enabled"),
            std::string::npos);
}

TEST(ConfigStructure, TheSameValueInTwoOldPlacesIsOneSetting) {
  std::vector<std::string> warnings;
  const Config c = parseConfig(
      "lidar: {roof_height: 1.9, group_split: {enabled: false}}\n"
      "depth: {roof_height: 1.90}\nudepth: {roof_height: 1.9, group_split: {enabled: false}}\n",
      "old.yaml", &warnings);
  EXPECT_EQ(c.structure.roof_height, 1.9);
  EXPECT_FALSE(c.structure.group_split.enabled);
  EXPECT_EQ(warnings.size(), 5u);
}

TEST(ConfigStructure, OneSettingCannotGetTwoValues) {
  EXPECT_EQ(errorOf("lidar: {roof_height: 1.9}\ndepth: {roof_height: 2.1}\n"),
            "depth.roof_height | test.yaml: depth.roof_height: and lidar.roof_height differ, but "
            "both are structure.roof_height now: give that once");
  EXPECT_NE(errorOf("depth: {max_object_size: [3, 3, 2]}\nudepth: {max_object_size: [3, 3, 2.5]}\n")
                .find("udepth.max_object_size: and depth.max_object_size differ"),
            std::string::npos);
  EXPECT_NE(errorOf("lidar: {group_split: {enabled: true}}\nudepth: {group_split: {enabled: "
                    "false}}\n")
                .find("udepth.group_split.enabled: and lidar.group_split.enabled differ"),
            std::string::npos);
  EXPECT_NE(errorOf("lidar: {split: {margin: 0.05}}\nstructure: {split: {margin: 0.05}}\n")
                .find("keep only structure.split.margin"),
            std::string::npos);
  EXPECT_NE(errorOf("udepth: {group_split: {max_people: 1}}\n")
                .find("structure.group_split.max_people | "),
            std::string::npos);
}
