// Issue 11's floor test: the same simulated scene with the odometry's world origin 0.5 m
// above the floor, and with the LiDAR pitched 15°, scores as the plain one.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <tuple>

#include "lvdot/eval/metrics.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot/sim/simulator.hpp"

using namespace lvdot;

namespace {

constexpr double kDuration = 8.0;  // s of office, seed 1 (the pitched LiDAR's: 20 s)

struct Variant {
  double world_z_offset = 0.0;   // m, the odometry's origin above the floor
  double lidar_pitch_deg = 0.0;  // forward beams down
  std::string floor = "fixed";
  double floor_z = 0.0;  // rig.floor_z
  double duration = kDuration;
};

struct Scores {
  std::array<double, 3> f1{};  // at IoU 0.3, 0.5, 0.7
  PipelineCounters counters;
};

Scores run(Mode mode, const Variant& v) {
  Config config;
  config.pipeline.floor = v.floor;
  config.rig.floor_z = v.floor_z;
  SensorRig rig = config.rig.toRig();
  if (v.lidar_pitch_deg != 0.0)
    rig.body_from_lidar.rotate(
        Eigen::AngleAxisd(v.lidar_pitch_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()));
  config.rig.body_from_lidar = rig.body_from_lidar.matrix();  // the pipeline knows the mount
  sim::SimOptions options;
  options.duration = v.duration;
  options.depth.enabled = options.color.enabled = mode != Mode::kLidar;
  options.odometry.world_z_offset = v.world_z_offset;
  sim::Simulator simulator("office", 1, rig, options);
  Pipeline pipeline(config, mode);
  std::vector<ObstacleFrame> frames;
  while (auto msg = simulator.next())
    for (auto& f : pipeline.process(*msg)) frames.push_back(std::move(f));
  for (auto& f : pipeline.flush()) frames.push_back(std::move(f));
  const EvalResult result = evaluate(simulator.truth(), frames);
  Scores s;
  for (std::size_t i = 0; i < 3; ++i) s.f1[i] = result.main[i].f1;
  s.counters = pipeline.counters();
  std::cout << toString(mode) << " offset " << v.world_z_offset << " pitch " << v.lidar_pitch_deg
            << " floor " << v.floor << " " << v.floor_z << ": F1 " << s.f1[0] << " " << s.f1[1]
            << " " << s.f1[2] << "\n";
  return s;
}

// The plain scene (world origin on the floor, level LiDAR) with the same floor mode.
const Scores& plain(Mode mode, const std::string& floor = "fixed", double duration = kDuration) {
  static std::map<std::tuple<Mode, std::string, double>, Scores> cache;
  const auto key = std::make_tuple(mode, floor, duration);
  const auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  Variant v;
  v.floor = floor;
  v.duration = duration;
  return cache[key] = run(mode, v);
}

void expectSameScores(const Scores& a, const Scores& b, double tolerance) {
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(a.f1[i], b.f1[i], tolerance) << "IoU " << i;
}

}  // namespace

// The truth moves down with the world: the same boxes, 0.5 m lower. With rig.floor_z set
// every height band moves with it, and the scores are equal up to float rounding of the
// shifted points (a voxel boundary crossed here and there): 0.01. Today's z = 0 floor
// cuts the legs (F1 at 0.7 falls to about 0.05 on 20 s).
TEST(FloorScene, WorldOriginAboveTheFloorWithAFixedFloor) {
  Variant v;
  v.world_z_offset = 0.5;
  v.floor_z = -0.5;
  for (const Mode mode : {Mode::kFused, Mode::kLidar, Mode::kCamera})
    expectSameScores(plain(mode), run(mode, v), 0.01);
}

// With pipeline.floor auto the floor is fitted: the depth camera sees it from 1.8 m on,
// so the fused and camera modes find it; the fit's centimetre noise moves a few boxes'
// bottoms (0.02 against the plain scene with auto too). A level Mid-360 1.1 m up sees the floor
// only beyond 9 m, outside the office: LiDAR-only keeps rig.floor_z (counted as misses), and needs
// it set.
TEST(FloorScene, WorldOriginAboveTheFloorWithAnEstimatedFloor) {
  Variant v;
  v.world_z_offset = 0.5;
  v.floor = "auto";
  for (const Mode mode : {Mode::kFused, Mode::kCamera}) {
    const Scores s = run(mode, v);
    expectSameScores(plain(mode, "auto"), s, 0.02);
    EXPECT_GT(s.counters.floor_fits, 0);
  }
  const Scores lidar = run(Mode::kLidar, v);
  EXPECT_EQ(lidar.counters.floor_fits, 0);
  EXPECT_GT(lidar.counters.floor_misses, 0);
}

// A LiDAR pitched 15° forward-down sees other returns (its rear beams start at +8°, so
// people behind lose their legs, those ahead are seen from their feet): the scores cannot
// be equal. On 20 s they are within 0.01 F1 (0.007 fused, 0.009 LiDAR-only at IoU
// 0.3-0.7); 8 s differ by up to 0.032 (a few people behind the robot, a handful of boxes
// flip), so 20 s and 0.015. The camera stays level.
TEST(FloorScene, PitchedLidar) {
  Variant v;
  v.lidar_pitch_deg = 15.0;
  v.duration = 20.0;
  for (const Mode mode : {Mode::kFused, Mode::kLidar})
    expectSameScores(plain(mode, "fixed", v.duration), run(mode, v), 0.015);
  v.floor = "auto";  // the pitched LiDAR sees the floor ahead from 2.7 m: a fit
  const Scores lidar = run(Mode::kLidar, v);
  EXPECT_GT(lidar.counters.floor_fits, 0);
  expectSameScores(plain(Mode::kLidar, "auto", v.duration), lidar, 0.015);
}
