// The `lvdot` command line: a thin shell that parses options and calls the library.
#include <iostream>
#include <map>

#include "commands.hpp"
#include "lvdot/core/memory.hpp"
#include "lvdot/io/config_yaml.hpp"

int main(int argc, char** argv) {
  lvdot::keepFreedMemory();
  CLI::App app{"lvdot: LiDAR-visual dynamic obstacle detection and tracking"};
  app.require_subcommand(1);
  std::map<CLI::App*, lvdot::cli::Command> commands;
  const auto add = [&](const char* name, const char* help, auto adder) {
    CLI::App* sub = app.add_subcommand(name, help);
    commands[sub] = adder(*sub);
  };
  add("demo", "simulate a scenario, track it, and score the tracks", lvdot::cli::addDemoCommand);
  add("sweep", "the demo over several scenarios and seeds: accuracy and timing tables",
      lvdot::cli::addSweepCommand);
  add("run", "track a recorded ROS1 bag (or another detector's 3D boxes)",
      lvdot::cli::addRunCommand);
  add("sim", "write a simulated scenario as a ROS1 bag with its truth and 2D boxes",
      lvdot::cli::addSimCommand);
  add("eval", "score tracks.jsonl against truth.json (docs/formats.md §6)",
      lvdot::cli::addEvalCommand);
  add("config", "print the effective configuration", lvdot::cli::addConfigCommand);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : lvdot::cli::kExitUsage;
  }
  try {
    for (CLI::App* sub : app.get_subcommands()) return commands.at(sub)();
  } catch (const lvdot::ConfigError& e) {
    std::cerr << "lvdot: configuration error: " << e.what() << "\n";
    return lvdot::cli::kExitUsage;
  } catch (const std::invalid_argument& e) {  // a bad option value (mode, scenario, ...)
    std::cerr << "lvdot: " << e.what() << "\n";
    return lvdot::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "lvdot: error: " << e.what() << "\n";
    return lvdot::cli::kExitFailure;
  }
  return 0;
}
