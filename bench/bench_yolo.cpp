// YOLO color detection (Yolo-Fastest 1.1, OpenCV DNN, one thread) on the darknet package's
// 640 × 424 person.jpg, at network inputs 320 and 416 (paper Table II: 34 ms on Orin NX).
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>

#include "lvdot/color/yolo_detector.hpp"

namespace {

void BM_Yolo(benchmark::State& state) {
  lvdot::YoloConfig config;
  config.input_size = static_cast<int>(state.range(0));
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
  lvdot::YoloDetector detector(config);
  std::size_t boxes = 0;
  for (auto _ : state) {
    boxes = detector.detect(image).boxes.size();
    benchmark::DoNotOptimize(boxes);
  }
  state.counters["boxes"] = static_cast<double>(boxes);
}
BENCHMARK(BM_Yolo)->Arg(320)->Arg(416)->Unit(benchmark::kMillisecond);

}  // namespace
