// lvdot.Config's C++ side: every key with its default and comment, walked from the one table
// of keys (src/io/config_fields.hpp), and the check of a whole configuration by the YAML
// loader itself (JSON is YAML), so a key is named, ranged and checked in one place only.
#include <pybind11/stl.h>

#include <array>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "config_fields.hpp"
#include "lvdot/io/config_yaml.hpp"

namespace lvdot::python {

namespace {

using config_detail::Range;
using nlohmann::json;

// The configuration as nested JSON objects (the YAML's shape) and each key's comment.
class JsonVisitor {
 public:
  template <class F>
  void section(const std::string& name, F&& body) {
    json outer_values = std::exchange(values_, json::object());
    json outer_docs = std::exchange(docs_, json::object());
    body();
    outer_values[name] = std::move(values_);
    outer_docs[name] = std::move(docs_);
    values_ = std::move(outer_values);
    docs_ = std::move(outer_docs);
  }

  template <class T>
  void field(const std::string& name, const T& value, const char* doc, Range = {}) {
    values_[name] = format(value);
    docs_[name] = doc;
  }

  template <class T, class F>
  void list(const std::string& name, std::vector<T>& items, const char* doc, F&& body) {
    json outer_values = std::exchange(values_, json::object());
    json outer_docs = std::exchange(docs_, json::object());
    json list_values = json::array();
    json item_docs = json::object();
    for (T& item : items) {
      values_ = json::object();
      docs_ = json::object();
      body(item);
      list_values.push_back(std::move(values_));
      item_docs = std::move(docs_);
    }
    values_ = std::move(outer_values);
    docs_ = std::move(outer_docs);
    values_[name] = std::move(list_values);
    docs_[name] = doc;
    if (!item_docs.empty()) docs_[name + "[]"] = std::move(item_docs);
  }

  json values_ = json::object();
  json docs_ = json::object();

 private:
  template <class T>
  static json format(const T& v) {
    return v;
  }
  static json format(FusedBox v) { return toString(v); }
  static json format(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
  static json format(const Eigen::Matrix4d& m) {
    json out = json::array();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) out.push_back(m(r, c));  // row-major, as the YAML
    return out;
  }
};

json valuesOf(const Config& config) {
  Config copy = config;
  JsonVisitor v;
  config_detail::visitConfig(copy, v);
  return v.values_;
}

}  // namespace

Config configFrom(const py::object& config) {
  if (config.is_none()) return Config{};
  if (!py::isinstance<py::str>(config))
    throw py::type_error("config: expected a lvdot.Config, a dict or None, got " +
                         py::str(config.get_type()).cast<std::string>());
  return parseConfig(config.cast<std::string>(), "config");
}

void bindConfig(py::module_& m) {
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  m.def(
      "config_defaults", [] { return toPython(valuesOf(Config{})); },
      "Every configuration key with its default value, as nested dicts (the YAML's shape).");
  m.def(
      "config_docs",
      [] {
        Config c;
        JsonVisitor v;
        config_detail::visitConfig(c, v);
        return toPython(v.docs_);
      },
      "Each configuration key's comment, as nested dicts.");
  m.def(
      "load_config_values",
      [](const std::string& path) { return toPython(valuesOf(loadConfig(path))); }, py::arg("path"),
      "Reads a YAML configuration over the defaults; every key's value as nested dicts. Raises "
      "ConfigError (a ValueError) naming the file and key of a bad value.");
  m.def(
      "check_config",
      [](const std::string& text) { return toPython(valuesOf(parseConfig(text, "config"))); },
      py::arg("text"),
      "Checks a configuration given as JSON (or YAML) text over the defaults; returns every "
      "key's value. Raises ConfigError (a ValueError) naming the key.");
}

}  // namespace lvdot::python
