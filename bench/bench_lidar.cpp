// LiDAR detection on simulated 20,000-point Mid-360 scans (issue target: ≤ 2 ms).
#include <benchmark/benchmark.h>

#include <string>

#include "lvdot/config.hpp"
#include "lvdot/core/dbscan.hpp"
#include "lvdot/lidar/lidar_detector.hpp"
#include "lvdot/sim/simulator.hpp"

namespace {

struct ScanFixture {
  lvdot::LidarScan scan;
  lvdot::Pose world_from_lidar;
};

// Scan 50 (5 s in) of a preset, seed 1.
ScanFixture presetScan(const std::string& scenario) {
  const lvdot::Config config;
  lvdot::sim::SimOptions options;
  options.depth.enabled = false;
  options.color.enabled = false;
  const lvdot::sim::Simulator sim(scenario, 1, config.rig.toRig(), options);
  ScanFixture out;
  out.scan = sim.lidarScan(50).scan;
  out.scan.stamp = sim.stampOf(lvdot::sim::Simulator::kLidar, 50);
  const double t = sim.timeOf(lvdot::sim::Simulator::kLidar, 50);
  out.world_from_lidar = sim.world().robotPose(t) * config.rig.toRig().body_from_lidar;
  return out;
}

const ScanFixture& officeScan() {
  static const ScanFixture f = presetScan("office");
  return f;
}

// The detector on one scan, with its size and box count as counters.
void runDetection(benchmark::State& state, const lvdot::Config& config, const ScanFixture& f) {
  const lvdot::LidarDetector detector(config.lidar, config.whole_box);
  std::size_t boxes = 0;
  for (auto _ : state) {
    const auto out = detector.detect(f.scan, f.world_from_lidar);
    boxes = out.detections.size();
    benchmark::DoNotOptimize(boxes);
  }
  state.counters["points"] = static_cast<double>(f.scan.points.size());
  state.counters["boxes"] = static_cast<double>(boxes);
}

void BM_LidarDetection(benchmark::State& state) {
  runDetection(state, lvdot::Config{}, officeScan());
}
BENCHMARK(BM_LidarDetection)->Unit(benchmark::kMillisecond);

// The groups preset (people walking two and three abreast), with the group split off (0)
// and on (1): what splitting the groups costs.
void BM_LidarDetectionGroups(benchmark::State& state) {
  static const ScanFixture f = presetScan("groups");
  lvdot::Config config;
  config.lidar.group_split.enabled = state.range(0) != 0;
  runDetection(state, config, f);
}
BENCHMARK(BM_LidarDetectionGroups)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The boxing step alone on that scan's clusters (DBSCAN done once), group split off (0) and
// on (1): the split's own cost, below the whole detector's noise.
void BM_BoxClustersGroups(benchmark::State& state) {
  static const ScanFixture f = presetScan("groups");
  lvdot::Config config;
  config.lidar.group_split.enabled = state.range(0) != 0;
  const lvdot::LidarDetector detector(config.lidar, config.whole_box);
  const lvdot::Cloud cloud = detector.filter(f.scan, f.world_from_lidar, nullptr);
  lvdot::DbscanConfig dbscan = config.lidar.dbscan;
  const Eigen::Vector3d viewpoint = f.world_from_lidar.translation();
  dbscan.origin = viewpoint.cast<float>();
  const std::vector<lvdot::Cloud> clusters =
      lvdot::clustersFromLabels(cloud, lvdot::dbscan(cloud, dbscan));
  lvdot::ClusterLimits limits = lvdot::clusterLimits(
      config.lidar.max_object_size, config.lidar.min_object_height, config.lidar.roof_height,
      config.lidar.structure_top_margin, config.lidar.split);
  limits.groups = config.lidar.group_split;
  std::size_t boxes = 0;
  for (auto _ : state) {
    boxes = lvdot::boxClusters(clusters, viewpoint, limits, config.whole_box, 0).size();
    benchmark::DoNotOptimize(boxes);
  }
  state.counters["clusters"] = static_cast<double>(clusters.size());
  state.counters["boxes"] = static_cast<double>(boxes);
}
BENCHMARK(BM_BoxClustersGroups)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_LidarFilter(benchmark::State& state) {
  const lvdot::Config config;
  const lvdot::LidarDetector detector(config.lidar, config.whole_box);
  const ScanFixture& f = officeScan();
  std::size_t kept = 0;
  for (auto _ : state) {
    kept = detector.filter(f.scan, f.world_from_lidar, nullptr).size();
    benchmark::DoNotOptimize(kept);
  }
  state.counters["kept"] = static_cast<double>(kept);
}
BENCHMARK(BM_LidarFilter)->Unit(benchmark::kMillisecond);

void BM_Dbscan(benchmark::State& state) {
  const lvdot::Config config;
  const lvdot::LidarDetector detector(config.lidar, config.whole_box);
  const ScanFixture& f = officeScan();
  const lvdot::Cloud cloud = detector.filter(f.scan, f.world_from_lidar, nullptr);
  for (auto _ : state) benchmark::DoNotOptimize(lvdot::dbscan(cloud, config.lidar.dbscan));
  state.counters["points"] = static_cast<double>(cloud.size());
}
BENCHMARK(BM_Dbscan)->Unit(benchmark::kMillisecond);

}  // namespace
