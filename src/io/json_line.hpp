#pragma once
// One JSON line written straight into a string, byte for byte as nlohmann::json's dump()
// writes the same value (numbers by its own Grisu2 formatter, non-finite numbers as null),
// without building the tree first: building and freeing it was a quarter of the main
// thread's time in `lvdot run` (docs/benchmarks.md, "Start-up and tracks.jsonl").
// The caller writes an object's keys in sorted order, as nlohmann's std::map holds them.
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace lvdot {

class JsonLine {
 public:
  explicit JsonLine(std::string& out) : out_(out) {}

  JsonLine& open(char bracket) {
    separate();
    out_ += bracket;
    first_ = true;
    return *this;
  }
  JsonLine& close(char bracket) {
    out_ += bracket;
    first_ = false;
    return *this;
  }
  JsonLine& key(const char* name) {
    separate();
    out_ += '"';
    out_ += name;  // keys are plain ASCII names here: nothing to escape
    out_ += "\":";
    first_ = true;  // the value that follows takes no comma
    return *this;
  }
  JsonLine& number(double v) {
    separate();
    if (!std::isfinite(v)) {
      out_ += "null";
      return *this;
    }
    std::array<char, 64> buf;
    char* end = nlohmann::detail::to_chars(buf.data(), buf.data() + buf.size(), v);
    out_.append(buf.data(), static_cast<std::size_t>(end - buf.data()));
    return *this;
  }
  JsonLine& integer(long v) {
    separate();
    out_ += std::to_string(v);
    return *this;
  }
  JsonLine& boolean(bool v) {
    separate();
    out_ += v ? "true" : "false";
    return *this;
  }
  JsonLine& string(const std::string& v) {
    separate();
    out_ += nlohmann::json(v).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return *this;
  }
  template <typename Vector>
  JsonLine& numbers(const Vector& v) {
    open('[');
    for (int i = 0; i < static_cast<int>(v.size()); ++i) number(v[i]);
    return close(']');
  }

 private:
  void separate() {
    if (!first_) out_ += ',';
    first_ = false;
  }

  std::string& out_;
  bool first_ = true;
};

}  // namespace lvdot
