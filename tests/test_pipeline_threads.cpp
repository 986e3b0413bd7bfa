// The detectors' worker pool (core/worker_pool.hpp) and issue 14's rule for it: a fusion
// tick's LiDAR, depth and color detection on two threads give the same output frames, byte
// for byte, as on one.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "lvdot/color/yolo_detector.hpp"
#include "lvdot/core/worker_pool.hpp"
#include "lvdot/io/run_report.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot/sim/simulator.hpp"
#include "yolo_fixtures.hpp"

namespace lvdot {
namespace {

using namespace lvdot::testing;

TEST(WorkerPool, RunsEveryTaskOnceInEveryBatch) {
  WorkerPool pool(3);
  EXPECT_EQ(pool.threads(), 3);
  std::vector<std::atomic<int>> runs(5);
  std::vector<std::function<void()>> tasks;
  for (std::size_t i = 0; i < runs.size(); ++i) tasks.emplace_back([&runs, i] { ++runs[i]; });
  for (int batch = 0; batch < 200; ++batch) pool.run(tasks);
  for (const std::atomic<int>& r : runs) EXPECT_EQ(r.load(), 200);
  pool.run({});  // nothing to do is no error
}

TEST(WorkerPool, UsesItsWorkersAndOneThreadIsTheCallerInOrder) {
  const auto threadsSeen = [](WorkerPool& pool) {
    std::vector<std::thread::id> ids(2);
    std::atomic<int> started{0};
    // Each task waits for the other to start, so two threads must run them (or, on one
    // thread, the first gives up waiting after a while and the second runs after it).
    const auto task = [&](int i) {
      ++started;
      for (int spin = 0; spin < 2000 && started.load() < 2; ++spin)
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      ids[static_cast<std::size_t>(i)] = std::this_thread::get_id();
    };
    pool.run({[&] { task(0); }, [&] { task(1); }});
    return ids;
  };
  WorkerPool two(2);
  const std::vector<std::thread::id> parallel = threadsSeen(two);
  EXPECT_NE(parallel[0], parallel[1]);

  WorkerPool one(1);
  EXPECT_EQ(one.threads(), 1);
  const std::vector<std::thread::id> serial = threadsSeen(one);
  EXPECT_EQ(serial[0], std::this_thread::get_id());
  EXPECT_EQ(serial[1], std::this_thread::get_id());
  std::vector<int> order;
  one.run({[&] { order.push_back(0); }, [&] { order.push_back(1); }, [&] { order.push_back(2); }});
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
}

TEST(WorkerPool, RethrowsTheFirstFailingTaskAfterAllHaveEnded) {
  for (const int threads : {1, 2}) {
    WorkerPool pool(threads);
    std::atomic<int> ended{0};
    const auto fail = [&](const char* what) {
      ++ended;
      throw std::runtime_error(what);
    };
    try {
      pool.run({[&] { ++ended; }, [&] { fail("second"); }, [&] { fail("third"); }});
      ADD_FAILURE() << "no exception on " << threads << " thread(s)";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "second") << threads << " thread(s)";
    }
    EXPECT_EQ(ended.load(), 3) << threads << " thread(s)";
    pool.run({[&] { ++ended; }, [&] { ++ended; }});  // still usable after a failure
    EXPECT_EQ(ended.load(), 5);
  }
}

TEST(WorkerPool, ThreadsAreCappedByTheTasks) {
  EXPECT_EQ(poolThreads(1, 3), 1);
  EXPECT_EQ(poolThreads(2, 3), 2);
  EXPECT_EQ(poolThreads(8, 3), 3);
  EXPECT_EQ(poolThreads(2, 1), 1);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EQ(poolThreads(0, 3), std::min(cores, 3));
  EXPECT_EQ(poolThreads(0, 0), 1);
}

struct Output {
  std::vector<std::string> lines;  // tracks.jsonl
  PipelineCounters counters;
  std::vector<std::string> stages;  // timing.json's, in order
  int threads = 0;
  long yolo_boxes = 0;
};

// Every depth frame gets a color image of its stamp: the darknet photo, mirrored every
// other frame, so YOLO's boxes change between frames.
std::optional<ColorImage> colorFor(const SensorMessage& msg, const CameraRig& camera) {
  const auto* depth = std::get_if<DepthFrame>(&msg);
  if (!depth) return std::nullopt;
  static const cv::Mat photo = cv::imread(kPersonJpg, cv::IMREAD_COLOR);
  ColorImage image{depth->stamp, cv::Mat(), depth->camera};
  cv::resize(photo, image.image, cv::Size(camera.color.width, camera.color.height));
  if (static_cast<long>(depth->stamp * 15.0 + 0.5) % 2 == 1) cv::flip(image.image, image.image, 1);
  return image;
}

// YOLO, counting the boxes it found (so the test knows the color stage had work).
class CountingYolo : public Detector2D {
 public:
  CountingYolo(const YoloConfig& config, long& boxes) : yolo_(config), boxes_(boxes) {}
  Detections2D detect(const ColorImage& image) override {
    Detections2D out = yolo_.detect(image);
    boxes_ += static_cast<long>(out.boxes.size());
    return out;
  }

 private:
  YoloDetector yolo_;
  long& boxes_;
};

// Office seed 1, fused: LiDAR, depth, and 2D boxes from the simulated person detector or,
// with `yolo`, YOLO on color images.
Output runFused(int threads, bool yolo, double duration) {
  Config config;
  config.pipeline.threads = threads;
  sim::SimOptions options;
  options.duration = duration;
  options.color.enabled = !yolo;
  const SensorRig rig = config.rig.toRig();
  sim::Simulator simulator("office", 1, rig, options);
  Output out;
  Pipeline pipeline(config, Mode::kFused,
                    yolo ? std::make_unique<CountingYolo>(config.color, out.yolo_boxes) : nullptr);
  const auto take = [&](const std::vector<ObstacleFrame>& frames) {
    for (const ObstacleFrame& f : frames) out.lines.push_back(toJsonLine(f));
  };
  while (auto msg = simulator.next()) {
    take(pipeline.process(*msg));
    if (!yolo) continue;
    if (auto image = colorFor(*msg, rig.cameras.front())) take(pipeline.process(*image));
  }
  take(pipeline.flush());
  out.counters = pipeline.counters();
  out.stages = pipeline.timings().stages();
  out.threads = pipeline.threads();
  return out;
}

void expectSame(const Output& one, const Output& two) {
  EXPECT_EQ(one.threads, 1);
  EXPECT_EQ(two.threads, 2);
  ASSERT_EQ(one.lines.size(), two.lines.size());
  for (std::size_t i = 0; i < one.lines.size(); ++i)
    ASSERT_EQ(one.lines[i], two.lines[i]) << "frame " << i;
  EXPECT_EQ(toJson(one.counters).dump(), toJson(two.counters).dump());
  EXPECT_EQ(one.stages, two.stages);
  EXPECT_EQ(one.yolo_boxes, two.yolo_boxes);
  // The ticks had all three detectors' work to share.
  EXPECT_GT(one.counters.scans_processed, 0);
  EXPECT_GT(one.counters.depth_processed, 0);
  EXPECT_GT(one.counters.boxes_processed, 0);
}

TEST(PipelineThreads, FusedSceneWithDepthAndBoxesIsTheSameOnOneAndTwoThreads) {
  const Output one = runFused(1, false, 6.0), two = runFused(2, false, 6.0);
  expectSame(one, two);
  EXPECT_GT(one.counters.persons, 0);
  EXPECT_EQ(one.stages, (std::vector<std::string>{"lidar detection", "depth detection", "fusion",
                                                  "tracking", "frame"}));
}

TEST(PipelineThreads, FusedSceneWithYoloIsTheSameOnOneAndTwoThreads) {
  REQUIRE_MODEL();
  const Output one = runFused(1, true, 3.0), two = runFused(2, true, 3.0);
  expectSame(one, two);
  EXPECT_GT(one.counters.color_images, 0);
  EXPECT_EQ(one.counters.color_images_undetected, 0);
  EXPECT_GT(one.yolo_boxes, 0);
}

}  // namespace
}  // namespace lvdot
