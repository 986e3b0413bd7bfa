// dumpConfig: every key of the configuration as YAML, with its comment; configKeyTable: the
// same keys as the Markdown table of docs/config.md. Both walk config_fields.hpp, the one
// description of each key.
#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "config_fields.hpp"
#include "lvdot/io/config_yaml.hpp"

namespace lvdot {

namespace {

using config_detail::Range;

std::string formatNumber(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x);
  std::string s(buf, res.ptr);
  // Keep floats recognisable as floats in YAML.
  if (s.find_first_of(".e") == std::string::npos && std::abs(x) < 1e15) s += ".0";
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

// Writes every field as YAML with its comment.
class Dumper {
 public:
  template <class F>
  void section(const std::string& name, F&& body) {
    out_ << std::string(indent_, ' ') << name << ":\n";
    indent_ += 2;
    body();
    indent_ -= 2;
  }

  template <class T>
  void field(const std::string& name, const T& value, const char* doc, Range = {}) {
    // The first field of a list item carries the item's "- ".
    std::string line = std::string(indent_, ' ') + name + ": " + format(value);
    if (item_start_) line.replace(static_cast<std::size_t>(indent_) - 2, 2, "- ");
    item_start_ = false;
    if (line.size() < 44) line.resize(44, ' ');
    out_ << line << " # " << doc << "\n";
  }

  template <class T, class F>
  void list(const std::string& name, std::vector<T>& items, const char* doc, F&& body) {
    const std::string head = std::string(indent_, ' ') + name + ":";
    if (items.empty()) {
      out_ << head << " []" << std::string(head.size() + 3 < 44 ? 41 - head.size() : 0, ' ')
           << " # " << doc << "\n";
      return;
    }
    out_ << head << std::string(head.size() < 44 ? 44 - head.size() : 0, ' ') << " # " << doc
         << "\n";
    indent_ += 4;
    for (T& item : items) {
      item_start_ = true;
      body(item);
    }
    indent_ -= 4;
  }

  std::string str() const { return out_.str(); }

  static std::string format(double v) { return formatNumber(v); }
  static std::string format(int v) { return std::to_string(v); }
  static std::string format(std::uint64_t v) { return std::to_string(v); }
  static std::string format(bool v) { return v ? "true" : "false"; }
  static std::string format(const std::string& v) { return quote(v); }
  static std::string format(FusedBox v) { return toString(v); }
  static std::string format(const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + quote(v[i]);
    return s + "]";
  }
  template <class It>
  static std::string list(It begin, It end) {
    std::string s = "[";
    for (It it = begin; it != end; ++it) s += (it == begin ? "" : ", ") + formatNumber(*it);
    return s + "]";
  }
  static std::string format(const Eigen::Vector3d& v) { return list(v.data(), v.data() + 3); }
  static std::string format(const Eigen::Matrix4d& m) {
    const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> r = m;
    return list(r.data(), r.data() + 16);
  }
  template <std::size_t N>
  static std::string format(const std::array<double, N>& a) {
    return list(a.begin(), a.end());
  }
  template <std::size_t N>
  static std::string format(const std::array<int, N>& a) {
    std::string s = "[";
    for (std::size_t i = 0; i < N; ++i) s += (i ? ", " : "") + std::to_string(a[i]);
    return s + "]";
  }

 private:
  std::ostringstream out_;
  int indent_ = 0;
  bool item_start_ = false;
};

// A key's range as the table shows it ("" for none).
std::string rangeText(const Range& r) {
  std::ostringstream out;
  if (r.lo == config_detail::kAny.lo && r.hi == config_detail::kAny.hi) return "";
  if (r.hi != config_detail::kAny.hi)
    out << "[" << formatNumber(r.lo) << ", " << formatNumber(r.hi) << "]";
  else if (r.lo == config_detail::kPositive.lo)
    out << "> 0";
  else
    out << ">= " << formatNumber(r.lo);
  return out.str();
}

std::string cell(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out.push_back('\\');
    out.push_back(ch);
  }
  return out;
}

// One Markdown row per key: dotted name, default, range, description.
class KeyTable {
 public:
  template <class F>
  void section(const std::string& name, F&& body) {
    path_.push_back(name);
    body();
    path_.pop_back();
  }

  template <class T>
  void field(const std::string& name, const T& value, const char* doc, Range range = {}) {
    out_ << "| `" << key(name) << "` | `" << cell(Dumper::format(value)) << "` | "
         << rangeText(range) << " | " << cell(doc) << " |\n";
  }

  // The list's row, then its items' keys as name[i].key with one item's defaults.
  template <class T, class F>
  void list(const std::string& name, std::vector<T>& items, const char* doc, F&& body) {
    out_ << "| `" << key(name) << "` | " << items.size() << " item(s) |  | " << cell(doc) << " |\n";
    T item = items.empty() ? T{} : items.front();
    path_.push_back(name + "[i]");
    body(item);
    path_.pop_back();
  }

  std::string str() const { return out_.str(); }

 private:
  std::string key(const std::string& name) const {
    std::string k;
    for (const std::string& p : path_) k += p + ".";
    return k + name;
  }

  std::vector<std::string> path_;
  std::ostringstream out_;
};

}  // namespace

std::string dumpConfig(const Config& config) {
  Config copy = config;
  Dumper dumper;
  config_detail::visitConfig(copy, dumper);
  return "# lvdot configuration (effective values)\n" + dumper.str();
}

std::string configKeyTable() {
  Config defaults;
  KeyTable table;
  config_detail::visitConfig(defaults, table);
  return "| key | default | range | description |\n|---|---|---|---|\n" + table.str();
}

}  // namespace lvdot
