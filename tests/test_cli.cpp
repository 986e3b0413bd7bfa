// The `lvdot` command as a user runs it: exit codes and messages.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixtures.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/io/truth_json.hpp"

using lvdot::test::Result;
using lvdot::test::run;
using lvdot::test::tempDir;

TEST(Cli, ConfigDumpPrintsEveryStage) {
  const Result r = run("config --dump");
  EXPECT_EQ(r.code, 0);
  for (const char* key :
       {"lidar:", "dbscan:", "whole_box:", "fusion:", "tracker:", "kalman:", "dynamic:"})
    EXPECT_NE(r.output.find(key), std::string::npos) << key;
}

TEST(Cli, BadConfigExitsTwoNamingTheKey) {
  const std::string dir = tempDir("badcfg");
  std::ofstream(dir + "/bad.yaml") << "lidar:\n  dbscan:\n    radius: -1\n";
  const Result r = run("config --config " + dir + "/bad.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("lidar.dbscan.radius"), std::string::npos) << r.output;
  std::ofstream(dir + "/unknown.yaml") << "tracker:\n  max_mised: 3\n";
  const Result u = run("demo --duration 1 --out " + dir + " --config " + dir + "/unknown.yaml");
  EXPECT_EQ(u.code, 2);
  EXPECT_NE(u.output.find("tracker.max_mised: unknown key"), std::string::npos) << u.output;
}

TEST(Cli, UnknownScenarioAndModeExitTwo) {
  const std::string dir = tempDir("usage");
  EXPECT_EQ(run("demo --scenario mall --duration 1 --out " + dir).code, 2);
  EXPECT_EQ(run("demo --mode sonar --duration 1 --out " + dir).code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
}

TEST(Cli, DemoWritesItsOutputsAndEvalAgrees) {
  const std::string dir = tempDir("demo");
  const Result r = run("demo --scenario office --seed 3 --duration 4 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("lidar detection"), std::string::npos);
  EXPECT_NE(r.output.find("MOTA"), std::string::npos);
  for (const char* f : {"tracks.jsonl", "truth.json", "timing.json", "metrics.json", "bev.png"})
    EXPECT_TRUE(std::filesystem::file_size(dir + "/" + f) > 0) << f;
  const Result e =
      run("eval --json --truth " + dir + "/truth.json --tracks " + dir + "/tracks.jsonl");
  ASSERT_EQ(e.code, 0) << e.output;
  const auto from_eval = nlohmann::json::parse(e.output);
  std::ifstream in(dir + "/metrics.json");
  const auto from_demo = nlohmann::json::parse(in);
  EXPECT_EQ(from_eval["thresholds"], from_demo["thresholds"]);
  std::ifstream timing(dir + "/timing.json");
  const auto t = nlohmann::json::parse(timing);
  EXPECT_GT(t["lidar detection"]["count"].get<int>(), 30);
  EXPECT_TRUE(t["tracking"].contains("p95_ms"));
}

TEST(Cli, EvalReportsMissingFilesAndBadLines) {
  const std::string dir = tempDir("eval");
  EXPECT_EQ(run("eval --truth " + dir + "/none.json --tracks " + dir + "/none.jsonl").code, 1);
  ASSERT_EQ(run("demo --duration 1 --out " + dir).code, 0);
  std::ofstream(dir + "/tracks.jsonl", std::ios::app) << "{not json\n";
  const Result r = run("eval --truth " + dir + "/truth.json --tracks " + dir + "/tracks.jsonl");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("skipped 1 malformed line"), std::string::npos) << r.output;
}

TEST(Cli, EvalAllObstaclesScoresStaticBoxes) {
  // One truth object covered by a static box: a miss by default, a hit with the flag.
  const std::string dir = tempDir("eval_all");
  lvdot::TruthObject person;
  person.id = 1;
  person.box = lvdot::Box3{Eigen::Vector3d(2, 0, 0.9), Eigen::Vector3d(0.5, 0.5, 1.8)};
  lvdot::writeTruth(dir + "/truth.json", {lvdot::TruthFrame{10.0, {person}}});
  lvdot::Obstacle obstacle;
  obstacle.id = 7;
  obstacle.box = person.box;
  obstacle.dynamic = false;
  lvdot::TracksWriter(dir + "/tracks.jsonl").write(lvdot::ObstacleFrame{10.0, "world", {obstacle}});
  const std::string files = " --truth " + dir + "/truth.json --tracks " + dir + "/tracks.jsonl";
  const Result dynamic_only = run("eval --json" + files);
  const Result all = run("eval --json --all-obstacles" + files);
  ASSERT_EQ(dynamic_only.code, 0) << dynamic_only.output;
  ASSERT_EQ(all.code, 0) << all.output;
  EXPECT_EQ(nlohmann::json::parse(dynamic_only.output)["thresholds"][0]["tp"], 0);
  EXPECT_EQ(nlohmann::json::parse(all.output)["thresholds"][0]["tp"], 1);
}

TEST(Cli, CameraDemoWritesDebugImages) {
  const std::string dir = tempDir("camera");
  const Result r = run("demo --mode camera --debug-images --duration 2 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("depth detection"), std::string::npos);
  for (const char* f : {"depth_boxes.png", "udepth.png", "bev.png"})
    EXPECT_TRUE(std::filesystem::file_size(dir + "/" + f) > 0) << f;
}

TEST(Cli, AblationComparesTheThreeModes) {
  const std::string dir = tempDir("ablation");
  const Result r = run("demo --ablation --scenario office --seed 2 --duration 3 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* row : {"\ncamera ", "\nlidar ", "\nfused "})
    EXPECT_NE(r.output.find(row), std::string::npos) << row;
  EXPECT_NE(r.output.find("err@0.7"), std::string::npos);
  std::ifstream in(dir + "/ablation.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* mode : {"camera", "lidar", "fused"}) {
    ASSERT_TRUE(j.contains(mode)) << mode;
    EXPECT_EQ(j[mode]["metrics"]["thresholds"].size(), 3u);
  }
}

namespace lvdot::test {
namespace {

// Another detector's boxes with damage: a negative size, a repeated and an earlier stamp,
// a line that is no JSON. Each is skipped, counted by reason and named on stderr; the
// good frames are tracked.
TEST(Cli, Det3dBadInputIsSkippedCountedAndNamed) {
  const std::string dir = tempDir("det3d_bad");
  const std::string box = R"({"center": [0, 0, 0.8], "size": [0.5, 0.5, 1.7], "score": 0.9})";
  const std::string bad = R"({"center": [0, 0, 0.8], "size": [0.5, -0.5, 1.7], "score": 0.9})";
  std::ofstream(dir + "/d.jsonl") << R"({"stamp": 1.0, "boxes": [)" << box << "]}\n"
                                  << R"({"stamp": 1.1, "boxes": [)" << bad << ", " << box << "]}\n"
                                  << R"({"stamp": 1.1, "boxes": [)" << box << "]}\n"
                                  << R"({"stamp": 1.05, "boxes": []})"
                                  << "\n"
                                  << "{not json\n"
                                  << R"({"stamp": 1.2, "boxes": [)" << box << "]}\n";
  const Result r = run("run --det3d " + dir + "/d.jsonl --out " + dir + "/o");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("negative size"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not after the previous one"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not valid JSON"), std::string::npos) << r.output;
  std::ifstream in(dir + "/o/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["frames_skipped_stamp_order"], 2);
  EXPECT_EQ(s["boxes_skipped_invalid"]["negative size"], 1);
  EXPECT_EQ(s["skipped"], 1);
  EXPECT_EQ(s["frames_out"], 3);
}

}  // namespace
}  // namespace lvdot::test
