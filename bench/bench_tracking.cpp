// Tracker cost per update: N obstacles of ~50 points each, half of them standing, half
// moving on small circles, and a 3000-point scene cloud (obstacle points plus background).
// Steady state: the tracker has seen a full cycle of frames before timing starts. Standing
// obstacles run the displacement check every frame; moving ones until they are dynamic.
#include <benchmark/benchmark.h>

#include <cmath>

#include "lvdot/core/rng.hpp"
#include "lvdot/tracking/tracker.hpp"

namespace {

using namespace lvdot;

constexpr int kCycle = 100;  // frames per revolution (10 s at 10 Hz): frames repeat exactly
constexpr int kScenePoints = 3000;

// ~50 points on the sensor-facing side of a 0.5 × 0.5 × 1.3 m box, 0.1 m spacing.
Cloud obstaclePoints(const Eigen::Vector3d& c, Rng& rng) {
  Cloud pts;
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 13; ++k) {
      if (rng.bernoulli(0.2)) continue;
      const double dx = rng.uniform(-0.02, 0.02);  // sequenced: arguments' order is unspecified
      pts.emplace_back(c.x() - 0.2 + 0.1 * i + dx, c.y() - 0.25,
                       c.z() - 0.6 + 0.1 * k + rng.uniform(-0.02, 0.02));
    }
  return pts;
}

struct Scenario {
  std::vector<DetectionFrame> frames;
  std::vector<Cloud> scenes;
};

Scenario makeScenario(int obstacles) {
  Rng rng(42);
  Scenario s;
  const int cols = static_cast<int>(std::ceil(std::sqrt(obstacles)));
  for (int f = 0; f < kCycle; ++f) {
    DetectionFrame frame;
    Cloud scene;
    const double phase = 2.0 * M_PI * f / kCycle;
    for (int o = 0; o < obstacles; ++o) {
      const double radius = (o % 2 == 0) ? 0.5 : 0.0;  // every other one stands still
      const Eigen::Vector3d c(2.0 * (o % cols) + radius * std::cos(phase),
                              3.0 + 2.0 * (o / cols) + radius * std::sin(phase), 0.65);
      Detection d;
      d.points = obstaclePoints(c, rng);
      d.box = Box3{c, {0.5, 0.5, 1.3}};
      d.visible = boundingBox(d.points);
      d.sources = kFromLidar;
      scene.insert(scene.end(), d.points.begin(), d.points.end());
      frame.detections.push_back(std::move(d));
    }
    while (static_cast<int>(scene.size()) < kScenePoints) {  // background: floor-level clutter
      const double x = rng.uniform(-10, 10), y = rng.uniform(-10, 10);  // sequenced
      scene.emplace_back(x, y, rng.uniform(0, 0.2));
    }
    s.frames.push_back(std::move(frame));
    s.scenes.push_back(std::move(scene));
  }
  return s;
}

void BM_Tracking(benchmark::State& state) {
  Scenario s = makeScenario(static_cast<int>(state.range(0)));
  Tracker tracker;
  long k = 0;
  auto step = [&] {
    const int f = static_cast<int>(k % kCycle);
    s.frames[f].stamp = 0.1 * static_cast<double>(k);
    ++k;
    return tracker.update(s.frames[f], &s.scenes[f]);
  };
  for (int i = 0; i < kCycle; ++i) step();
  std::size_t reported = 0;
  for (auto _ : state) {
    const ObstacleFrame out = step();
    reported += out.obstacles.size();
    benchmark::DoNotOptimize(out);
  }
  state.counters["obstacles"] =
      benchmark::Counter(static_cast<double>(reported), benchmark::Counter::kAvgIterations);
  state.counters["tracks"] = static_cast<double>(tracker.tracks().size());
}

}  // namespace

BENCHMARK(BM_Tracking)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);
