#include <iostream>

#include "commands.hpp"
#include "lvdot/io/config_yaml.hpp"

namespace lvdot::cli {

Command addConfigCommand(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  auto dump = std::make_shared<bool>(false);
  auto keys = std::make_shared<bool>(false);
  app.add_option("--config", *path, "YAML file read over the defaults");
  app.add_flag("--dump", *dump, "print the effective configuration as YAML");
  app.add_flag("--keys", *keys, "print every key as the Markdown table of docs/config.md");
  return [path, dump, keys] {
    if (*keys) {
      std::cout << configKeyTable();
      return 0;
    }
    const Config config = path->empty() ? Config{} : loadConfig(*path);
    std::cout << dumpConfig(config);  // the only output, with or without --dump
    return 0;
  };
}

}  // namespace lvdot::cli
