#include "scenario_run.hpp"

#include <nlohmann/json.hpp>

namespace lvdot::cli {

ScenarioRun runScenario(const Config& config, const std::string& scenario, std::uint64_t seed,
                        Mode mode, double duration, const SensorRates& rates,
                        const std::function<void(const ObstacleFrame&)>& on_frame,
                        RunSinks* sinks) {
  sim::SimOptions options;
  options.duration = duration;
  applyRates(rates, options);
  options.lidar.fov = config.rig.lidar_fov;  // the simulated LiDAR is the configured one
  options.depth.enabled = mode != Mode::kLidar;
  options.color.enabled = mode != Mode::kLidar;  // the camera modes use the 2D boxes
  sim::Simulator simulator(scenario, seed, config.rig.toRig(), options);
  Pipeline pipeline(config, mode);
  ScenarioRun run;
  const double picture_stamp = options.start_stamp + 0.5 * duration;
  const auto take = [&](const std::vector<ObstacleFrame>& out) {
    if (sinks) sinks->frames(out, pipeline.last());
    for (const ObstacleFrame& f : out) {
      if (on_frame) on_frame(f);
      if (run.picture.stamp < picture_stamp && pipeline.last().stamp == f.stamp)
        run.picture = pipeline.last();
      run.scored.push_back(scoredFrame(f, EvalOptions{}.all_obstacles));
    }
  };
  while (auto msg = simulator.next()) {
    if (sinks) sinks->message(*msg, (stampOf(*msg) - options.start_stamp) / duration);
    take(pipeline.process(*msg));
  }
  take(pipeline.flush());
  if (sinks) sinks->finish();
  run.truth = simulator.takeTruth();
  run.meta = simulator.meta();
  run.timings = pipeline.timings();
  run.counters = pipeline.counters();
  run.threads = pipeline.threads();
  run.pipeline_mode = mode;
  run.world = simulator.world();
  return run;
}

}  // namespace lvdot::cli
