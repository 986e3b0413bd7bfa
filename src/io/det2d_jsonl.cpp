#include "lvdot/io/det2d_jsonl.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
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

Detections2D parseFrame(const json& j, const ImageBounds& image) {
  Detections2D f;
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
  if (image_width <= 0 || image_height <= 0)
    throw std::invalid_argument("readDet2d: image size must be positive");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error("cannot read " + path + ": a directory");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  const ImageBounds image{static_cast<double>(image_width), static_cast<double>(image_height)};
  Det2dReadResult result;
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
      Detections2D frame = parseFrame(j, image);
      if (!result.frames.empty() && !(frame.stamp > result.frames.back().stamp))
        throw std::runtime_error("stamp not after the previous frame's");
      result.frames.push_back(std::move(frame));
    } catch (const std::runtime_error& e) {
      skip(line_no, e.what());
    }
  }
  if (in.bad()) throw std::runtime_error("cannot read " + path);
  return result;
}

std::string toDet2dLine(const Detections2D& frame) {
  // Ordered: "stamp" first, as FORMATS.md shows it, so the files read well by eye.
  using ordered = nlohmann::ordered_json;
  ordered boxes = ordered::array();
  for (const Detection2D& d : frame.boxes)
    boxes.push_back(ordered::array({d.box.x1, d.box.y1, d.box.x2, d.box.y2, d.score, d.label}));
  const ordered j{{"stamp", frame.stamp}, {"boxes", boxes}};
  return j.dump(-1, ' ', false, ordered::error_handler_t::replace);
}

}  // namespace lvdot
