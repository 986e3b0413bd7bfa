// `lvdot run` on bags shaped like real robots': every message accounted for in
// summary.json and on stderr; a stream the mode needs with nothing usable is an error;
// odometry on another clock says so; a fixed sensor runs with --static.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <opencv2/imgproc.hpp>
#include "../../tests/cli_fixtures.hpp"

#include "bag_variants.hpp"
#include "lvdot_ros/compressed_image.hpp"
#include "lvdot_ros/odometry.hpp"

namespace lvdot::ros1::testing {

namespace {

using lvdot::test::Result;

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// read + every kind of skip = the messages of each topic, and each skip has its reason.
void expectAccounted(const nlohmann::json& summary) {
  for (const nlohmann::json& t : summary["topics"]) {
    const long sum = t["read"].get<long>() + t["skipped_late"].get<long>() +
                     t["skipped_invalid"].get<long>() + t["skipped_unused"].get<long>() +
                     t["skipped_unreached"].get<long>();
    EXPECT_EQ(sum, t["messages"].get<long>()) << t.dump();
    if (t["skipped_unused"].get<long>() > 0) {
      EXPECT_TRUE(t.contains("unused_reason")) << t.dump();
    }
    if (t["skipped_invalid"].get<long>() > 0) {
      EXPECT_TRUE(t.contains("first_error")) << t.dump();
    }
  }
}

const std::string kLuminar = std::string(LVDOT_SOURCE_DIR) + "/tests/data/real/luminar_lz4.bag";

// The Luminar bag's topics; no camera (a LiDAR-only run).
std::string luminarConfig(const TempDir& dir) {
  const std::string path = dir.file("luminar.yaml");
  std::ofstream(path) << "topics: {lidar: /luminar_pointcloud, odom: /base_pose_ground_truth}\n"
                         "rig: {cameras: []}\n";
  return path;
}

}  // namespace

TEST(RunAccounting, EveryMessageOfATopicOrderedBagIsAccounted) {
  TempDir dir;
  const SimulatedRun run = simulate(officeRun());
  writeBag(dir.file("topic.bag"), run, true);
  const Result r =
      lvdot::test::run("run --bag " + dir.file("topic.bag") + " --out " + dir.file("o"));
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json summary = readJson(dir.file("o/summary.json"));
  expectAccounted(summary);
  EXPECT_EQ(summary["pose_source"], "odometry");  // what "auto" resolved to
  for (const nlohmann::json& t : summary["topics"]) {
    EXPECT_EQ(t["skipped_late"], 0) << t.dump();
    if (t["topic"] == "/camera/depth/image_rect_raw") {
      EXPECT_EQ(t["read"], 30);
    }
  }
  // camera_info and /tf_static are not streamed: said once per topic, with the count.
  EXPECT_NE(r.output.find("/camera/depth/camera_info: skipped 30 messages: read up front"),
            std::string::npos)
      << r.output;
}

TEST(RunAccounting, AllDepthFramesUndecodableIsAnErrorNamingTheTopic) {
  TempDir dir;
  const SimulatedRun run = simulate(officeRun());
  {
    rosbag::Bag bag(dir.file("bad.bag"), rosbag::bagmode::Write);
    for (const SensorMessage& m : run.messages) {
      const double t = stampOf(m);
      if (const auto* odom = std::get_if<OdometryMsg>(&m)) {
        put(bag, "/odom", t, toOdometryMessage(*odom, "map", "base_link"));
      } else if (const auto* scan = std::get_if<LidarScan>(&m)) {
        put(bag, "/livox/lidar", t, toPointCloud2(*scan, "livox_frame"));
      } else if (const auto* depth = std::get_if<DepthFrame>(&m)) {
        msg::Image image = toDepthImage(*depth, "camera_depth_optical_frame");
        image.encoding = "yuv422";  // no depth encoding lvdot knows
        put(bag, "/camera/depth/image_rect_raw", t, image);
      }
    }
  }
  for (const char* mode : {"camera", "fused"}) {
    const std::string out = dir.file(std::string("o_") + mode);
    const Result r = lvdot::test::run("run --mode " + std::string(mode) + " --bag " +
                                      dir.file("bad.bag") + " --out " + out);
    EXPECT_EQ(r.code, 1) << mode << r.output;
    EXPECT_NE(r.output.find("no usable depth message: all 30 messages on "
                            "/camera/depth/image_rect_raw were skipped"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("yuv422"), std::string::npos) << r.output;
    EXPECT_TRUE(std::filesystem::exists(out + "/tracks.jsonl"));  // what was computed stays
    expectAccounted(readJson(out + "/summary.json"));
  }
}

TEST(RunAccounting, DepthFrameThatDoesNotFitItsCameraIsAnErrorNamingTheBagTopic) {
  // compressedDepth frames of half the configured size (the bag has no camera_info): the
  // pipeline rejects the first one, and the error names the topic it was read from.
  TempDir dir;
  const SimulatedRun run = simulate(officeRun());
  {
    rosbag::Bag bag(dir.file("half.bag"), rosbag::bagmode::Write);
    for (const SensorMessage& m : run.messages) {
      const double t = stampOf(m);
      if (const auto* odom = std::get_if<OdometryMsg>(&m)) {
        put(bag, "/odom", t, toOdometryMessage(*odom, "map", "base_link"));
      } else if (const auto* depth = std::get_if<DepthFrame>(&m)) {
        DepthFrame half = *depth;
        cv::resize(depth->depth, half.depth, {}, 0.5, 0.5, cv::INTER_NEAREST);
        put(bag, "/camera/depth/image_rect_raw/compressedDepth", t,
            toCompressedDepth(half, "camera_depth_optical_frame"));
      }
    }
  }
  const Result r = lvdot::test::run("run --mode camera --bag " + dir.file("half.bag") + " --out " +
                                    dir.file("o"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("/camera/depth/image_rect_raw/compressedDepth: depth image is 320x240"),
            std::string::npos)
      << r.output;
}

TEST(RunAccounting, RealLuminarBagWithOdometryOnAnotherClockSaysSoAndRunsStatic) {
  // embarktrucks/embag test/test.bag (MIT): 5 real Luminar scans with lz4 chunks; its
  // odometry is simulated time (60 s) while the scans are stamped 1583971570 s.
  TempDir dir;
  const std::string config = luminarConfig(dir);
  const std::string args = "run --mode lidar --bag " + kLuminar + " --config " + config;
  const Result moving = lvdot::test::run(args + " --out " + dir.file("moving"));
  EXPECT_EQ(moving.code, 1) << moving.output;
  EXPECT_NE(moving.output.find("another clock"), std::string::npos) << moving.output;
  EXPECT_NE(moving.output.find("--static"), std::string::npos) << moving.output;
  EXPECT_NE(moving.output.find("/base_pose_ground_truth"), std::string::npos) << moving.output;

  const Result fixed = lvdot::test::run(args + " --static --out " + dir.file("static"));
  ASSERT_EQ(fixed.code, 0) << fixed.output;
  const nlohmann::json summary = readJson(dir.file("static/summary.json"));
  expectAccounted(summary);
  EXPECT_EQ(summary["pipeline"]["scans_processed"], 5);
  EXPECT_EQ(summary["pose_source"], "static");
  EXPECT_EQ(summary["frames"]["lidar"], "luminar_lidar");
  EXPECT_EQ(summary["frames"]["world"], "map");
  // Its points carry time_sec/time_nsec: each scan is deskewed, every point with a pose.
  EXPECT_EQ(summary["deskew"]["scans"], 5);
  EXPECT_GT(summary["deskew"]["points"].get<long>(), 1000);
  EXPECT_EQ(summary["deskew"]["fallback_points"], 0);
  std::ifstream tracks(dir.file("static/tracks.jsonl"));
  std::string first;
  ASSERT_TRUE(std::getline(tracks, first));
  EXPECT_EQ(nlohmann::json::parse(first)["frame_id"], "map");
}

}  // namespace lvdot::ros1::testing
