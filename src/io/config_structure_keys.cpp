// The structure settings the three detectors each had (lidar.<k>, depth.<k>, udepth.<k>),
// now the one block `structure` (detection/structure.hpp): read as its keys.
#include <cmath>
#include <map>

#include "config_deprecated.hpp"
#include "lvdot/io/config_yaml.hpp"

namespace lvdot::config_detail {

namespace {

constexpr const char* kDetectors[] = {"lidar", "depth", "udepth"};

struct Renamed {
  const char* old_name;
  const char* name;  // under structure
};
constexpr Renamed kKeys[] = {{"ground_height", "ground_height"},
                             {"roof_height", "roof_height"},
                             {"structure_top_margin", "top_margin"},
                             {"max_object_size", "max_object_size"},
                             {"min_object_height", "min_object_height"}};
constexpr const char* kSections[] = {"split", "group_split"};  // moved key by key

// Whether two YAML values mean the same: numbers by value (0.2 and 0.20), lists by item.
bool same(const YAML::Node& a, const YAML::Node& b) {
  if (a.IsScalar() && b.IsScalar()) {
    if (a.Scalar() == b.Scalar()) return true;
    try {
      const double x = a.as<double>(), y = b.as<double>();
      return x == y || (std::isnan(x) && std::isnan(y));
    } catch (const YAML::Exception&) {
      return false;
    }
  }
  if (a.IsSequence() && b.IsSequence()) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!same(a[i], b[i])) return false;
    return true;
  }
  return YAML::Dump(a) == YAML::Dump(b);
}

struct Move {
  std::string old_key, key;   // dotted; key under structure
  std::string section, name;  // key's place: structure[section][name], section "" = top
  YAML::Node value;
};

}  // namespace

void moveStructureKeys(YAML::Node& root, std::vector<std::string>& notes) {
  const YAML::Node& view = root;  // looking up a missing key adds none
  std::vector<Move> moves;
  for (const char* detector : kDetectors) {
    const YAML::Node d = view[detector];
    if (!d || !d.IsMap()) continue;
    const std::string prefix = std::string(detector) + ".";
    for (const Renamed& k : kKeys)
      if (d[k.old_name])
        moves.push_back({prefix + k.old_name, k.name, "", k.name, YAML::Clone(d[k.old_name])});
    for (const char* section : kSections) {
      const YAML::Node s = d[section];
      if (!s) continue;
      const std::string old_key = prefix + section;
      if (!s.IsMap())  // the loader says what is wrong with it, under its new name
        moves.push_back({old_key, section, "", section, YAML::Clone(s)});
      else
        for (const auto& item : s) {
          const std::string name = item.first.as<std::string>();
          moves.push_back({old_key + "." + name, std::string(section) + "." + name, section, name,
                           YAML::Clone(item.second)});
        }
    }
  }
  if (moves.empty()) return;
  const YAML::Node given = view["structure"];
  const auto newGiven = [&](const Move& m) {
    if (!given || !given.IsMap()) return false;
    if (m.section.empty()) return static_cast<bool>(given[m.name]);
    const YAML::Node s = given[m.section];
    return s && s.IsMap() && s[m.name];
  };
  std::map<std::string, const Move*> first;  // the old key that set each structure key
  for (const Move& m : moves) {
    const std::string now = "structure." + m.key;
    if (newGiven(m))
      throw ConfigError(m.old_key, "is deprecated and " + now + " is given too: keep only " + now);
    const auto it = first.find(m.key);
    if (it != first.end()) {
      if (!same(it->second->value, m.value))
        throw ConfigError(m.old_key, "and " + it->second->old_key + " differ, but both are " + now +
                                         " now: give that once");
    } else {
      first[m.key] = &m;
    }
    notes.push_back(m.old_key + " is deprecated: read as " + now +
                    ", one setting of the lidar, depth and udepth detectors");
  }
  for (const auto& [key, m] : first) {
    if (m->section.empty())
      root["structure"][m->name] = m->value;
    else
      root["structure"][m->section][m->name] = m->value;
  }
  for (const char* detector : kDetectors) {
    if (!view[detector] || !view[detector].IsMap()) continue;
    YAML::Node d = root[detector];
    for (const Renamed& k : kKeys) d.remove(k.old_name);
    for (const char* section : kSections) d.remove(section);
  }
}

}  // namespace lvdot::config_detail
