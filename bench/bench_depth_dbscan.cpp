// Depth-camera DBSCAN detection on a simulated 640 × 480 office frame, depth decoding, and
// the DBSCAN/U-depth ensemble (issue target: DBSCAN + U-depth + ensemble ≤ 3 ms).
#include <benchmark/benchmark.h>

#include <cstring>

#include "lvdot/config.hpp"
#include "lvdot/core/rng.hpp"
#include "lvdot/depth/depth_dbscan_detector.hpp"
#include "lvdot/depth/depth_image.hpp"
#include "lvdot/depth/ensemble.hpp"
#include "sim_frames.hpp"

namespace {

using lvdot::bench::DepthFixture;

const DepthFixture& officeFrame() {
  static const DepthFixture f = lvdot::bench::officeDepthFrame(40);
  return f;
}

void BM_DepthDbscan(benchmark::State& state) {
  const lvdot::Config config;
  const lvdot::DepthDbscanDetector detector(lvdot::DepthDetectorConfig{}, config.whole_box);
  const DepthFixture& f = officeFrame();
  std::size_t boxes = 0, points = 0;
  for (auto _ : state) {
    const auto out = detector.detect(f.frame, f.camera, f.world_from_camera);
    boxes = out.detections.size();
    points = out.cloud.size();
    benchmark::DoNotOptimize(boxes);
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["boxes"] = static_cast<double>(boxes);
}
BENCHMARK(BM_DepthDbscan)->Unit(benchmark::kMillisecond);

void BM_DepthDbscanFilter(benchmark::State& state) {
  const lvdot::DepthDbscanDetector detector(lvdot::DepthDetectorConfig{}, lvdot::WholeBoxConfig{});
  const DepthFixture& f = officeFrame();
  for (auto _ : state)
    benchmark::DoNotOptimize(detector.filter(f.frame, f.camera, f.world_from_camera).size());
}
BENCHMARK(BM_DepthDbscanFilter)->Unit(benchmark::kMillisecond);

// The office frame as a RealSense publishes it: 16UC1 millimetres.
void BM_DecodeDepth16UC1(benchmark::State& state) {
  const DepthFixture& f = officeFrame();
  const int w = f.frame.depth.cols, h = f.frame.depth.rows;
  std::vector<std::uint8_t> data(static_cast<std::size_t>(w) * h * 2);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const auto mm = static_cast<std::uint16_t>(f.frame.depth.at<float>(v, u) * 1000.0f + 0.5f);
      std::memcpy(&data[2 * (static_cast<std::size_t>(v) * w + u)], &mm, 2);
    }
  }
  for (auto _ : state) {
    const lvdot::DepthFrame out =
        lvdot::decodeDepth("16UC1", w, h, 2 * w, data.data(), data.size(), false, 0.0);
    benchmark::DoNotOptimize(out.depth.data);
  }
}
BENCHMARK(BM_DecodeDepth16UC1)->Unit(benchmark::kMillisecond);

// Ten people-sized detections per detector, the U-depth ones jittered by a few
// centimetres, 100 points each (the merge copies the DBSCAN points).
void BM_Ensemble(benchmark::State& state) {
  lvdot::Rng rng(7);
  std::vector<lvdot::Detection> dbscan, udepth;
  for (int i = 0; i < 10; ++i) {
    lvdot::Detection d;
    d.box = lvdot::Box3{Eigen::Vector3d(1.0 + 0.8 * i, rng.uniform(-2, 2), 0.85),
                        Eigen::Vector3d(0.5, 0.5, 1.7)};
    d.visible = d.box;
    d.points.assign(100, d.box.center.cast<float>());
    lvdot::Detection u = d;
    const double dx = rng.uniform(-0.1, 0.1);  // sequenced: arguments' order is unspecified
    u.box.center += Eigen::Vector3d(dx, rng.uniform(-0.1, 0.1), 0.0);
    u.points.clear();
    dbscan.push_back(std::move(d));
    udepth.push_back(std::move(u));
  }
  std::size_t kept = 0;
  for (auto _ : state) {
    kept = lvdot::ensemble(dbscan, udepth, lvdot::EnsembleConfig{}).size();
    benchmark::DoNotOptimize(kept);
  }
  state.counters["kept"] = static_cast<double>(kept);
}
BENCHMARK(BM_Ensemble)->Unit(benchmark::kMicrosecond);

}  // namespace
