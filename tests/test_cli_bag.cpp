// `lvdot sim` and `lvdot run` as a user runs them: a simulated bag tracked from the bag
// scores as the demo does; bad bags, topics and detection files fail clearly.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_fixtures.hpp"

using lvdot::test::Result;
using lvdot::test::run;
using lvdot::test::tempDir;

namespace {

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

long lineCount(const std::string& path) {
  std::ifstream in(path);
  long n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n;
}

// One simulated bag shared by the tests of this file (4 s of the office), per process:
// ctest runs each test in a process of its own, in parallel. Removed at exit (~50 MB).
struct SimBag {
  std::string dir = tempDir("bag_sim_" + std::to_string(getpid()));
  SimBag() {
    const Result r = run("sim --scenario office --seed 2 --duration 4 --out " + dir);
    EXPECT_EQ(r.code, 0) << r.output;
  }
  ~SimBag() { std::filesystem::remove_all(dir); }
};

const std::string& simDir() {
  static const SimBag bag;
  return bag.dir;
}

}  // namespace

TEST(CliBag, SimulatedBagTrackedFromTheBagScoresAsTheDemo) {
  const std::string sim = simDir(), out = tempDir("bag_run"), demo = tempDir("bag_demo");
  for (const char* f : {"/scene.bag", "/truth.json", "/det2d.jsonl"})
    ASSERT_TRUE(std::filesystem::exists(sim + f)) << f;
  const Result r =
      run("run --bag " + sim + "/scene.bag --det2d " + sim + "/det2d.jsonl --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(run("demo --scenario office --seed 2 --duration 4 --out " + demo).code, 0);
  const Result from_bag =
      run("eval --json --truth " + sim + "/truth.json --tracks " + out + "/tracks.jsonl");
  const Result from_demo =
      run("eval --json --truth " + demo + "/truth.json --tracks " + demo + "/tracks.jsonl");
  ASSERT_EQ(from_bag.code, 0) << from_bag.output;
  EXPECT_EQ(from_bag.output, from_demo.output);  // the same metrics, to the last digit
  const nlohmann::json summary = readJson(out + "/summary.json");
  EXPECT_EQ(summary["pipeline"]["scans_processed"], 40);
  // Each scan took the nearest of the 15 Hz depth frames and 2D boxes; the rest were read,
  // gave the camera-rate output frames, and are counted as unused by any scan.
  EXPECT_EQ(summary["pipeline"]["depth_processed"], 40);
  EXPECT_EQ(summary["pipeline"]["boxes_processed"], 40);
  EXPECT_EQ(summary["sync"]["depth"]["received"], 60);
  EXPECT_EQ(summary["sync"]["depth"]["unused"], 20);
  EXPECT_EQ(summary["sync"]["boxes"]["unused"], 20);
  EXPECT_EQ(summary["sync"]["carries"], 60);
  EXPECT_TRUE(summary["error"].is_null());
  EXPECT_TRUE(std::filesystem::exists(out + "/timing.json"));
}

TEST(CliBag, TwoCameraBagTrackedFromTheBagScoresAsTheDemo) {
  // Every camera of the configuration's list goes into the bag on its own topics and comes
  // back out of it with its own intrinsics and extrinsics.
  const std::string dir = tempDir("bag_two"),
                    rig = std::string(LVDOT_SOURCE_DIR) + "/config/two_cameras.yaml";
  const std::string common = " --scenario corridor --seed 1 --duration 3 --config " + rig;
  ASSERT_EQ(run("sim" + common + " --out " + dir + "/sim").code, 0);
  const Result r = run("run --mode camera --config " + rig + " --bag " + dir +
                       "/sim/scene.bag --det2d " + dir + "/sim/det2d.jsonl --out " + dir + "/run");
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(run("demo --mode camera" + common + " --out " + dir + "/demo").code, 0);
  const Result from_bag =
      run("eval --json --truth " + dir + "/sim/truth.json --tracks " + dir + "/run/tracks.jsonl");
  const Result from_demo =
      run("eval --json --truth " + dir + "/demo/truth.json --tracks " + dir + "/demo/tracks.jsonl");
  ASSERT_EQ(from_bag.code, 0) << from_bag.output;
  // The same counts; the rear mount goes through tf_static's quaternion, which moves the
  // boxes by ~1e-16 m.
  const auto bag = nlohmann::json::parse(from_bag.output);
  const auto demo = nlohmann::json::parse(from_demo.output);
  ASSERT_EQ(bag["curve"].size(), demo["curve"].size());
  for (std::size_t i = 0; i < bag["curve"].size(); ++i) {
    const auto &b = bag["curve"][i], &d = demo["curve"][i];
    for (const char* k : {"tp", "fp", "fn"}) EXPECT_EQ(b[k], d[k]) << k << " at " << b["iou"];
    if (!d["position_error"].is_null()) {
      EXPECT_NEAR(b["position_error"].get<double>(), d["position_error"].get<double>(), 1e-12);
    }
  }
  EXPECT_EQ(bag["id_switches"], demo["id_switches"]);
  EXPECT_GT(bag["thresholds"][0]["tp"].get<int>(), 20);
  const nlohmann::json summary = readJson(dir + "/run/summary.json");
  EXPECT_EQ(summary["pipeline"]["depth_processed"], 90);  // 45 frames of each camera
  EXPECT_EQ(summary["pipeline"]["boxes_processed"], 90);
  // Without the configuration the bag's rear camera is not read: only the front's topics.
  const Result one = run("run --mode camera --bag " + dir + "/sim/scene.bag --out " + dir + "/one");
  EXPECT_EQ(one.code, 1);
  EXPECT_NE(one.output.find("/camera/depth/image_rect_raw"), std::string::npos) << one.output;
}

TEST(CliBag, TruncatedBagExitsOneNamingTheFileAndKeepsTheTracks) {
  const std::string sim = simDir(), dir = tempDir("bag_cut");
  const auto size = std::filesystem::file_size(sim + "/scene.bag");
  std::filesystem::copy_file(sim + "/scene.bag", dir + "/cut.bag");
  std::filesystem::resize_file(dir + "/cut.bag", size / 2);
  const Result r = run("run --bag " + dir + "/cut.bag --out " + dir + "/out");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cut.bag"), std::string::npos) << r.output;
  EXPECT_GT(lineCount(dir + "/out/tracks.jsonl"), 10);  // what came before the cut
  EXPECT_FALSE(readJson(dir + "/out/summary.json")["error"].is_null());
}

TEST(CliBag, MissingTopicListsTheBagsTopics) {
  const std::string sim = simDir(), dir = tempDir("bag_topic");
  std::ofstream(dir + "/c.yaml") << "topics: {lidar: /velodyne_points}\n";
  const Result r =
      run("run --mode lidar --bag " + sim + "/scene.bag --config " + dir + "/c.yaml --out " + dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("/velodyne_points"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/livox/lidar"), std::string::npos) << r.output;  // what it has
  EXPECT_NE(r.output.find("sensor_msgs/PointCloud2"), std::string::npos) << r.output;
}

TEST(CliBag, NoOdometryIsAnError) {
  const std::string sim = simDir(), dir = tempDir("bag_odom");
  std::ofstream(dir + "/c.yaml") << "topics: {odom: /nothing, pose: /nothing_either}\n";
  const Result r = run("run --bag " + sim + "/scene.bag --config " + dir + "/c.yaml --out " + dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("odometry"), std::string::npos) << r.output;
}

TEST(CliBag, BadDet2dLinesAreSkippedAndCounted) {
  const std::string sim = simDir(), dir = tempDir("bag_det2d");
  std::ifstream in(sim + "/det2d.jsonl");
  std::ofstream bad(dir + "/det2d.jsonl");
  int n = 0;
  for (std::string line; std::getline(in, line); ++n) {
    if (n == 3) bad << "{not json\n";
    if (n == 5)
      bad << R"({"stamp": 1.0e12, "boxes": [[-50, 0, 10, 10, 0.9, "person"]]})"
          << "\n";
    bad << line << "\n";
  }
  bad.close();
  const Result r =
      run("run --bag " + sim + "/scene.bag --det2d " + dir + "/det2d.jsonl --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("det2d.jsonl:4"), std::string::npos) << r.output;  // named by line
  EXPECT_EQ(readJson(dir + "/summary.json")["det2d"]["skipped"], 2);
}

TEST(CliBag, Det3dBoxesAreTrackedAloneAndMovedWithTheBagsOdometry) {
  const std::string sim = simDir(), dir = tempDir("bag_det3d");
  {
    std::ofstream f(dir + "/world.jsonl");
    std::ofstream g(dir + "/body.jsonl");
    for (int i = 0; i < 20; ++i) {
      const double t = 1700000000.0 + 0.1 * i, x = 2.0 + 0.1 * i;
      f << "{\"stamp\": " << std::to_string(t) << ", \"boxes\": [{\"center\": [" << x
        << ", 0, 0.9], \"size\": [0.5, 0.5, 1.8]}]}\n";
      g << "{\"stamp\": " << std::to_string(t) << ", \"frame_id\": \"base_link\", "
        << "\"boxes\": [{\"center\": [" << x << ", 0, 0.9], \"size\": [0.5, 0.5, 1.8]}]}\n";
    }
  }
  Result r = run("run --det3d " + dir + "/world.jsonl --out " + dir + "/w");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(lineCount(dir + "/w/tracks.jsonl"), 20);
  // Boxes in the robot's frame need odometry: an error without a bag, moved with one.
  r = run("run --det3d " + dir + "/body.jsonl --out " + dir + "/b");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("base_link"), std::string::npos) << r.output;
  r = run("run --det3d " + dir + "/body.jsonl --bag " + sim + "/scene.bag --out " + dir + "/b");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(lineCount(dir + "/b/tracks.jsonl"), 20);
  EXPECT_EQ(readJson(dir + "/b/summary.json")["frames_moved_to_world"], 20);
}
