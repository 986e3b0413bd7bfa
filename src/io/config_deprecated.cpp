#include "config_deprecated.hpp"

#include <cmath>
#include <optional>

#include "lvdot/io/config_yaml.hpp"

namespace lvdot::config_detail {

namespace {

struct OldKey {
  const char* section;
  const char* name;
  const char* now;  // the key that took it over
  double lo;        // its range (the upper bound is 90 for all)
};

// The LiDAR's elevation band (rig.lidar_fov), described by the detector and the fusion.
constexpr OldKey kOldKeys[] = {
    {"lidar", "min_elevation_deg", "rig.lidar_fov.min_elevation_deg", -180.0},
    {"fusion", "lidar_min_elevation_deg", "rig.lidar_fov.min_elevation_deg", -90.0},
    {"fusion", "lidar_max_elevation_deg", "rig.lidar_fov.max_elevation_deg", -90.0}};

double number(const YAML::Node& n, const std::string& key, double lo) {
  double x = NAN;
  try {
    if (n.IsScalar()) x = n.as<double>();
  } catch (const YAML::Exception&) {
  }
  if (!std::isfinite(x)) throw ConfigError(key, "expected a finite number");
  if (x < lo || x > 90.0) throw ConfigError(key, "value " + n.Scalar() + " is out of range");
  return x;
}

const OldKey& oldKey(const std::string& key) {
  for (const OldKey& k : kOldKeys)
    if (key == std::string(k.section) + "." + k.name) return k;
  throw ConfigError(key, "not a deprecated key");
}

// Whether root.section.name is given (a missing key's node is invalid: test it first).
bool has(const YAML::Node& root, const char* section, const char* name) {
  if (!root.IsMap()) return false;
  const YAML::Node s = root[section];
  return s && s.IsMap() && s[name];
}

}  // namespace

DeprecatedKeys::DeprecatedKeys(YAML::Node& root) {
  const YAML::Node& view = root;  // looking up a missing key adds none
  if (!view.IsMap()) return;
  for (const OldKey& k : kOldKeys) {
    if (!has(view, k.section, k.name)) continue;
    const std::string key = std::string(k.section) + "." + k.name;
    const YAML::Node value = view[k.section][k.name];
    given_.push_back({key, number(value, key, k.lo), value.Scalar()});
    root[k.section].remove(k.name);
  }
  const YAML::Node rig = view["rig"];
  new_min_ = rig && has(rig, "lidar_fov", "min_elevation_deg");
  new_max_ = rig && has(rig, "lidar_fov", "max_elevation_deg");
}

void DeprecatedKeys::apply(Config& config, std::vector<std::string>& warnings) const {
  std::optional<Given> min_from;  // the old key that set the lower edge
  for (const Given& g : given_) {
    const OldKey& k = oldKey(g.key);
    const std::string now = k.now;
    if (g.key == "lidar.min_elevation_deg" && g.value <= -90.0) {  // its "off"
      config.lidar.keep_fov_cut = false;
      warnings.push_back(g.key + " is deprecated: its " + g.text +
                         " (off) is now lidar.keep_fov_cut: false");
      continue;
    }
    const bool is_min = now == "rig.lidar_fov.min_elevation_deg";
    if (is_min ? new_min_ : new_max_)
      throw ConfigError(g.key, "is deprecated and " + now + " is given too: keep only " + now);
    if (is_min && min_from && min_from->value != g.value)
      throw ConfigError(
          g.key, "and " + min_from->key + " differ, but both are " + now + " now: give that once");
    if (is_min) min_from = g;
    (is_min ? config.rig.lidar_fov.min_elevation_deg : config.rig.lidar_fov.max_elevation_deg) =
        g.value;
    warnings.push_back(g.key + " is deprecated: read as " + now +
                       ", the LiDAR's elevation band for the detector and the fusion alike");
  }
}

}  // namespace lvdot::config_detail
