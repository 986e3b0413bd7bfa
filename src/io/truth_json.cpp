#include "lvdot/io/truth_json.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "lvdot/io/tracks_jsonl.hpp"

namespace lvdot {

using nlohmann::json;
namespace jf = json_fields;

namespace {

json toJson(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json frameJson(const TruthFrame& f) {
  json objects = json::array();
  for (const TruthObject& o : f.objects) {
    objects.push_back(json{{"id", o.id},
                           {"class", o.cls},
                           {"center", toJson(o.box.center)},
                           {"size", toJson(o.box.size)},
                           {"velocity", toJson(o.velocity)},
                           {"observable", o.observable}});
  }
  return json{{"stamp", f.stamp}, {"objects", objects}};
}

std::string dump(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

TruthObject parseObject(const json& j) {
  TruthObject o;
  o.id = jf::integer(j, "id");
  o.cls = jf::stringOr(j, "class", "person");
  o.box.center = jf::vec3(j, "center");
  o.box.size = jf::vec3(j, "size");
  o.velocity = jf::vec3Or(j, "velocity", Eigen::Vector3d::Zero());
  o.observable = jf::booleanOr(j, "observable", true);
  return o;
}

// Parses frames[index]; errors carry the location, e.g. `frames[3].objects[0]: ...`.
TruthFrame parseFrame(const json& j, std::size_t index) {
  const std::string where = "frames[" + std::to_string(index) + "]";
  TruthFrame f;
  const json* objects = nullptr;
  try {
    f.stamp = jf::number(j, "stamp");
    objects = &jf::array(j, "objects");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(where + ": " + e.what());
  }
  for (std::size_t i = 0; i < objects->size(); ++i) {
    try {
      f.objects.push_back(parseObject((*objects)[i]));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(where + ".objects[" + std::to_string(i) + "]: " + e.what());
    }
  }
  return f;
}

}  // namespace

Truth parseTruth(const json& j) {
  Truth truth;
  if (!j.is_object()) throw std::runtime_error("not a JSON object");
  if (j.contains("meta")) truth.meta = j.at("meta");
  const json& frames = jf::array(j, "frames");
  truth.frames.reserve(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) truth.frames.push_back(parseFrame(frames[i], i));
  return truth;
}

void writeTruth(const std::string& path, const std::vector<TruthFrame>& frames, const json& meta) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw std::runtime_error("cannot open " + path + " for writing");
  out << "{\"meta\": " << dump(meta.is_null() ? json::object() : meta) << ",\n \"frames\": [";
  for (std::size_t i = 0; i < frames.size(); ++i)
    out << (i == 0 ? "\n  " : ",\n  ") << dump(frameJson(frames[i]));
  out << "\n]}\n";
  out.flush();
  if (!out) throw std::runtime_error("cannot write to " + path);
}

Truth readTruth(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::stringstream text;
  text << in.rdbuf();
  json j;
  try {
    j = json::parse(text.str());
  } catch (const json::exception& e) {  // parse_error, or out_of_range: a number too large
    throw std::runtime_error(path + ": not valid JSON (" + e.what() + ")");
  }
  try {
    return parseTruth(j);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace lvdot
