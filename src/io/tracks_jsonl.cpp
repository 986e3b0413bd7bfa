#include "lvdot/io/tracks_jsonl.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "json_line.hpp"

namespace lvdot {

using nlohmann::json;

namespace json_fields {

namespace {
[[noreturn]] void fail(const char* key, const char* what) {
  throw std::runtime_error("\"" + std::string(key) + "\" " + what);
}
}  // namespace

const json& require(const json& obj, const char* key) {
  if (!obj.is_object()) throw std::runtime_error("not a JSON object");
  const auto it = obj.find(key);
  if (it == obj.end()) throw std::runtime_error("missing \"" + std::string(key) + "\"");
  return *it;
}

double number(const json& obj, const char* key) {
  const json& v = require(obj, key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key, "must be a finite number");
  return v.get<double>();
}

int integer(const json& obj, const char* key) {
  const json& v = require(obj, key);
  const double d = v.is_number() ? v.get<double>() : std::nan("");
  // Integral floats (7.0) are accepted: some writers emit every number as a double.
  if (!std::isfinite(d) || d != std::floor(d) || std::abs(d) > std::numeric_limits<int>::max())
    fail(key, "must be an integer");
  return static_cast<int>(d);
}

bool boolean(const json& obj, const char* key) {
  const json& v = require(obj, key);
  if (!v.is_boolean()) fail(key, "must be true or false");
  return v.get<bool>();
}

Eigen::Vector3d vec3(const json& obj, const char* key) {
  const json& v = require(obj, key);
  if (!v.is_array() || v.size() != 3) fail(key, "must be 3 numbers");
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>())) fail(key, "must be 3 numbers");
    out[i] = v[i].get<double>();
  }
  return out;
}

const json& array(const json& obj, const char* key) {
  const json& v = require(obj, key);
  if (!v.is_array()) fail(key, "must be an array");
  return v;
}

Eigen::Vector3d vec3Or(const json& obj, const char* key, const Eigen::Vector3d& fallback) {
  return obj.contains(key) ? vec3(obj, key) : fallback;
}

bool booleanOr(const json& obj, const char* key, bool fallback) {
  return obj.contains(key) ? boolean(obj, key) : fallback;
}

int integerOr(const json& obj, const char* key, int fallback) {
  return obj.contains(key) ? integer(obj, key) : fallback;
}

double numberOr(const json& obj, const char* key, double fallback) {
  return obj.contains(key) ? number(obj, key) : fallback;
}

std::string stringOr(const json& obj, const char* key, const std::string& fallback) {
  if (!obj.contains(key)) return fallback;
  const json& v = obj.at(key);
  if (!v.is_string()) fail(key, "must be a string");
  return v.get<std::string>();
}

}  // namespace json_fields

namespace {

namespace jf = json_fields;

json toJson(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json pathJson(const std::vector<PathPoint>& path) {
  json out = json::array();
  for (const PathPoint& point : path) {
    const PathPoint p = writtenPathPoint(point);
    const json cov = json::array(
        {json::array({p.cov(0, 0), p.cov(0, 1)}), json::array({p.cov(1, 0), p.cov(1, 1)})});
    out.push_back(json{{"t", p.t}, {"center", toJson(p.center)}, {"cov", cov}});
  }
  return out;
}

json obstacleJson(const Obstacle& o) {
  json j{{"id", o.id},
         {"center", toJson(o.box.center)},
         {"size", toJson(o.box.size)},
         {"velocity", toJson(o.velocity)},
         {"acceleration", toJson(o.acceleration)},
         {"dynamic", o.dynamic},
         {"person", o.person},
         {"age", o.age}};
  if (!o.prediction.empty()) j["prediction"] = pathJson(o.prediction);
  return j;
}

Eigen::Matrix2d matrix2(const json& j, const char* key) {
  const json& m = jf::require(j, key);
  const auto bad = [&] {
    return std::runtime_error(std::string("\"") + key + "\" must be 2x2 numbers");
  };
  if (!m.is_array() || m.size() != 2) throw bad();
  Eigen::Matrix2d out;
  for (std::size_t r = 0; r < 2; ++r) {
    if (!m[r].is_array() || m[r].size() != 2) throw bad();
    for (std::size_t c = 0; c < 2; ++c) {
      if (!m[r][c].is_number()) throw bad();
      out(static_cast<int>(r), static_cast<int>(c)) = m[r][c].get<double>();
    }
  }
  return out;
}

std::vector<PathPoint> parsePath(const json& j) {
  std::vector<PathPoint> path;
  if (!j.contains("prediction")) return path;
  const json& points = jf::array(j, "prediction");
  for (std::size_t i = 0; i < points.size(); ++i) {
    try {
      PathPoint p;
      p.t = jf::number(points[i], "t");
      p.center = jf::vec3(points[i], "center");
      p.cov = matrix2(points[i], "cov");
      path.push_back(p);
    } catch (const std::exception& e) {
      throw std::runtime_error("prediction[" + std::to_string(i) + "]: " + e.what());
    }
  }
  return path;
}

Obstacle parseObstacle(const json& j) {
  Obstacle o;
  o.id = jf::integer(j, "id");
  o.box.center = jf::vec3(j, "center");
  o.box.size = jf::vec3(j, "size");
  o.dynamic = jf::boolean(j, "dynamic");
  o.velocity = jf::vec3Or(j, "velocity", Eigen::Vector3d::Zero());
  o.acceleration = jf::vec3Or(j, "acceleration", Eigen::Vector3d::Zero());
  o.person = jf::booleanOr(j, "person", false);
  o.age = jf::integerOr(j, "age", 0);
  o.prediction = parsePath(j);
  return o;
}

ObstacleFrame parseObstacleFrame(const json& j) {
  ObstacleFrame f;
  f.stamp = jf::number(j, "stamp");
  f.frame_id = jf::stringOr(j, "frame_id", "map");
  const json& obstacles = jf::array(j, "obstacles");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    try {
      f.obstacles.push_back(parseObstacle(obstacles[i]));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("obstacles[" + std::to_string(i) + "]: " + e.what());
    }
  }
  return f;
}

Detection parseBox(const json& j) {
  Detection d;
  d.box.center = jf::vec3(j, "center");
  d.box.size = jf::vec3(j, "size");
  d.visible = d.box;
  d.score = jf::numberOr(j, "score", 1.0);
  d.cls = jf::stringOr(j, "class", "person");
  d.person = d.cls == "person";
  return d;
}

DetectionFrame parseDetectionFrame(const json& j) {
  DetectionFrame f;
  f.stamp = jf::number(j, "stamp");
  f.frame_id = jf::stringOr(j, "frame_id", "map");
  const json& boxes = jf::array(j, "boxes");
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    try {
      f.detections.push_back(parseBox(boxes[i]));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("boxes[" + std::to_string(i) + "]: " + e.what());
    }
  }
  return f;
}

void note(ReadReport* report, const std::string& path, long line_no, const std::string& what) {
  if (report == nullptr) return;
  ++report->skipped;
  if (report->messages.size() < ReadReport::kMaxMessages)
    report->messages.push_back(path + ":" + std::to_string(line_no) + ": " + what);
}

// Reads a JSON Lines file, parsing each non-blank line with `parse`; a line that fails is
// skipped and noted in `report`.
template <typename T, typename Parse>
std::vector<T> readJsonLines(const std::string& path, ReadReport* report, Parse parse) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<T> out;
  std::string line;
  long line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (report != nullptr) ++report->lines;
    const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) {
      note(report, path, line_no, "not valid JSON");
      continue;
    }
    try {
      out.push_back(parse(j));
    } catch (const std::exception& e) {
      note(report, path, line_no, e.what());
    }
  }
  return out;
}

// obstacleJson's value, key by key in its sorted order.
void writeObstacle(JsonLine& line, const Obstacle& o) {
  line.open('{').key("acceleration").numbers(o.acceleration).key("age").integer(o.age);
  line.key("center").numbers(o.box.center).key("dynamic").boolean(o.dynamic);
  line.key("id").integer(o.id).key("person").boolean(o.person);
  if (!o.prediction.empty()) {
    line.key("prediction").open('[');
    for (const PathPoint& point : o.prediction) {
      const PathPoint p = writtenPathPoint(point);
      line.open('{').key("center").numbers(p.center).key("cov").open('[');
      line.open('[').number(p.cov(0, 0)).number(p.cov(0, 1)).close(']');
      line.open('[').number(p.cov(1, 0)).number(p.cov(1, 1)).close(']');
      line.close(']').key("t").number(p.t).close('}');
    }
    line.close(']');
  }
  line.key("size").numbers(o.box.size).key("velocity").numbers(o.velocity).close('}');
}

}  // namespace

PathPoint writtenPathPoint(const PathPoint& point) {
  // Predicted paths are estimates: 0.1 mm and 0.01 mm² are finer than their error by far,
  // and keep each point a few dozen bytes.
  const auto rounded = [](double v, double unit) {
    return std::isfinite(v) ? std::round(v / unit) * unit : v;
  };
  PathPoint out = point;
  for (int i = 0; i < 3; ++i) out.center[i] = rounded(point.center[i], 1e-4);
  for (int i = 0; i < 4; ++i) out.cov(i) = rounded(point.cov(i), 1e-8);
  return out;
}

json toJson(const ObstacleFrame& frame) {
  json obstacles = json::array();
  for (const Obstacle& o : frame.obstacles) obstacles.push_back(obstacleJson(o));
  return json{{"stamp", frame.stamp}, {"frame_id", frame.frame_id}, {"obstacles", obstacles}};
}

std::string toJsonLine(const ObstacleFrame& frame) {
  std::string out;
  out.reserve(256 + 1024 * frame.obstacles.size());
  JsonLine line(out);
  line.open('{').key("frame_id").string(frame.frame_id).key("obstacles").open('[');
  for (const Obstacle& o : frame.obstacles) writeObstacle(line, o);
  line.close(']').key("stamp").number(frame.stamp).close('}');
  return out;
}

std::string toDet3dLine(const DetectionFrame& frame, const std::string& frame_id) {
  json boxes = json::array();
  for (const Detection& d : frame.detections) {
    boxes.push_back(json{{"center", toJson(d.box.center)},
                         {"size", toJson(d.box.size)},
                         {"score", d.score},
                         {"class", !d.cls.empty() ? d.cls
                                   : d.person     ? "person"
                                                  : "object"}});
  }
  const json j{{"stamp", frame.stamp}, {"frame_id", frame_id}, {"boxes", boxes}};
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

TracksWriter::TracksWriter(const std::string& path) : path_(path), out_(path, std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot open " + path + " for writing");
}

void TracksWriter::write(const ObstacleFrame& frame) {
  out_ << toJsonLine(frame) << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write to " + path_);
}

ObstacleFrame parseTracksLine(const json& line) {
  return parseObstacleFrame(line);
}

std::vector<ObstacleFrame> readTracks(const std::string& path, ReadReport* report) {
  return readJsonLines<ObstacleFrame>(path, report, parseObstacleFrame);
}

std::vector<DetectionFrame> readDetections3d(const std::string& path, ReadReport* report) {
  return readJsonLines<DetectionFrame>(path, report, parseDetectionFrame);
}

}  // namespace lvdot
