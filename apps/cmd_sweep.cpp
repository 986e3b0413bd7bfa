// `lvdot sweep`: the demo over several scenarios and seeds, scored per scenario and in
// total (the README's Results section is this command's output).
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "lvdot/eval/metrics.hpp"
#include "lvdot/eval/report.hpp"
#include "lvdot/io/config_yaml.hpp"
#include "lvdot/io/run_report.hpp"
#include "scenario_run.hpp"

namespace lvdot::cli {

namespace {

struct SweepOptions {
  std::vector<std::string> scenarios{"office", "corridor", "crowd", "moving_robot"};
  std::vector<std::uint64_t> seeds{1, 2, 3};
  std::vector<std::string> modes{"lidar"};
  double duration = 20.0;
  std::string config;
  SensorRates rates;
  int threads = -1;  // --threads N
};

int runSweep(const SweepOptions& o) {
  Config config = o.config.empty() ? Config{} : loadConfig(o.config);
  applyThreads(o.threads, config.pipeline.threads);
  std::vector<Mode> modes;
  for (const std::string& m : o.modes) modes.push_back(parseMode(m));
  std::vector<std::pair<std::string, EvalResult>> rows;
  StageTimings timings;
  for (const Mode mode : modes) {
    std::vector<EvalResult> all;
    for (const std::string& scenario : o.scenarios) {
      std::vector<EvalResult> runs;
      for (const std::uint64_t seed : o.seeds) {
        const ScenarioRun run = runScenario(config, scenario, seed, mode, o.duration, o.rates);
        runs.push_back(evaluateScored(run.truth, run.scored));
        timings.merge(run.timings);
        std::cerr << "lvdot sweep: " << toString(mode) << " " << scenario << " seed " << seed
                  << " done\n";
      }
      rows.emplace_back(toString(mode) + " " + scenario, combine(runs));
      all.insert(all.end(), runs.begin(), runs.end());
    }
    rows.emplace_back(toString(mode) + " all", combine(all));
  }
  std::ostringstream seeds;
  for (std::size_t i = 0; i < o.seeds.size(); ++i) seeds << (i ? "," : "") << o.seeds[i];
  std::cout << "Accuracy against whole-object truth, " << o.duration << " s per run, seeds "
            << seeds.str() << " (counts summed over seeds)\n"
            << formatComparison(rows) << "\nPer-stage timing over all runs (ms)\n"
            << formatTimingTable(timings);
  return 0;
}

}  // namespace

Command addSweepCommand(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  app.add_option("--scenarios", o->scenarios, "presets to run")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--seeds", o->seeds, "seeds of each preset")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--modes", o->modes, "lidar, camera, fused")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--duration", o->duration, "seconds per run")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 3600.0));
  app.add_option("--config", o->config, "YAML configuration read over the defaults");
  addRateOptions(app, o->rates);
  addThreadsOption(app, o->threads);
  return [o] { return runSweep(*o); };
}

}  // namespace lvdot::cli
