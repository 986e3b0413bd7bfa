// The fused mode of the pipeline: multi-rate timing, stale 2D boxes, accuracy over LiDAR.
#include <gtest/gtest.h>

#include "lvdot/eval/metrics.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot/sim/simulator.hpp"
#include "pipeline_fixtures.hpp"

using namespace lvdot;

namespace {

using FusedRun = test::SimRun;

FusedRun simulate(Mode mode, const std::string& scenario, std::uint64_t seed, double duration) {
  return test::simulateRun(Config{}, mode, scenario, seed, duration, mode != Mode::kLidar);
}

// A person standing 3 m ahead of the LiDAR, as its points (LiDAR frame, 2 cm apart).
Cloud personCloud() {
  Cloud pts;
  for (double z = -0.05; z < 1.6; z += 0.02)
    for (int a = -8; a <= 8; ++a) {
      const double angle = 3.14159265 + a * 3.14159265 / 16.0;
      pts.emplace_back(static_cast<float>(3.0 + 0.25 * std::cos(angle)),
                       static_cast<float>(0.25 * std::sin(angle)), static_cast<float>(z - 0.1));
    }
  return pts;
}

// Odometry at rest from 0 to 1 s and one scan of the person at 0.5 s; the 2D boxes (if any)
// at `boxes_stamp`. Returns the pipeline after flushing.
PipelineCounters runWithBoxes(std::optional<double> boxes_stamp, Box2 box) {
  Pipeline p(Config{}, Mode::kFused);
  bool scan_sent = false, boxes_sent = !boxes_stamp;
  for (int i = 0; i <= 100; ++i) {  // in stamp order: odometry, the scan, the boxes
    const double t = 0.01 * i;
    if (!scan_sent && t > 0.5) {
      p.process(LidarScan{0.5, personCloud(), {}});
      scan_sent = true;
    }
    if (!boxes_sent && t > *boxes_stamp) {
      p.process(Detections2D{*boxes_stamp, {Detection2D{box, 0.9, "person"}}, 0});
      boxes_sent = true;
    }
    p.process(OdometryMsg{t, Pose::Identity()});
  }
  p.flush();
  return p.counters();
}

}  // namespace

TEST(PipelineFusion, TwoDBoxesOlderThanTheirLifetimeAreIgnored) {
  // Where the person's whole box falls in the color image, found from a run without boxes.
  Pipeline probe(Config{}, Mode::kFused);
  for (int i = 0; i <= 100; ++i) probe.process(OdometryMsg{0.01 * i, Pose::Identity()});
  probe.process(LidarScan{0.5, personCloud(), {}});
  probe.flush();
  ASSERT_EQ(probe.last().detections.size(), 1u);
  const SensorRig rig = Config{}.rig.toRig();
  const auto rect = rig.cameras[0].color.projectBox(probe.last().detections[0].box,
                                                    rig.cameras[0].body_from_color.inverse());
  ASSERT_TRUE(rect.has_value());

  const double lifetime = Config{}.pipeline.boxes_lifetime;
  const PipelineCounters fresh = runWithBoxes(0.5 + 0.3 * lifetime, *rect);
  EXPECT_EQ(fresh.ticks_with_boxes, 1);
  EXPECT_EQ(fresh.persons, 1);
  const PipelineCounters stale = runWithBoxes(0.5 - 1.5 * lifetime, *rect);
  EXPECT_EQ(stale.boxes_frames, 1);     // seen ...
  EXPECT_EQ(stale.boxes_processed, 0);  // ... but too old for the scan
  EXPECT_EQ(stale.ticks_with_boxes, 0);
  EXPECT_EQ(stale.persons, 0);
  const PipelineCounters future = runWithBoxes(0.5 + 1.5 * lifetime, *rect);
  EXPECT_EQ(future.ticks_with_boxes, 0);
}

TEST(PipelineFusion, OutputRunsAtTheCameraRateInStampOrder) {
  const FusedRun run = simulate(Mode::kFused, "office", 1, 4.0);
  EXPECT_EQ(run.counters.scans_processed, 40);
  EXPECT_EQ(run.counters.depth_frames, 60);
  EXPECT_EQ(run.counters.depth_processed, 40);  // the depth frame nearest each scan
  EXPECT_GT(run.counters.ticks_with_visual, 35);
  EXPECT_GT(run.counters.ticks_with_boxes, 35);
  // One frame per scan and one per depth frame (the first depth frame precedes any track).
  EXPECT_GE(run.counters.frames_out, 99);
  ASSERT_EQ(static_cast<long>(run.frames.size()), run.counters.frames_out);
  for (std::size_t i = 1; i < run.frames.size(); ++i)
    EXPECT_LT(run.frames[i - 1].stamp, run.frames[i].stamp) << "frame " << i;
}

TEST(PipelineFusion, SameSeedGivesIdenticalTracks) {
  const FusedRun a = simulate(Mode::kFused, "crowd", 3, 3.0);
  const FusedRun b = simulate(Mode::kFused, "crowd", 3, 3.0);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t i = 0; i < a.frames.size(); ++i)
    EXPECT_EQ(toJsonLine(a.frames[i]), toJsonLine(b.frames[i]));
}

// The ordering on fixed seeds: fused above LiDAR-only at every IoU threshold, over
// an office and a crowd run scored as one (as the README's sweep scores its runs).
TEST(PipelineScenario, FusedBeatsLidarOnlyOnOfficeAndCrowd) {
  std::vector<EvalResult> lidar, fused;
  for (const auto& [scenario, seed] : {std::pair<std::string, int>{"office", 1}, {"crowd", 2}}) {
    const FusedRun l = simulate(Mode::kLidar, scenario, seed, 15.0);
    const FusedRun f = simulate(Mode::kFused, scenario, seed, 15.0);
    lidar.push_back(evaluate(l.truth, l.frames));
    fused.push_back(evaluate(f.truth, f.frames));
  }
  const EvalResult l = combine(lidar), f = combine(fused);
  for (const double iou : {0.3, 0.5, 0.7}) {
    EXPECT_GT(findThreshold(f, iou)->f1, findThreshold(l, iou)->f1) << "IoU " << iou;
  }
}

namespace {
// A stand-in color detector that finds one box in every image.
class OneBox : public Detector2D {
 public:
  Detections2D detect(const ColorImage& image) override {
    return Detections2D{image.stamp, {Detection2D{Box2{10, 10, 50, 100}, 0.9, "person"}}, 0};
  }
};
}  // namespace

TEST(PipelineFusion, ColorImagesGoThroughTheDetectorAndMustFitTheCamera) {
  Pipeline with(Config{}, Mode::kFused, std::make_unique<OneBox>());
  for (int i = 0; i <= 10; ++i) with.process(OdometryMsg{0.01 * i, Pose::Identity()});
  with.process(ColorImage{0.05, cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0))});
  with.process(LidarScan{0.06, personCloud(), {}});  // the tick that takes the image
  with.flush();
  EXPECT_EQ(with.counters().color_images, 1);
  EXPECT_EQ(with.counters().boxes_processed, 1);
  try {
    with.process(ColorImage{0.06, cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0))});
    FAIL() << "a 320x240 image for a 640x480 camera was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("320x240"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("640x480"), std::string::npos) << e.what();
  }
  // Without a detector color images are counted, not used.
  Pipeline without(Config{}, Mode::kFused);
  without.process(ColorImage{0.05, cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0))});
  EXPECT_EQ(without.counters().color_images_undetected, 1);
  EXPECT_EQ(without.counters().boxes_processed, 0);
}
