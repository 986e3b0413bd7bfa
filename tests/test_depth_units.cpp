// Depth frames held as CV_16UC1 units (a 16UC1 image kept as it came) give, in every
// consumer, exactly what the CV_32FC1 frame of the same metres gives: the detectors, the
// floor's samples, the pictures of the video and of the recorded results.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "lvdot/config.hpp"
#include "lvdot/core/depth_pixels.hpp"
#include "lvdot/core/floor.hpp"
#include "lvdot/depth/depth_dbscan_detector.hpp"
#include "lvdot/depth/udepth_detector.hpp"
#include "lvdot/io/result_recorder.hpp"
#include "lvdot/sim/simulator.hpp"
#include "lvdot/viz/video_frame.hpp"
#include "sim_fixtures.hpp"

namespace lvdot {
namespace {

constexpr float kScale = 0.001f;  // millimetres

// The simulator's noisy D435i frame `k` of a person 3 m ahead and one at (2, 1.2), with the
// depth camera's pose.
struct SimFrame {
  DepthFrame metres;  // CV_32FC1 as the simulator renders it
  Pose world_from_camera;
  PinholeCamera camera;
};

SimFrame simFrame(int k) {
  sim::World w = sim::test::bareWorld(8.0);
  w.people = {sim::test::standing(1, 3.0, 0.0), sim::test::standing(2, 2.0, 1.2)};
  sim::SimOptions o;
  o.duration = 1.0;
  const sim::Simulator sim(w, Config{}.rig.toRig(), o);
  const CameraRig& cam = sim.rig().cameras[0];
  return {sim.depthFrame(k).frame,
          w.robotPose(sim.timeOf(sim::Simulator::kDepth, k)) * cam.body_from_depth, cam.depth};
}

// The frame's depths rounded to millimetres, as a 16UC1 driver sends them ...
DepthFrame unitsOf(const DepthFrame& metres) {
  DepthFrame f = metres;
  f.depth = cv::Mat(metres.depth.size(), CV_16UC1);
  f.metres_per_unit = kScale;
  for (int v = 0; v < f.depth.rows; ++v)
    for (int u = 0; u < f.depth.cols; ++u) {
      const float z = metres.depth.at<float>(v, u);
      const long mm = std::isfinite(z) && z > 0.0f ? std::lround(z / kScale) : 0;
      f.depth.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::min(mm, 65535L));
    }
  return f;
}

// ... and those units' metres as floats, what the decoder made of them before.
DepthFrame metresOf(const DepthFrame& units) {
  DepthFrame f = units;
  f.depth = cv::Mat(units.depth.size(), CV_32FC1);
  f.metres_per_unit = 0.0f;
  for (int v = 0; v < f.depth.rows; ++v)
    for (int u = 0; u < f.depth.cols; ++u)
      f.depth.at<float>(v, u) = static_cast<float>(units.depth.at<std::uint16_t>(v, u)) * kScale;
  return f;
}

void expectSameBoxes(const std::vector<Detection>& a, const std::vector<Detection>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].box.center, b[i].box.center) << i;
    EXPECT_EQ(a[i].box.size, b[i].box.size) << i;
    EXPECT_EQ(a[i].visible.center, b[i].visible.center) << i;
    EXPECT_EQ(a[i].points, b[i].points) << i;
  }
}

TEST(DepthUnits, MetresOfAUnitAreTheUnitsTimesTheScale) {
  EXPECT_EQ(metres(std::uint16_t{1500}, kScale), 1500.0f * kScale);
  EXPECT_EQ(metres(std::uint16_t{0}, kScale), 0.0f);
  EXPECT_EQ(metres(2.25f, 0.5f), 2.25f);  // floats are metres already
  cv::Mat units(1, 3, CV_16UC1);
  units.at<std::uint16_t>(0, 0) = 1;
  units.at<std::uint16_t>(0, 1) = 65535;
  units.at<std::uint16_t>(0, 2) = 0;
  const cv::Mat m = depthMetres({units, kScale});
  ASSERT_EQ(m.type(), CV_32FC1);
  EXPECT_EQ(m.at<float>(0, 0), kScale);
  EXPECT_EQ(m.at<float>(0, 1), 65535.0f * kScale);
  EXPECT_EQ(m.at<float>(0, 2), 0.0f);
  const cv::Mat floats(2, 2, CV_32FC1, cv::Scalar(1.0f));
  EXPECT_EQ(depthMetres(floats).data, floats.data);  // shared, not copied
  cv::Mat into = floats;                             // a buffer someone else holds is never written
  depthMetres({units, kScale}, into);
  EXPECT_NE(into.data, floats.data);
  EXPECT_EQ(floats.at<float>(0, 0), 1.0f);
}

TEST(DepthUnits, DbscanDepthGivesTheSameDetections) {
  const SimFrame s = simFrame(2);
  const DepthFrame units = unitsOf(s.metres), floats = metresOf(units);
  const DepthDbscanDetector det(DepthDetectorConfig{}, Config{}.whole_box);
  const DepthDetections a = det.detect(units, s.camera, s.world_from_camera);
  const DepthDetections b = det.detect(floats, s.camera, s.world_from_camera);
  ASSERT_FALSE(b.detections.empty());
  EXPECT_EQ(a.cloud, b.cloud);
  expectSameBoxes(a.detections, b.detections);
}

TEST(DepthUnits, UDepthGivesTheSameDetectionsMapAndImageBoxes) {
  const SimFrame s = simFrame(2);
  const DepthFrame units = unitsOf(s.metres), floats = metresOf(units);
  UDepthConfig config;
  config.keep_map = true;
  const UDepthDetector det(config, Config{}.whole_box);
  const UDepthResult a = det.detect(units, s.camera, s.world_from_camera);
  const UDepthResult b = det.detect(floats, s.camera, s.world_from_camera);
  ASSERT_FALSE(b.detections.empty());
  expectSameBoxes(a.detections, b.detections);
  ASSERT_EQ(a.image_boxes.size(), b.image_boxes.size());
  for (std::size_t i = 0; i < a.image_boxes.size(); ++i) {
    EXPECT_EQ(a.image_boxes[i].x1, b.image_boxes[i].x1);
    EXPECT_EQ(a.image_boxes[i].y2, b.image_boxes[i].y2);
  }
  EXPECT_EQ(a.regions.size(), b.regions.size());
  EXPECT_EQ(cv::norm(a.umap, b.umap, cv::NORM_INF), 0.0);
}

TEST(DepthUnits, FloorSamplesAreTheSame) {
  const SimFrame s = simFrame(1);
  const DepthFrame units = unitsOf(s.metres), floats = metresOf(units);
  Cloud a, b;
  appendDepthSamples(units, s.camera, s.world_from_camera, 8, 5.0, a);
  appendDepthSamples(floats, s.camera, s.world_from_camera, 8, 5.0, b);
  ASSERT_GT(b.size(), 100u);
  EXPECT_EQ(a, b);
}

TEST(DepthUnits, VideoFrameIsTheSame) {
  const SimFrame s = simFrame(0);
  const DepthFrame units = unitsOf(s.metres), floats = metresOf(units);
  VideoScene scene;
  scene.camera = s.camera;
  scene.image = floats.depth;
  // Two renderers, both alive: the second's frame is not the first's buffer drawn before.
  VideoRenderer floats_renderer{VideoConfig{}}, units_renderer{VideoConfig{}};
  const cv::Mat& b = floats_renderer.render(scene);
  scene.image = units.depth;
  scene.metres_per_unit = units.metres_per_unit;
  const cv::Mat& a = units_renderer.render(scene);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(b, cv::NORM_INF), 0.0);  // a picture, not a blank
}

// The recorder's picture of a depth shot, whatever the frame's type.
class Pictures : public RecordBackend {
 public:
  explicit Pictures(std::shared_ptr<std::vector<cv::Mat>> out) : out_(std::move(out)) {}
  void input(const SensorMessage&) override {}
  void obstacles(const ObstacleFrame&) override {}
  void image(const ColorImage& picture, bool) override { out_->push_back(picture.image.clone()); }
  void close() override {}
  std::string path() const override { return "pictures"; }

 private:
  std::shared_ptr<std::vector<cv::Mat>> out_;
};

cv::Mat recordedPicture(const DepthFrame& frame) {
  auto pictures = std::make_shared<std::vector<cv::Mat>>();
  auto sink = makeResultRecorder(std::make_unique<Pictures>(pictures), RecorderConfig{},
                                 Config{}.rig.toRig());
  sink->message(frame, 0.5);
  ObstacleFrame out;
  out.stamp = frame.stamp;
  sink->frame(out, nullptr);
  sink->finish();
  return pictures->size() == 1 ? pictures->front() : cv::Mat();
}

TEST(DepthUnits, RecordedPictureIsTheSame) {
  const SimFrame s = simFrame(0);
  DepthFrame units = unitsOf(s.metres);
  units.stamp = 1.0;
  const DepthFrame floats = metresOf(units);
  const cv::Mat a = recordedPicture(units), b = recordedPicture(floats);
  ASSERT_FALSE(b.empty());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(b, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace lvdot
