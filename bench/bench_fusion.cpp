// LiDAR-visual fusion of N LiDAR boxes (~60 points each, people on a 5 × 4 grid in front of
// the camera), N visual boxes of the same objects shifted a little (every fifth missing,
// plus false positives), and one color camera's person boxes for every object in view.
#include <benchmark/benchmark.h>

#include <cmath>

#include "lvdot/core/rng.hpp"
#include "lvdot/fusion/fusion.hpp"

namespace {

using namespace lvdot;

Cloud personPoints(const Eigen::Vector3d& c, Rng& rng) {
  Cloud pts;
  for (double z = 0.1; z < 1.7; z += 0.1)
    for (int a = -2; a <= 2; ++a) {
      const double angle = 3.14159265 + a * 0.35;
      const double dx = rng.normal(0, 0.01);  // sequenced: arguments' order is unspecified
      pts.emplace_back(static_cast<float>(c.x() + 0.25 * std::cos(angle) + dx),
                       static_cast<float>(c.y() + 0.25 * std::sin(angle) + rng.normal(0, 0.01)),
                       static_cast<float>(z));
    }
  return pts;
}

Detection detectionOf(Cloud pts, std::uint8_t source) {
  Detection d;
  d.visible = boundingBox(pts);
  d.box = estimateWholeBox(pts, Eigen::Vector3d(0, 0, 0.5), WholeBoxConfig{});
  d.points = std::move(pts);
  d.sources = source;
  return d;
}

FusionInput makeInput(int n) {
  Rng rng(7);
  FusionInput in;
  in.viewpoint = Eigen::Vector3d(0, 0, 0.5);
  CameraView view;
  view.camera = PinholeCamera{615.0, 615.0, 320.0, 240.0, 640, 480};
  Pose world_from_camera = Pose::Identity();
  world_from_camera.linear() = bodyToOpticalRotation();
  world_from_camera.translation() = Eigen::Vector3d(0.1, 0, 0.5);
  view.camera_from_world = world_from_camera.inverse();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d c(2.0 + 1.0 * (i / 5), -2.0 + 1.0 * (i % 5), 0.0);
    in.lidar.push_back(detectionOf(personPoints(c, rng), kFromLidar));
    if (i % 5 != 4) {
      const double dx = rng.normal(0, 0.05);  // sequenced
      const Eigen::Vector3d shift(dx, rng.normal(0, 0.05), 0.0);
      in.visual.push_back(detectionOf(personPoints(c + shift, rng), kFromDepth));
    }
    if (auto rect = view.camera.projectBox(in.lidar.back().box, view.camera_from_world))
      view.boxes.push_back(Detection2D{*rect, 0.8, "person"});
  }
  for (int k = 0; k < n / 5; ++k)  // unconfirmed visual boxes
    in.visual.push_back(detectionOf(personPoints(Eigen::Vector3d(1.5 + k, 3.0, 0.0), rng), 2));
  in.views.push_back(std::move(view));
  return in;
}

void BM_Fusion(benchmark::State& state) {
  const FusionInput in = makeInput(static_cast<int>(state.range(0)));
  const FusionConfig config;
  std::size_t boxes = 0;
  for (auto _ : state) {
    FusionResult r = fuse(in, config, WholeBoxConfig{});
    boxes = r.detections.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["boxes_out"] = static_cast<double>(boxes);
}
BENCHMARK(BM_Fusion)->Arg(5)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);

}  // namespace
