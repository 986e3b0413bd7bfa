#pragma once
// A simulated scenario through the pipeline, for the pipeline tests.
#include <string>
#include <vector>

#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot/sim/simulator.hpp"

namespace lvdot::test {

struct SimRun {
  std::vector<ObstacleFrame> frames;
  std::vector<TruthFrame> truth;
  PipelineCounters counters;
};

// `scenario` with `seed` for `duration` s tracked in `mode`; the depth camera runs in the
// camera modes, the simulated person detector only when `color` is set.
inline SimRun simulateRun(const Config& config, Mode mode, const std::string& scenario,
                          std::uint64_t seed, double duration, bool color) {
  sim::SimOptions options;
  options.duration = duration;
  options.depth.enabled = mode != Mode::kLidar;
  options.color.enabled = color;
  sim::Simulator simulator(scenario, seed, config.rig.toRig(), options);
  Pipeline pipeline(config, mode);
  SimRun run;
  while (auto msg = simulator.next())
    for (auto& f : pipeline.process(*msg)) run.frames.push_back(std::move(f));
  for (auto& f : pipeline.flush()) run.frames.push_back(std::move(f));
  run.truth = simulator.truth();
  run.counters = pipeline.counters();
  return run;
}

}  // namespace lvdot::test
