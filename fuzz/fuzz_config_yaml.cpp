// Fuzz target: the YAML configuration loader (config_yaml.hpp), as `lvdot --config` reads
// it. Bad input must end in a ConfigError naming the key.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lvdot/io/config_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    lvdot::parseConfig(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const lvdot::ConfigError&) {
  }
  return 0;
}
