#pragma once
// Keys that two stages described twice and that are now one setting elsewhere: a YAML file
// that still gives them loads, their value read as the new key's, with one warning each
// naming it (so a user's file does not silently change meaning).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "lvdot/config.hpp"

namespace lvdot::config_detail {

// Moves the structure settings of lidar, depth and udepth (their old places) to the
// `structure` block in `root`, a warning each in `notes`. Throws ConfigError when one is
// also given under structure, or two old places give one setting different values.
void moveStructureKeys(YAML::Node& root, std::vector<std::string>& notes);

class DeprecatedKeys {
 public:
  // Takes the old keys out of `root` (the loader would reject them as unknown).
  explicit DeprecatedKeys(YAML::Node& root);
  // Over the configuration loaded from the rest: each old key's value where the new key
  // is, a warning per old key. Throws ConfigError when an old key and its new key are both
  // given, or two old keys of one setting differ.
  void apply(Config& config, std::vector<std::string>& warnings) const;

 private:
  struct Given {
    std::string key;  // old dotted key
    double value;
    std::string text;  // as written
  };
  std::vector<Given> given_;
  bool new_min_ = false, new_max_ = false;  // rig.lidar_fov's keys given too
};

}  // namespace lvdot::config_detail
