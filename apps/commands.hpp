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

Command addConfigCommand(CLI::App& app);
Command addEvalCommand(CLI::App& app);
Command addDemoCommand(CLI::App& app);
Command addSweepCommand(CLI::App& app);
Command addRunCommand(CLI::App& app);
Command addSimCommand(CLI::App& app);

}  // namespace lvdot::cli
