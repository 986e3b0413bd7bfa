// LiDAR detection against the scan's size (issue 14): the whole detector and each of its
// stages on scan 50 of the office preset, seed 1, with 10k to 262k rays a scan. The cost
// before the voxel cap (N_max = 3000) must grow linearly with the points; after it, it is
// bounded by the cap.
#include <benchmark/benchmark.h>

#include <map>

#include "lvdot/config.hpp"
#include "lvdot/core/voxel_filter.hpp"
#include "lvdot/detection/box_clusters.hpp"
#include "lvdot/lidar/lidar_detector.hpp"
#include "lvdot/sim/simulator.hpp"

namespace {

struct Stages {
  lvdot::LidarScan scan;
  lvdot::Pose world_from_lidar;
  lvdot::Cloud filtered;               // range, world, band, thinning
  lvdot::Cloud capped;                 // after the voxel cap
  std::vector<lvdot::Cloud> clusters;  // DBSCAN's
};

const lvdot::Config& config() {
  static const lvdot::Config c;
  return c;
}

lvdot::DbscanConfig dbscanFrom(const lvdot::Pose& world_from_lidar) {
  lvdot::DbscanConfig dbscan = config().lidar.dbscan;
  dbscan.origin = world_from_lidar.translation().cast<float>();
  return dbscan;
}

// Scan 50 (5 s in) with `rays` rays, and its intermediate clouds; simulated once per size.
const Stages& stagesFor(int rays) {
  static std::map<int, Stages> cache;
  auto found = cache.find(rays);
  if (found != cache.end()) return found->second;
  lvdot::sim::SimOptions options;
  options.depth.enabled = false;
  options.color.enabled = false;
  options.lidar.points = rays;
  const lvdot::SensorRig rig = config().rig.toRig();
  const lvdot::sim::Simulator sim("office", 1, rig, options);
  Stages s;
  s.scan = sim.lidarScan(50).scan;
  s.scan.stamp = sim.stampOf(lvdot::sim::Simulator::kLidar, 50);
  s.world_from_lidar =
      sim.world().robotPose(sim.timeOf(lvdot::sim::Simulator::kLidar, 50)) * rig.body_from_lidar;
  const lvdot::LidarDetector detector(config().lidar, config().whole_box);
  s.filtered = detector.preprocess(s.scan, s.world_from_lidar, nullptr);
  s.capped = lvdot::capPoints(s.filtered, config().lidar.voxel_size,
                              static_cast<std::size_t>(config().lidar.max_points));
  s.clusters =
      lvdot::clustersFromLabels(s.capped, lvdot::dbscan(s.capped, dbscanFrom(s.world_from_lidar)));
  return cache.emplace(rays, std::move(s)).first->second;
}

void sizes(benchmark::internal::Benchmark* b) {
  for (const int rays : {10000, 20000, 50000, 131072, 262144}) b->Arg(rays);
  b->Unit(benchmark::kMillisecond);
}

void BM_LidarDetectionScaling(benchmark::State& state) {
  const Stages& s = stagesFor(static_cast<int>(state.range(0)));
  const lvdot::LidarDetector detector(config().lidar, config().whole_box);
  std::size_t boxes = 0;
  for (auto _ : state) {
    boxes = detector.detect(s.scan, s.world_from_lidar).detections.size();
    benchmark::DoNotOptimize(boxes);
  }
  state.counters["points"] = static_cast<double>(s.scan.points.size());
  state.counters["boxes"] = static_cast<double>(boxes);
}
BENCHMARK(BM_LidarDetectionScaling)->Apply(sizes);

// Range, world transform, height band and thinning.
void BM_LidarStagePreprocess(benchmark::State& state) {
  const Stages& s = stagesFor(static_cast<int>(state.range(0)));
  const lvdot::LidarDetector detector(config().lidar, config().whole_box);
  for (auto _ : state)
    benchmark::DoNotOptimize(detector.preprocess(s.scan, s.world_from_lidar, nullptr).size());
  state.counters["points"] = static_cast<double>(s.scan.points.size());
  state.counters["kept"] = static_cast<double>(s.filtered.size());
}
BENCHMARK(BM_LidarStagePreprocess)->Apply(sizes);

// The voxel cap (N_max).
void BM_LidarStageCap(benchmark::State& state) {
  const Stages& s = stagesFor(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(lvdot::capPoints(s.filtered, config().lidar.voxel_size,
                                              static_cast<std::size_t>(config().lidar.max_points))
                                 .size());
  state.counters["in"] = static_cast<double>(s.filtered.size());
  state.counters["out"] = static_cast<double>(s.capped.size());
}
BENCHMARK(BM_LidarStageCap)->Apply(sizes);

void BM_LidarStageDbscan(benchmark::State& state) {
  const Stages& s = stagesFor(static_cast<int>(state.range(0)));
  const lvdot::DbscanConfig dbscan = dbscanFrom(s.world_from_lidar);
  for (auto _ : state) benchmark::DoNotOptimize(lvdot::dbscan(s.capped, dbscan).size());
  state.counters["points"] = static_cast<double>(s.capped.size());
  state.counters["clusters"] = static_cast<double>(s.clusters.size());
}
BENCHMARK(BM_LidarStageDbscan)->Apply(sizes);

// The structure-sized clusters' walls (RANSAC), as clusterAndBox strips them.
void BM_LidarStageWalls(benchmark::State& state) {
  const Stages& s = stagesFor(static_cast<int>(state.range(0)));
  const lvdot::LidarDetectorConfig& lidar = config().lidar;
  const double max_top = lidar.roof_height - lidar.structure_top_margin;
  std::vector<const lvdot::Cloud*> structure;
  for (const lvdot::Cloud& c : s.clusters) {
    const lvdot::Box3 box = lvdot::boundingBox(c);
    if ((box.size.array() > lidar.max_object_size.array()).any() || box.max().z() >= max_top)
      structure.push_back(&c);
  }
  for (auto _ : state)
    for (const lvdot::Cloud* c : structure)
      benchmark::DoNotOptimize(lvdot::stripWalls(*c, lidar.walls).size());
  state.counters["clusters"] = static_cast<double>(structure.size());
}
BENCHMARK(BM_LidarStageWalls)->Apply(sizes);

// Splits and whole boxes of DBSCAN's clusters (walls not stripped).
void BM_LidarStageBoxes(benchmark::State& state) {
  const Stages& s = stagesFor(static_cast<int>(state.range(0)));
  const lvdot::LidarDetectorConfig& lidar = config().lidar;
  lvdot::ClusterLimits limits =
      lvdot::clusterLimits(lidar.max_object_size, lidar.min_object_height, lidar.roof_height,
                           lidar.structure_top_margin, lidar.split);
  limits.cut_elevation_deg = config().rig.lidar_fov.min_elevation_deg;
  limits.ground_height = lidar.ground_height;
  limits.groups = lidar.group_split;
  limits.world_from_sensor = s.world_from_lidar.linear();
  const Eigen::Vector3d viewpoint = s.world_from_lidar.translation();
  for (auto _ : state)
    benchmark::DoNotOptimize(
        lvdot::boxClusters(s.clusters, viewpoint, limits, config().whole_box, 0).size());
  state.counters["clusters"] = static_cast<double>(s.clusters.size());
}
BENCHMARK(BM_LidarStageBoxes)->Apply(sizes);

}  // namespace
