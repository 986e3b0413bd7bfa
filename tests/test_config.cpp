#include <gtest/gtest.h>

#include "lvdot/io/config_yaml.hpp"

using namespace lvdot;

TEST(Config, DefaultsMatchTheReference) {
  const Config c;
  EXPECT_EQ(c.lidar.dbscan.min_points, 10);
  EXPECT_EQ(c.lidar.max_points, 3000);
  EXPECT_DOUBLE_EQ(c.lidar.sigma_dist, 6.0);
  EXPECT_DOUBLE_EQ(c.structure.ground_height, 0.2);
  EXPECT_DOUBLE_EQ(c.structure.roof_height, 2.0);
}

TEST(Config, OverridesKeysAndKeepsTheRest) {
  const Config c = parseConfig("lidar:\n  dbscan:\n    radius: 0.4\n  max_points: 2500\n");
  EXPECT_DOUBLE_EQ(c.lidar.dbscan.radius, 0.4);
  EXPECT_EQ(c.lidar.max_points, 2500);
  EXPECT_EQ(c.lidar.dbscan.min_points, 10);
  EXPECT_EQ(c.topics.lidar, "/livox/lidar");
}

TEST(Config, DumpRoundTrips) {
  Config c;
  c.lidar.dbscan.radius = 0.37;
  c.topics.odom = "/my/odom";
  c.rig.body_from_lidar(0, 3) = 0.25;
  const Config back = parseConfig(dumpConfig(c));
  EXPECT_DOUBLE_EQ(back.lidar.dbscan.radius, 0.37);
  EXPECT_EQ(back.topics.odom, "/my/odom");
  EXPECT_DOUBLE_EQ(back.rig.body_from_lidar(0, 3), 0.25);
  EXPECT_EQ(dumpConfig(back), dumpConfig(c));
}

static std::string errorOf(const std::string& yaml) {
  try {
    parseConfig(yaml, "test.yaml");
  } catch (const ConfigError& e) {
    return e.key() + " | " + e.what();
  }
  return "no error";
}

TEST(Config, RejectsUnknownKeysNamingThem) {
  EXPECT_EQ(errorOf("lidar:\n  dbscan:\n    radios: 0.3\n").substr(0, 19), "lidar.dbscan.radios");
  EXPECT_NE(errorOf("lidarr: {}\n").find("unknown key"), std::string::npos);
}

// YAML's complex keys ("? [a, b]") and empty ones: a ConfigError naming where, not
// yaml-cpp's conversion error (found by the config_yaml fuzz target).
TEST(Config, RejectsKeysThatAreNotNames) {
  EXPECT_EQ(errorOf("lidar:\n  ? [a, b]\n  : 1\n"),
            "lidar | test.yaml: lidar: a key must be a name, got a list at line 2");
  EXPECT_EQ(errorOf("tracker:\n  ~: 1\n"),
            "tracker | test.yaml: tracker: a key must be a name, got nothing at line 2");
}

// The windows that counted frames are durations in seconds now: each old key is rejected,
// naming the key that replaced it, and the replacement loads.
TEST(Config, RejectsFrameCountKeysNamingTheirReplacement) {
  const struct {
    const char* yaml;
    const char* old_key;
    const char* now;
    const char* now_yaml;
  } cases[] = {
      {"tracker: {max_missed: 8}", "tracker.max_missed", "tracker.max_coast_seconds",
       "tracker: {max_coast_seconds: 0.85}"},
      {"association: {gate_per_missed: 0.1}", "association.gate_per_missed",
       "association.gate_per_second", "association: {gate_per_second: 1.0}"},
      {"tracker: {coast_output_frames: 2}", "tracker.coast_output_frames", "tracker.coast_output_s",
       "tracker: {coast_output_s: 0.2}"},
      {"kalman: {velocity_frames: 10}", "kalman.velocity_frames", "kalman.velocity_window_s",
       "kalman: {velocity_window_s: 1.0}"},
      {"dynamic: {frame_skip: 5}", "dynamic.frame_skip", "dynamic.reference_age_s",
       "dynamic: {reference_age_s: 0.5}"},
      {"dynamic: {reference_scans: 3}", "dynamic.reference_scans", "dynamic.reference_span_s",
       "dynamic: {reference_span_s: 0.3}"},
      {"dynamic: {rise_votes: 3}", "dynamic.rise_votes", "dynamic.rise_fraction",
       "dynamic: {rise_fraction: 0.6}"},
      {"dynamic: {rise_window: 5}", "dynamic.rise_window", "dynamic.rise_window_s",
       "dynamic: {rise_window_s: 0.5}"},
      {"dynamic: {force_frames: 10}", "dynamic.force_frames", "dynamic.force_fraction",
       "dynamic: {force_fraction: 0.34}"},
      {"dynamic: {force_window: 30}", "dynamic.force_window", "dynamic.force_window_s",
       "dynamic: {force_window_s: 3.0}"},
      {"dynamic: {consistency: 15}", "dynamic.consistency", "dynamic.hold_s",
       "dynamic: {hold_s: 1.5}"},
      {"dynamic: {person_votes: 2}", "dynamic.person_votes", "dynamic.person_fraction",
       "dynamic: {person_fraction: 0.4}"},
      {"dynamic: {person_window: 5}", "dynamic.person_window", "dynamic.person_window_s",
       "dynamic: {person_window_s: 0.5}"},
  };
  for (const auto& c : cases) {
    const std::string error = errorOf(c.yaml);
    EXPECT_EQ(error.substr(0, std::string(c.old_key).size()), c.old_key) << error;
    EXPECT_NE(error.find(std::string("replaced by ") + c.now), std::string::npos) << error;
    EXPECT_EQ(errorOf(c.now_yaml), "no error") << c.now_yaml;
  }
  const Config c =
      parseConfig("dynamic: {hold_s: 2.5, person_hold_s: 4}\ntracker: {coast_output_s: 0.3}");
  EXPECT_DOUBLE_EQ(c.dynamic.hold_s, 2.5);
  EXPECT_DOUBLE_EQ(c.dynamic.person_hold_s, 4.0);
  EXPECT_DOUBLE_EQ(c.tracker.coast_output_s, 0.3);
  EXPECT_NE(errorOf("dynamic: {rise_fraction: 1.5}").find("out of range"), std::string::npos);
}

// The mounts are named a_from_b now; the old a_to_b keys are rejected naming the new one,
// which loads the same matrix.
TEST(Config, RejectsOldMountNamesNamingTheNewOne) {
  const std::string eye = "[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.3, 0, 0, 0, 1]";
  const std::string lidar = errorOf("rig: {body_to_lidar: " + eye + "}");
  EXPECT_EQ(lidar.substr(0, 17), "rig.body_to_lidar") << lidar;
  EXPECT_NE(lidar.find("renamed body_from_lidar"), std::string::npos) << lidar;
  const std::string depth =
      errorOf("rig:\n  cameras:\n    - {name: front, body_to_depth: " + eye + "}\n");
  EXPECT_NE(depth.find("body_to_depth"), std::string::npos) << depth;
  EXPECT_NE(depth.find("renamed body_from_depth"), std::string::npos) << depth;
  const Config c = parseConfig("rig: {body_from_lidar: " + eye + "}");
  EXPECT_DOUBLE_EQ(c.rig.body_from_lidar(2, 3), 0.3);
}

TEST(Config, RejectsInvalidValuesNamingTheKey) {
  EXPECT_NE(errorOf("lidar: {max_points: -5}").find("lidar.max_points"), std::string::npos);
  EXPECT_NE(errorOf("lidar: {max_points: 2.5}").find("whole number"), std::string::npos);
  EXPECT_NE(errorOf("lidar: {sigma_dist: abc}").find("expected a number"), std::string::npos);
  EXPECT_NE(errorOf("lidar: {sigma_dist: .nan}").find("finite"), std::string::npos);
  EXPECT_NE(errorOf("lidar: 3").find("expected a map"), std::string::npos);
  EXPECT_NE(errorOf("rig: {body_from_lidar: [1, 2, 3]}").find("16 numbers"), std::string::npos);
  EXPECT_NE(errorOf("lidar: {min_range: 20}").find("lidar.min_range"), std::string::npos);
  EXPECT_NE(errorOf("whole_box: {enabled: maybe}").find("true or false"), std::string::npos);
  EXPECT_NE(errorOf("a: [unclosed").find("not valid YAML"), std::string::npos);
  EXPECT_NE(
      errorOf("rig: {body_from_lidar: [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}").find("rotation"),
      std::string::npos);
}

TEST(Config, MissingFileIsAnError) {
  EXPECT_THROW(loadConfig("/nonexistent/lvdot.yaml"), ConfigError);
}

TEST(Config, FloorKeys) {
  const Config c =
      parseConfig("pipeline: {floor: auto}\nrig: {floor_z: -0.5}\nfloor: {smoothing_s: 2}");
  EXPECT_EQ(c.pipeline.floor, "auto");
  EXPECT_DOUBLE_EQ(c.rig.floor_z, -0.5);
  EXPECT_DOUBLE_EQ(c.floor.smoothing_s, 2.0);
  EXPECT_EQ(Config{}.pipeline.floor, "fixed");  // the default keeps today's figures
  EXPECT_NE(errorOf("pipeline: {floor: level}").find("pipeline.floor | "), std::string::npos);
  EXPECT_NE(errorOf("floor: {min_radius: 9}").find("floor.min_radius"), std::string::npos);
  EXPECT_NE(errorOf("floor: {min_cells: 2}").find("floor.min_cells"), std::string::npos);
}

// The configurations shipped in config/ load (a renamed key would make them fail for every
// user who follows the README), and det3d.yaml holds the settings its figures were measured
// with.
TEST(Config, ShippedFilesLoad) {
  const std::string dir = std::string(LVDOT_SOURCE_DIR) + "/config/";
  for (const char* name : {"det3d.yaml", "two_cameras.yaml"})
    EXPECT_NO_THROW(loadConfig(dir + name)) << name;
  const Config det3d = loadConfig(dir + "det3d.yaml");
  EXPECT_DOUBLE_EQ(det3d.tracker.reid_seconds, 6.0);
  EXPECT_DOUBLE_EQ(det3d.tracker.merge_max_unseen_s, 0.4);
  EXPECT_DOUBLE_EQ(det3d.association.box_max_height_change, 0.35);
  EXPECT_DOUBLE_EQ(det3d.tracker.low_score_coast_s, 1.0);
  EXPECT_DOUBLE_EQ(det3d.tracker.low_score_gate, 0.5);
  EXPECT_DOUBLE_EQ(det3d.association.unmatched_cost, 0.0);
}
