// Issue 11's rate test: the same simulated scenes with the LiDAR at 10 Hz (20k points a
// scan) and at 20 Hz (10k), and the camera at 15 Hz and 30 Hz, score within 0.02 F1 of
// each other at IoU 0.3, 0.5 and 0.7. The windows are in seconds (dynamic, tracker) and a
// 20 Hz scan is clustered with the one before it (lidar.integration_s).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "lvdot/eval/metrics.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot/sim/simulator.hpp"

namespace lvdot {
namespace {

constexpr double kDuration = 20.0;  // s of each scene

struct Rates {
  double lidar_hz = 10.0;
  double camera_hz = 15.0;
};

// The four presets' first seeds, counts summed (as `lvdot sweep --seeds 1` sums them): one
// scene alone moves by up to 0.03 F1 between rates, the four together by under 0.01.
EvalResult score(Mode mode, const Rates& rates, const Config& config = {}) {
  std::vector<EvalResult> runs;
  for (const std::string scenario : {"office", "corridor", "crowd", "moving_robot"}) {
    sim::SimOptions options;
    options.duration = kDuration;
    options.depth.enabled = options.color.enabled = mode != Mode::kLidar;
    options.lidar.rate = rates.lidar_hz;
    options.lidar.points = static_cast<int>(std::lround(200000.0 / rates.lidar_hz));
    options.depth.rate = options.color.rate = rates.camera_hz;
    sim::Simulator simulator(scenario, 1, config.rig.toRig(), options);
    Pipeline pipeline(config, mode);
    std::vector<ObstacleFrame> frames;
    while (auto msg = simulator.next())
      for (auto& f : pipeline.process(*msg)) frames.push_back(std::move(f));
    for (auto& f : pipeline.flush()) frames.push_back(std::move(f));
    runs.push_back(evaluate(simulator.truth(), frames));
  }
  const EvalResult all = combine(runs);
  std::cout << toString(mode) << " LiDAR " << rates.lidar_hz << " Hz, camera " << rates.camera_hz
            << " Hz: F1 " << all.main[0].f1 << " " << all.main[1].f1 << " " << all.main[2].f1
            << "\n";
  return all;
}

void expectClose(const EvalResult& a, const EvalResult& b) {
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(a.main[i].f1, b.main[i].f1, 0.02) << "IoU #" << i;
}

TEST(RateScene, LidarAt20HzScoresAsAt10Hz) {
  expectClose(score(Mode::kLidar, {10.0, 15.0}), score(Mode::kLidar, {20.0, 15.0}));
}

TEST(RateScene, FusedAt20HzLidarAnd30HzCameraScoresAsAt10And15) {
  const EvalResult base = score(Mode::kFused, {10.0, 15.0});
  expectClose(base, score(Mode::kFused, {20.0, 15.0}));
  expectClose(base, score(Mode::kFused, {10.0, 30.0}));
}

TEST(RateScene, CameraAt30HzScoresAsAt15Hz) {
  expectClose(score(Mode::kCamera, {10.0, 15.0}), score(Mode::kCamera, {10.0, 30.0}));
}

}  // namespace
}  // namespace lvdot
