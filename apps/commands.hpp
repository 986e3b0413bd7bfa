#pragma once
// Sub-commands of the `lvdot` command line. Each registers its options on a CLI11 app and
// returns the callback that runs it; the callbacks return the process exit code.
#include <CLI/CLI.hpp>
#include <functional>

namespace lvdot::cli {

using Command = std::function<int()>;

// Exit codes: 0 success, 1 a runtime failure (bad input data), 2 bad usage or configuration.
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// --threads N: pipeline.threads for this run, over the configuration's (-1: not given).
inline void addThreadsOption(CLI::App& app, int& threads) {
  app.add_option("--threads", threads,
                 "threads of a tick's detectors (pipeline.threads): 1 single-threaded, 0 one "
                 "per detector and core")
      ->check(CLI::Range(0, 64));
}
inline void applyThreads(int threads, int& configured) {
  if (threads >= 0) configured = threads;
}

Command addConfigCommand(CLI::App& app);
Command addEvalCommand(CLI::App& app);
Command addDemoCommand(CLI::App& app);
Command addSweepCommand(CLI::App& app);
Command addRunCommand(CLI::App& app);
Command addSimCommand(CLI::App& app);

}  // namespace lvdot::cli
