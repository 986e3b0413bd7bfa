// Whole visual depth detection on simulated 640 × 480 frames: both detectors and the
// ensemble (issue target: ≤ 3 ms; the paper's Table II: 10.22 ms on a Jetson Orin NX).
#include <benchmark/benchmark.h>

#include "lvdot/config.hpp"
#include "lvdot/depth/visual_depth_detector.hpp"
#include "lvdot/sim/simulator.hpp"

namespace {

struct DepthFixture {
  std::vector<lvdot::DepthFrame> frames;
  std::vector<lvdot::Pose> poses;
  lvdot::PinholeCamera camera;
};

// Ten frames spread over the office run, so the timing is not one lucky view.
const DepthFixture& officeFrames() {
  static const DepthFixture f = [] {
    const lvdot::Config config;
    lvdot::sim::SimOptions options;
    options.color.enabled = false;
    const lvdot::sim::Simulator sim("office", 1, config.rig.toRig(), options);
    DepthFixture out;
    out.camera = config.rig.toRig().cameras.front().depth;
    for (int k = 0; k < 300; k += 30) {
      out.frames.push_back(sim.depthFrame(k).frame);
      const double t = sim.timeOf(lvdot::sim::Simulator::kDepth, k);
      out.poses.push_back(sim.world().robotPose(t) *
                          config.rig.toRig().cameras.front().body_from_depth);
    }
    return out;
  }();
  return f;
}

void BM_VisualDepthDetection(benchmark::State& state) {
  lvdot::Config config;
  config.ensemble.enabled = state.range(0) != 0;
  const lvdot::VisualDepthDetector detector(config.depth, config.udepth, config.ensemble,
                                            config.whole_box);
  const DepthFixture& f = officeFrames();
  std::size_t i = 0, boxes = 0;
  for (auto _ : state) {
    const auto out = detector.detect(f.frames[i], f.camera, f.poses[i]);
    boxes += out.detections.size();
    i = (i + 1) % f.frames.size();
  }
  state.counters["boxes_per_frame"] =
      benchmark::Counter(static_cast<double>(boxes), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_VisualDepthDetection)
    ->Arg(1)
    ->Arg(0)
    ->ArgName("ensemble")
    ->Unit(benchmark::kMillisecond);

}  // namespace
