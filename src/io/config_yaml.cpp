#include "lvdot/io/config_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <vector>

#include "config_deprecated.hpp"
#include "config_fields.hpp"

namespace lvdot {

namespace {

using config_detail::Range;

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

double readNumber(const YAML::Node& n, const std::string& key, const Range& range) {
  double x = 0.0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
    x = n.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError(key, "expected a number, got " + describe(n));
  }
  if (!std::isfinite(x)) throw ConfigError(key, "must be finite, got " + n.Scalar());
  if (x < range.lo || x > range.hi) {
    std::ostringstream msg;
    msg << "value " << n.Scalar() << " is out of range [" << range.lo << ", " << range.hi << "]";
    throw ConfigError(key, msg.str());
  }
  return x;
}

std::vector<double> readList(const YAML::Node& n, const std::string& key, std::size_t count,
                             const Range& range) {
  if (!n.IsSequence() || n.size() != count)
    throw ConfigError(key, "expected a list of " + std::to_string(count) + " numbers, got " +
                               describe(n) +
                               (n.IsSequence() ? " of " + std::to_string(n.size()) : ""));
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i)
    out.push_back(readNumber(n[i], key + "[" + std::to_string(i) + "]", range));
  return out;
}

// Keys that counted frames, replaced by durations in seconds (the windows are applied to
// the stamps, so they mean the same at 10, 20 or 30 Hz), and keys of the one-camera
// layout, now per camera in rig.cameras.
std::string movedHint(const std::string& key) {
  static const std::pair<const char*, const char*> kReplaced[] = {
      {"tracker.max_missed", "tracker.max_coast_seconds"},
      {"association.gate_per_missed", "association.gate_per_second"},
      {"tracker.coast_output_frames", "tracker.coast_output_s"},
      {"kalman.velocity_frames", "kalman.velocity_window_s"},
      {"dynamic.frame_skip", "dynamic.reference_age_s"},
      {"dynamic.reference_scans", "dynamic.reference_span_s"},
      {"dynamic.rise_votes", "dynamic.rise_fraction"},
      {"dynamic.rise_window", "dynamic.rise_window_s"},
      {"dynamic.force_frames", "dynamic.force_fraction"},
      {"dynamic.force_window", "dynamic.force_window_s"},
      {"dynamic.consistency", "dynamic.hold_s"},
      {"dynamic.person_votes", "dynamic.person_fraction"},
      {"dynamic.person_window", "dynamic.person_window_s"}};
  for (const auto& [old_key, now] : kReplaced)
    if (key == old_key)
      return std::string(" (frames are now seconds: replaced by ") + now +
             ", see lvdot config --dump)";
  static const std::pair<const char*, const char*> kMoved[] = {
      {"topics.depth", "depth_topic"},
      {"topics.depth_info", "depth_info_topic"},
      {"topics.color", "color_topic"},
      {"topics.color_info", "color_info_topic"},
      {"rig.body_to_camera_depth", "body_from_depth"},
      {"rig.body_to_camera_color", "body_from_color"},
      {"rig.depth_intrinsics", "depth_intrinsics"},
      {"rig.depth_size", "depth_size"},
      {"rig.color_intrinsics", "color_intrinsics"},
      {"rig.color_size", "color_size"}};
  for (const auto& [old_key, now] : kMoved)
    if (key == old_key) return std::string(" (now per camera: rig.cameras[i].") + now + ")";
  // Transforms are named a_from_b: the mounts' old a_to_b names, same matrices.
  for (const char* sensor : {"lidar", "depth", "color"}) {
    const std::string old_name = std::string("body_to_") + sensor;
    if (key.size() >= old_name.size() &&
        key.compare(key.size() - old_name.size(), old_name.size(), old_name) == 0)
      return " (renamed body_from_" + std::string(sensor) + ": the same matrix, the pose of the " +
             sensor + " sensor in the body frame)";
  }
  // Keys whose meaning another key took over.
  static const std::pair<const char*, const char*> kSuperseded[] = {
      {"pipeline.sync_window",
       "pipeline.max_wait: frames wait for each stream's stamps to pass, at most max_wait"}};
  for (const auto& [old_key, now] : kSuperseded)
    if (key == old_key) return std::string(" (replaced by ") + now + ")";
  return "";
}

// Reads fields from a YAML tree over the defaults and rejects keys nobody asked for.
class Loader {
 public:
  explicit Loader(YAML::Node root) { stack_.push_back({std::move(root), "", {}}); }

  template <class F>
  void section(const std::string& name, F&& body) {
    const YAML::Node node = child(name);
    if (!node) return;
    const std::string key = path(name);
    if (!node.IsMap()) throw ConfigError(key, "expected a map of keys, got " + describe(node));
    stack_.push_back({node, key, {}});
    body();
    checkUnknown();
    stack_.pop_back();
  }

  template <class T>
  void field(const std::string& name, T& value, const char* /*doc*/, Range range = {}) {
    const YAML::Node node = child(name);
    if (node) read(node, path(name), value, range);
  }

  // A list given replaces the default list; each item starts from T's defaults.
  template <class T, class F>
  void list(const std::string& name, std::vector<T>& items, const char* /*doc*/, F&& body) {
    const YAML::Node node = child(name);
    if (!node) return;
    const std::string key = path(name);
    if (!node.IsSequence()) throw ConfigError(key, "expected a list, got " + describe(node));
    items.clear();
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string item_key = key + "[" + std::to_string(i) + "]";
      if (!node[i].IsMap())
        throw ConfigError(item_key, "expected a map of keys, got " + describe(node[i]));
      items.emplace_back();
      stack_.push_back({node[i], item_key, {}});
      body(items.back());
      checkUnknown();
      stack_.pop_back();
    }
  }

  void checkUnknown() const {
    const Level& level = stack_.back();
    for (const auto& kv : level.node) {
      // YAML allows a list or a map as a key ("? [a]: 1"); no configuration key is one.
      if (!kv.first.IsScalar())
        throw ConfigError(level.key.empty() ? "(top level)" : level.key,
                          "a key must be a name, got " + describe(kv.first) + " at line " +
                              std::to_string(kv.first.Mark().line + 1));
      const std::string k = kv.first.Scalar();
      if (level.seen.count(k)) continue;
      const std::string key = level.key.empty() ? k : level.key + "." + k;
      throw ConfigError(key, "unknown key" + movedHint(key));
    }
  }

 private:
  struct Level {
    YAML::Node node;
    std::string key;
    std::set<std::string> seen;
  };

  YAML::Node child(const std::string& name) {
    Level& level = stack_.back();
    level.seen.insert(name);
    return level.node[name];
  }
  std::string path(const std::string& name) const {
    return stack_.back().key.empty() ? name : stack_.back().key + "." + name;
  }

  static void read(const YAML::Node& n, const std::string& key, double& v, const Range& r) {
    v = readNumber(n, key, r);
  }
  static void read(const YAML::Node& n, const std::string& key, int& v, const Range& r) {
    const double x = readNumber(n, key, r);
    if (x != std::floor(x)) throw ConfigError(key, "expected a whole number, got " + n.Scalar());
    v = static_cast<int>(x);
  }
  static void read(const YAML::Node& n, const std::string& key, std::uint64_t& v, const Range&) {
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size())
      throw ConfigError(key, "expected a non-negative whole number, got " + describe(n));
  }
  static void read(const YAML::Node& n, const std::string& key, bool& v, const Range&) {
    try {
      if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
      v = n.as<bool>();
    } catch (const YAML::Exception&) {
      throw ConfigError(key, "expected true or false, got " + describe(n));
    }
  }
  static void read(const YAML::Node& n, const std::string& key, std::string& v, const Range&) {
    if (!n.IsScalar()) throw ConfigError(key, "expected a string, got " + describe(n));
    v = n.Scalar();
  }
  static void read(const YAML::Node& n, const std::string& key, FusedBox& v, const Range&) {
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    const auto parsed = parseFusedBox(s);
    if (!parsed) throw ConfigError(key, "expected enclosing, points or lidar, got " + describe(n));
    v = *parsed;
  }
  static void read(const YAML::Node& n, const std::string& key, std::vector<std::string>& v,
                   const Range&) {
    if (!n.IsSequence()) throw ConfigError(key, "expected a list of strings, got " + describe(n));
    v.clear();
    for (const YAML::Node& item : n) {
      if (!item.IsScalar()) throw ConfigError(key, "expected a list of strings");
      v.push_back(item.Scalar());
    }
  }
  static void read(const YAML::Node& n, const std::string& key, Eigen::Vector3d& v,
                   const Range& r) {
    const auto x = readList(n, key, 3, r);
    v = Eigen::Vector3d(x[0], x[1], x[2]);
  }
  static void read(const YAML::Node& n, const std::string& key, Eigen::Matrix4d& v,
                   const Range& r) {
    const auto x = readList(n, key, 16, r);
    for (int i = 0; i < 16; ++i) v(i / 4, i % 4) = x[i];
    const Eigen::Matrix3d rot = v.topLeftCorner<3, 3>();
    if (!(rot * rot.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-4) ||
        std::abs(rot.determinant() - 1.0) > 1e-4)
      throw ConfigError(key, "the upper-left 3x3 block is not a rotation");
    if (v.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
      throw ConfigError(key, "the last row must be [0, 0, 0, 1]");
  }
  template <std::size_t N>
  static void read(const YAML::Node& n, const std::string& key, std::array<double, N>& v,
                   const Range& r) {
    const auto x = readList(n, key, N, r);
    for (std::size_t i = 0; i < N; ++i) v[i] = x[i];
  }
  template <std::size_t N>
  static void read(const YAML::Node& n, const std::string& key, std::array<int, N>& v,
                   const Range& r) {
    const auto x = readList(n, key, N, r);
    for (std::size_t i = 0; i < N; ++i) {
      if (x[i] != std::floor(x[i])) throw ConfigError(key, "expected whole numbers");
      v[i] = static_cast<int>(x[i]);
    }
  }

  std::vector<Level> stack_;
};

// Relations between keys that a per-key range cannot express.
void checkRelations(const Config& c) {
  if (c.lidar.min_range >= c.lidar.max_range)
    throw ConfigError("lidar.min_range", "must be less than lidar.max_range");
  if (c.structure.ground_height >= c.structure.roof_height)
    throw ConfigError("structure.ground_height", "must be less than structure.roof_height");
  if (c.depth.min_depth >= c.depth.max_depth)
    throw ConfigError("depth.min_depth", "must be less than depth.max_depth");
  if (c.udepth.min_depth >= c.udepth.max_depth)
    throw ConfigError("udepth.min_depth", "must be less than udepth.max_depth");
  if (c.udepth.blur_columns % 2 == 0) throw ConfigError("udepth.blur_columns", "must be odd");
  if (c.udepth.blur_bins % 2 == 0) throw ConfigError("udepth.blur_bins", "must be odd");
  for (std::size_t i = 0; i < c.rig.cameras.size(); ++i) {
    const CameraConfig& a = c.rig.cameras[i];
    for (std::size_t j = 0; j < i; ++j) {
      const CameraConfig& b = c.rig.cameras[j];
      const std::string key = "rig.cameras[" + std::to_string(i) + "]";
      if (a.name == b.name)
        throw ConfigError(key + ".name",
                          "'" + a.name + "' names rig.cameras[" + std::to_string(j) + "] already");
      for (const std::string* topic : {&a.topics.depth, &a.topics.color})
        if (*topic == b.topics.depth || *topic == b.topics.color)
          throw ConfigError(
              key, "topic '" + *topic + "' is rig.cameras[" + std::to_string(j) + "]'s already");
    }
  }
  const std::string& source = c.pipeline.pose_source;
  if (source != "auto" && source != "odometry" && source != "tf" && source != "static")
    throw ConfigError("pipeline.pose_source",
                      "expected auto, odometry, tf or static, got '" + source + "'");
  if (!validFloorMode(c.pipeline.floor))
    throw ConfigError("pipeline.floor", "expected auto or fixed, got '" + c.pipeline.floor + "'");
  if (c.floor.min_radius >= c.floor.max_radius)
    throw ConfigError("floor.min_radius", "must be less than floor.max_radius");
  if (c.lidar.stamp_at != "start" && c.lidar.stamp_at != "end")
    throw ConfigError("lidar.stamp_at", "expected start or end, got '" + c.lidar.stamp_at + "'");
  const LidarFov& fov = c.rig.lidar_fov;
  if (fov.min_elevation_deg >= fov.max_elevation_deg)
    throw ConfigError("rig.lidar_fov.min_elevation_deg",
                      "must be less than rig.lidar_fov.max_elevation_deg");
}

}  // namespace

Config parseConfig(const std::string& text, const std::string& source,
                   std::vector<std::string>* warnings) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("", source + ": not valid YAML: " + e.what());
  }
  Config config;
  if (!root || root.IsNull()) return config;
  if (!root.IsMap()) throw ConfigError("", source + ": expected a map of keys at the top level");
  std::vector<std::string> notes;
  try {
    config_detail::moveStructureKeys(root, notes);
    const config_detail::DeprecatedKeys deprecated(root);
    Loader loader(root);
    config_detail::visitConfig(config, loader);
    loader.checkUnknown();
    deprecated.apply(config, notes);
    checkRelations(config);
  } catch (const ConfigError& e) {
    throw e.in(source);
  }
  for (const std::string& note : notes) {
    if (warnings)
      warnings->push_back(source + ": " + note);
    else
      std::cerr << "lvdot: warning: " << source << ": " << note << "\n";
  }
  return config;
}

Config loadConfig(const std::string& path, std::vector<std::string>* warnings) {
  std::ifstream in(path);
  if (!in) throw ConfigError("", path + ": cannot open the configuration file");
  std::stringstream text;
  text << in.rdbuf();
  return parseConfig(text.str(), path, warnings);
}

}  // namespace lvdot
