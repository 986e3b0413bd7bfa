#pragma once
// The configuration error a YAML text gives, as "key | message", for the config tests.
#include <string>

#include "lvdot/io/config_yaml.hpp"

namespace lvdot {

inline std::string configErrorOf(const std::string& yaml) {
  try {
    parseConfig(yaml, "test.yaml", nullptr);
  } catch (const ConfigError& e) {
    return e.key() + " | " + e.what();
  }
  return "no error";
}

}  // namespace lvdot
