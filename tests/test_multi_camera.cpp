// A rig of several cameras: the configuration's list, the simulator's streams per camera,
// the pipeline's per-camera stages and the fusion of boxes that two cameras see.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <opencv2/core.hpp>
#include <tuple>

#include "lvdot/eval/metrics.hpp"
#include "lvdot/fusion/fusion.hpp"
#include "lvdot/io/config_yaml.hpp"
#include "lvdot/io/det2d_jsonl.hpp"
#include "pipeline_fixtures.hpp"

using namespace lvdot;

namespace {

Config twoCameras() {
  return loadConfig(std::string(LVDOT_SOURCE_DIR) + "/config/two_cameras.yaml");
}

std::string errorOf(const std::string& yaml) {
  try {
    parseConfig(yaml, "test.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

Detection box(double x, double y, double size) {
  Detection d;
  d.box = Box3{Eigen::Vector3d(x, y, 0.9), Eigen::Vector3d(size, size, 1.8)};
  d.visible = d.box;
  d.sources = kFromDepth;
  return d;
}

}  // namespace

TEST(MultiCamera, ConfigListsCamerasAndRoundTrips) {
  const Config c = twoCameras();
  ASSERT_EQ(c.rig.cameras.size(), 2u);
  EXPECT_EQ(c.rig.cameras[1].name, "rear");
  EXPECT_EQ(c.rig.cameras[1].topics.depth, "/rear/depth/image_rect_raw");
  EXPECT_EQ(c.rig.cameras[1].depth_size[0], 640);  // a default of the item
  const SensorRig rig = c.rig.toRig();
  // The rear camera looks along the body's -x axis.
  const Eigen::Vector3d forward =
      rig.cameras[1].body_from_depth.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_TRUE(forward.isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  const Config back = parseConfig(dumpConfig(c), "dump");
  ASSERT_EQ(back.rig.cameras.size(), 2u);
  EXPECT_EQ(back.rig.cameras[1].topics.color_info, "/rear/color/camera_info");
  EXPECT_EQ(back.rig.cameras[1].body_from_color, c.rig.cameras[1].body_from_color);
  EXPECT_EQ(dumpConfig(back), dumpConfig(c));
  // None at all (a LiDAR-only robot), also through the dump.
  const Config none = parseConfig("rig: {cameras: []}", "none");
  EXPECT_TRUE(none.rig.cameras.empty());
  EXPECT_TRUE(parseConfig(dumpConfig(none), "dump").rig.cameras.empty());
}

TEST(MultiCamera, ConfigErrorsNameTheCamera) {
  EXPECT_TRUE(contains(errorOf("rig: {cameras: [{name: a}, {name: b, dept_topic: x}]}"),
                       "rig.cameras[1].dept_topic"));
  EXPECT_TRUE(contains(errorOf("rig: {cameras: [{name: a}, {name: a, depth_topic: /d, "
                               "color_topic: /c}]}"),
                       "rig.cameras[1].name"));
  EXPECT_TRUE(contains(errorOf("rig: {cameras: [{name: a}, {name: b}]}"), "topic"));
  EXPECT_TRUE(contains(errorOf("rig: {cameras: {name: a}}"), "expected a list"));
  EXPECT_TRUE(contains(errorOf("rig: {cameras: [3]}"), "rig.cameras[0]"));
  EXPECT_TRUE(
      contains(errorOf("rig: {cameras: [{depth_size: [0, 480]}]}"), "rig.cameras[0].depth_size"));
  // Keys of the one-camera layout say where they went.
  EXPECT_TRUE(contains(errorOf("topics: {depth: /d}"), "rig.cameras[i].depth_topic"));
  EXPECT_TRUE(contains(errorOf("rig: {depth_intrinsics: [1, 1, 1, 1]}"),
                       "rig.cameras[i].depth_intrinsics"));
}

TEST(MultiCamera, SimulatorStreamsEveryCameraAtTheSameStamps) {
  sim::SimOptions options;
  options.duration = 1.0;
  sim::Simulator one("office", 4, Config{}.rig.toRig(), options);
  sim::Simulator two("office", 4, twoCameras().rig.toRig(), options);
  std::vector<DepthFrame> single, pair;
  std::vector<Detections2D> boxes;
  while (auto m = one.next())
    if (auto* d = std::get_if<DepthFrame>(&*m)) single.push_back(*d);
  while (auto m = two.next()) {
    if (auto* d = std::get_if<DepthFrame>(&*m)) pair.push_back(*d);
    if (auto* b = std::get_if<Detections2D>(&*m)) boxes.push_back(*b);
  }
  ASSERT_EQ(pair.size(), 2 * single.size());
  for (std::size_t i = 0; i < single.size(); ++i) {
    const DepthFrame& front = pair[2 * i];
    const DepthFrame& rear = pair[2 * i + 1];
    EXPECT_EQ(front.camera, 0);
    EXPECT_EQ(rear.camera, 1);
    EXPECT_EQ(rear.stamp, front.stamp);
    // Camera 0 is exactly the one-camera stream; the rear camera sees something else.
    EXPECT_EQ(cv::norm(front.depth, single[i].depth, cv::NORM_INF), 0.0);
    EXPECT_GT(cv::norm(rear.depth, front.depth, cv::NORM_INF), 0.0);
  }
  // Each camera's boxes of a frame share its stamp; their delivery, drawn per camera, may
  // come in either order.
  ASSERT_GE(boxes.size(), 2u);
  std::sort(boxes.begin(), boxes.end(), [](const Detections2D& a, const Detections2D& b) {
    return std::tie(a.stamp, a.camera) < std::tie(b.stamp, b.camera);
  });
  EXPECT_EQ(boxes[0].camera, 0);
  EXPECT_EQ(boxes[1].camera, 1);
  EXPECT_EQ(boxes[1].stamp, boxes[0].stamp);
  EXPECT_THROW(two.depthFrame(0, 2), std::out_of_range);
}

TEST(MultiCamera, RearCameraRaisesCameraModeRecall) {
  // Camera mode sees only what the cameras see: a second one looking back finds the people
  // who have passed the robot in the corridor.
  const test::SimRun front =
      test::simulateRun(Config{}, Mode::kCamera, "corridor", 1, 10.0, /*color=*/true);
  const test::SimRun both =
      test::simulateRun(twoCameras(), Mode::kCamera, "corridor", 1, 10.0, /*color=*/true);
  const EvalResult a = evaluate(front.truth, front.frames);
  const EvalResult b = evaluate(both.truth, both.frames);
  for (const double iou : {0.3, 0.5}) {
    EXPECT_GT(findThreshold(b, iou)->recall, findThreshold(a, iou)->recall + 0.05) << iou;
    EXPECT_GT(findThreshold(b, iou)->f1, findThreshold(a, iou)->f1) << iou;
  }
  EXPECT_EQ(both.counters.depth_processed, 2 * front.counters.depth_processed);
}

namespace {
class NoBoxes : public Detector2D {  // a stand-in color detector
 public:
  Detections2D detect(const ColorImage& image) override { return {image.stamp, {}, 0}; }
};
}  // namespace

TEST(MultiCamera, PipelineRejectsUnknownCamerasAndNeedsOneForCameraModes) {
  Pipeline p(twoCameras(), Mode::kFused, std::make_unique<NoBoxes>());
  DepthFrame depth{1.0, cv::Mat(480, 640, CV_32FC1, cv::Scalar(0.0f)), 2};
  EXPECT_THROW(p.process(depth), std::invalid_argument);
  EXPECT_THROW(p.process(Detections2D{1.0, {}, -1}), std::invalid_argument);
  try {
    p.process(ColorImage{1.0, cv::Mat(240, 320, CV_8UC3), 1});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "'rear'")) << e.what();
  }
  Config none;
  none.rig.cameras.clear();
  EXPECT_THROW(Pipeline(none, Mode::kCamera), std::invalid_argument);
  EXPECT_NO_THROW(Pipeline(none, Mode::kLidar));
}

TEST(MultiCamera, OneObjectSeenByTwoCamerasIsOneBox) {
  FusionInput in;
  in.have_lidar = false;
  in.visual = {box(2.0, 0.0, 0.5), box(2.05, 0.02, 0.5), box(-3.0, 0.0, 0.5)};
  const FusionResult r = fuse(in, FusionConfig{}, WholeBoxConfig{});
  ASSERT_EQ(r.detections.size(), 2u);
  EXPECT_NEAR(r.detections[0].box.center.x(), 2.025, 1e-9);  // the enclosing box's centre
  EXPECT_EQ(r.stats.kept_visual, 3);
}

TEST(MultiCamera, Det2dLinesNameTheirCamera) {
  const std::string path = ::testing::TempDir() + "/multi_camera_det2d.jsonl";
  {
    std::ofstream out(path);
    out << R"({"stamp": 1.0, "boxes": [[10, 10, 50, 90, 0.9, "person"]]})"
        << "\n"
        << R"({"stamp": 1.0, "camera": 1, "boxes": [[10, 10, 300, 200, 0.8, "person"]]})"
        << "\n"
        << R"({"stamp": 0.9, "camera": 1, "boxes": []})"
        << "\n"  // before camera 1's last
        << R"({"stamp": 1.1, "camera": 2, "boxes": []})"
        << "\n"
        << R"({"stamp": 1.2, "camera": 1, "boxes": [[10, 10, 500, 90, 0.9, "person"]]})"
        << "\n";
  }
  // Camera 1 has a smaller image: the last line's box is outside it.
  const Det2dReadResult r = readDet2d(path, {{640, 480}, {320, 240}});
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.frames[0].camera, 0);
  EXPECT_EQ(r.frames[1].camera, 1);
  EXPECT_EQ(r.skipped, 3);
  EXPECT_TRUE(contains(r.warnings[0], ":3: stamp")) << r.warnings[0];
  EXPECT_TRUE(contains(r.warnings[1], ":4: \"camera\"")) << r.warnings[1];
  EXPECT_TRUE(contains(r.warnings[2], ":5: boxes[0]")) << r.warnings[2];
  EXPECT_TRUE(contains(toDet2dLine(r.frames[1]), "\"camera\":1"));
  EXPECT_FALSE(contains(toDet2dLine(r.frames[0]), "camera"));
}
