#include "lvdot/io/det2d_jsonl.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "lvdot/io/tracks_jsonl.hpp"

namespace lvdot {

using nlohmann::json;

namespace {

// Within this many pixels outside the image a corner is clipped, beyond it the line is bad.
constexpr double kClipTolerance = 1.0;

struct ImageBounds {
  double width = 0, height = 0;
};

double element(const json& box, std::size_t i) {
  const json& v = box[i];
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw std::runtime_error("element " + std::to_string(i) + " must be a finite number");
  return v.get<double>();
}

void checkRange(double v1, double v2, double limit, const char* axis) {
  const std::string a(axis);
  if (v2 < v1) throw std::runtime_error(a + "2 < " + a + "1");
  if (v1 < -kClipTolerance || v2 > limit + kClipTolerance)
    throw std::runtime_error(a + " outside the image (more than 1 px)");
}

Detection2D parseBox(const json& box, const ImageBounds& image) {
  if (!box.is_array() || box.size() < 6)
    throw std::runtime_error("must be [x1, y1, x2, y2, score, label]");
  Detection2D d;
  d.box = {element(box, 0), element(box, 1), element(box, 2), element(box, 3)};
  d.score = element(box, 4);
  if (!box[5].is_string()) throw std::runtime_error("label must be a string");
  d.label = box[5].get<std::string>();
  checkRange(d.box.x1, d.box.x2, image.width, "x");
  checkRange(d.box.y1, d.box.y2, image.height, "y");
  d.box.x1 = std::clamp(d.box.x1, 0.0, image.width);
  d.box.x2 = std::clamp(d.box.x2, 0.0, image.width);
  d.box.y1 = std::clamp(d.box.y1, 0.0, image.height);
  d.box.y2 = std::clamp(d.box.y2, 0.0, image.height);
  return d;
}

int cameraOf(const json& j, std::size_t cameras) {
  if (!j.is_object() || !j.contains("camera")) return 0;
  const json& c = j["camera"];
  if (!c.is_number_integer() || c.get<long long>() < 0 ||
      c.get<long long>() >= static_cast<long long>(cameras))
    throw std::runtime_error("\"camera\" must be the index of one of the " +
                             std::to_string(cameras) + " camera(s)");
  return static_cast<int>(c.get<long long>());
}

Detections2D parseFrame(const json& j, const std::vector<ImageBounds>& images) {
  Detections2D f;
  f.camera = cameraOf(j, images.size());
  const ImageBounds& image = images[static_cast<std::size_t>(f.camera)];
  f.stamp = json_fields::number(j, "stamp");
  const json& boxes = json_fields::array(j, "boxes");
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    try {
      f.boxes.push_back(parseBox(boxes[i], image));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("boxes[" + std::to_string(i) + "]: " + e.what());
    }
  }
  return f;
}

}  // namespace

Det2dReadResult readDet2d(const std::string& path, int image_width, int image_height,
                          std::size_t max_warnings) {
  return readDet2d(path, {{image_width, image_height}}, max_warnings);
}

Det2dReadResult readDet2d(const std::string& path, const std::vector<std::array<int, 2>>& sizes,
                          std::size_t max_warnings) {
  if (sizes.empty()) throw std::invalid_argument("readDet2d: no camera");
  std::vector<ImageBounds> images;
  for (const auto& [w, h] : sizes) {
    if (w <= 0 || h <= 0) throw std::invalid_argument("readDet2d: image size must be positive");
    images.push_back({static_cast<double>(w), static_cast<double>(h)});
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error("cannot read " + path + ": a directory");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Det2dReadResult result;
  std::vector<double> last_stamp(images.size(), -std::numeric_limits<double>::infinity());
  const auto skip = [&](long line_no, const std::string& why) {
    ++result.skipped;
    if (result.warnings.size() < max_warnings)
      result.warnings.push_back(path + ":" + std::to_string(line_no) + ": " + why);
  };
  std::string line;
  long line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    ++result.lines;
    const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) {
      skip(line_no, "not valid JSON");
      continue;
    }
    try {
      Detections2D frame = parseFrame(j, images);
      double& last = last_stamp[static_cast<std::size_t>(frame.camera)];
      if (!(frame.stamp > last)) throw std::runtime_error("stamp not after the previous frame's");
      last = frame.stamp;
      result.frames.push_back(std::move(frame));
    } catch (const std::runtime_error& e) {
      skip(line_no, e.what());
    }
  }
  if (in.bad()) throw std::runtime_error("cannot read " + path);
  // Cameras may take turns in any order within the file; the stream is by stamp.
  std::stable_sort(result.frames.begin(), result.frames.end(),
                   [](const Detections2D& a, const Detections2D& b) { return a.stamp < b.stamp; });
  return result;
}

std::string toDet2dLine(const Detections2D& frame) {
  // Ordered: "stamp" first, as docs/formats.md shows it, so the files read well by eye.
  using ordered = nlohmann::ordered_json;
  ordered boxes = ordered::array();
  for (const Detection2D& d : frame.boxes)
    boxes.push_back(ordered::array({d.box.x1, d.box.y1, d.box.x2, d.box.y2, d.score, d.label}));
  ordered j{{"stamp", frame.stamp}};
  if (frame.camera != 0) j["camera"] = frame.camera;
  j["boxes"] = boxes;
  return j.dump(-1, ' ', false, ordered::error_handler_t::replace);
}

}  // namespace lvdot
