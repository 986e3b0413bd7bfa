#pragma once
// One simulated scenario through the pipeline: what `lvdot demo` and `lvdot sweep` share.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lvdot/config.hpp"
#include "lvdot/eval/metrics.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot/sim/simulator.hpp"
#include "run_sinks.hpp"
#include "sensor_rates.hpp"

namespace lvdot::cli {

struct ScenarioRun {
  // The output frames as the metrics read them (scoredFrame with the default options):
  // whole frames would grow a long run's memory by kilobytes a frame.
  std::vector<ScoredFrame> scored;
  std::vector<TruthFrame> truth;
  nlohmann::json meta;
  StageTimings timings;
  PipelineCounters counters;
  int threads = 1;  // the detectors' (Pipeline::threads)
  Mode pipeline_mode = Mode::kLidar;
  FrameSnapshot picture;  // the frame at half the duration
  sim::World world;
};

// Simulates `scenario` with `seed` for `duration` seconds and tracks it in `mode`; each
// output frame is also handed to `on_frame` as it is produced (may be empty), and the
// messages and frames to `sinks` (may be null; finished here).
ScenarioRun runScenario(const Config& config, const std::string& scenario, std::uint64_t seed,
                        Mode mode, double duration, const SensorRates& rates = {},
                        const std::function<void(const ObstacleFrame&)>& on_frame = {},
                        RunSinks* sinks = nullptr);

}  // namespace lvdot::cli
