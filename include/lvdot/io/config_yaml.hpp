#pragma once
// The YAML form of Config: every key with its default, unknown keys and bad values
// rejected with the key's full name.
#include <stdexcept>
#include <string>
#include <vector>

#include "lvdot/config.hpp"

namespace lvdot {

// A configuration problem; `key()` is the dotted key path (e.g. "lidar.dbscan.radius").
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& key, const std::string& message)
      : std::runtime_error(key.empty() ? message : key + ": " + message), key_(key) {}
  const std::string& key() const { return key_; }
  // The same error with the file (or other source) named in front.
  ConfigError in(const std::string& source) const {
    return ConfigError(key_, std::string(what()), source);
  }

 private:
  ConfigError(const std::string& key, const std::string& what, const std::string& source)
      : std::runtime_error(source + ": " + what), key_(key) {}
  std::string key_;
};

// Reads a YAML file over the defaults; keys absent from the file keep their defaults.
// Deprecated keys (config_deprecated.hpp) are read as the keys that replaced them, with a
// warning each, naming the file: into `warnings`, or printed on stderr when it is null.
Config loadConfig(const std::string& path, std::vector<std::string>* warnings = nullptr);
// The same from YAML text (`source` names it in messages).
Config parseConfig(const std::string& yaml_text, const std::string& source = "<string>",
                   std::vector<std::string>* warnings = nullptr);
// The effective configuration as YAML, each key with a short comment.
std::string dumpConfig(const Config& config);
// Every key with its default, range and description as a Markdown table (docs/config.md's,
// printed by `lvdot config --keys`); like the dump, from src/io/config_fields.hpp.
std::string configKeyTable();

}  // namespace lvdot
