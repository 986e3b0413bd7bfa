// YOLO color detection (Yolo-Fastest 1.1, OpenCV DNN) on the darknet package's 640 × 424
// person.jpg, at network inputs 320 and 416 (paper Table II: 34 ms on Orin NX): one OpenCV
// thread, and BM_YoloThreads with the given threads (color.threads 0, the default, leaves
// OpenCV's one per core); with model:1 the one-class body model.
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "lvdot/color/yolo_detector.hpp"

namespace {

void runYolo(benchmark::State& state, lvdot::YoloConfig config) {
  if (lvdot::findModelDir(config).empty()) {
    // It ships in models/ beside the build and install trees: missing means a broken tree.
    state.SkipWithError(
        "no YOLO model found beside lvdot_bench (models/yolo-fastest-1.1) "
        "nor in LVDOT_MODEL_DIR");
    return;
  }
  const lvdot::ColorImage image{0.0, cv::imread("/usr/share/darknet/data/person.jpg")};
  if (image.image.empty()) {
    state.SkipWithError("/usr/share/darknet/data/person.jpg missing (package darknet)");
    return;
  }
  const int threads_before = cv::getNumThreads();
  {
    lvdot::YoloDetector detector(config);
    std::size_t boxes = 0;
    for (auto _ : state) {
      boxes = detector.detect(image).boxes.size();
      benchmark::DoNotOptimize(boxes);
    }
    state.counters["boxes"] = static_cast<double>(boxes);
  }
  cv::setNumThreads(threads_before);  // process-wide: the next benchmark starts as this did
}

void BM_Yolo(benchmark::State& state) {
  lvdot::YoloConfig config;
  config.input_size = static_cast<int>(state.range(0));
  config.threads = 1;
  runYolo(state, config);
}
BENCHMARK(BM_Yolo)->Arg(320)->Arg(416)->Unit(benchmark::kMillisecond);

void BM_YoloThreads(benchmark::State& state) {
  lvdot::YoloConfig config;
  config.input_size = 320;
  config.threads = static_cast<int>(state.range(0));
  if (state.range(1) == 1) {
    config.cfg = "yolo-fastest-1.1_body.cfg";
    config.weights = "yolo-fastest-1.1_body.weights";
    config.names = "body.names";
    config.classes = {"body"};
  }
  runYolo(state, config);
}
BENCHMARK(BM_YoloThreads)
    ->ArgNames({"threads", "model"})
    ->Args({1, 1})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
