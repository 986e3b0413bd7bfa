#include "lvdot/color/yolo_detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "lvdot/color/letterbox.hpp"

namespace lvdot {

namespace fs = std::filesystem;

namespace {

bool isFile(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::string joinPath(const std::string& dir, const std::string& file) {
  return (fs::path(dir) / file).string();
}

std::string displayPath(const std::string& dir) {
  std::error_code ec;
  const fs::path abs = fs::absolute(dir, ec);
  return ec ? dir : abs.lexically_normal().string();
}

void requireFile(const std::string& what, const std::string& path) {
  if (!isFile(path)) throw ModelError("YOLO " + what + " " + path + ": file not found");
}

// One class name per line; trailing blanks and '\r' (files edited on Windows) trimmed.
std::vector<std::string> readNames(const std::string& path) {
  requireFile("names", path);
  std::ifstream in(path);
  if (!in) throw ModelError("YOLO names " + path + ": cannot be read");
  std::vector<std::string> names;
  std::string line;
  while (std::getline(in, line)) {
    line.erase(line.find_last_not_of(" \t\r") + 1);
    names.push_back(line);
  }
  while (!names.empty() && names.back().empty()) names.pop_back();
  if (names.empty()) throw ModelError("YOLO names " + path + ": no class names");
  return names;
}

// Darknet's weights header: major, minor, revision (int32), then the images seen, an int64
// from format 0.2 on and an int32 before (darknet's parser.c).
std::uintmax_t weightsHeaderBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::int32_t version[3] = {0, 0, 0};
  in.read(reinterpret_cast<char*>(version), sizeof(version));
  if (!in) throw ModelError("YOLO weights " + path + ": no complete header (truncated?)");
  const std::int64_t major = version[0], minor = version[1];  // 64 bits: garbage can't overflow
  const bool seen64 = major * 10 + minor >= 2 && major < 1000 && minor < 1000;
  return sizeof(version) + (seen64 ? 8 : 4);
}

// The learned parameters OpenCV read: every layer blob but the region layers' anchors,
// which come from the cfg. OpenCV reads past the end of a short weights file without
// complaint, so this count against the file size is what catches a truncated download.
std::uintmax_t parameterCount(cv::dnn::Net& net) {
  std::uintmax_t count = 0;
  for (const std::string& name : net.getLayerNames()) {
    const cv::Ptr<cv::dnn::Layer> layer = net.getLayer(name);
    if (layer->type == "Region") continue;
    for (const cv::Mat& blob : layer->blobs) count += blob.total();
  }
  return count;
}

cv::dnn::Net readDarknet(const std::string& cfg, const std::string& weights) {
  const std::string blame = weights.empty() ? "cfg " + cfg : "weights " + weights;
  cv::dnn::Net net;
  try {
    net = cv::dnn::readNetFromDarknet(cfg, weights);
  } catch (const cv::Exception& e) {
    throw ModelError("YOLO " + blame + ": OpenCV cannot parse it (" + e.err + ")");
  }
  if (net.empty()) throw ModelError("YOLO " + blame + ": OpenCV read no network");
  return net;
}

// Parses the cfg alone first, so a parse error is blamed on the right file.
cv::dnn::Net loadNet(const std::string& cfg, const std::string& weights) {
  requireFile("cfg", cfg);
  requireFile("weights", weights);
  readDarknet(cfg, "");
  cv::dnn::Net net = readDarknet(cfg, weights);
  std::uintmax_t params = 0;
  try {
    params = parameterCount(net);
  } catch (const cv::Exception& e) {
    throw ModelError("YOLO weights " + weights + ": OpenCV cannot use them (" + e.err + ")");
  }
  const std::uintmax_t expected = weightsHeaderBytes(weights) + 4 * params;
  std::error_code ec;
  const std::uintmax_t actual = fs::file_size(weights, ec);
  if (actual != expected) {
    throw ModelError("YOLO weights " + weights + ": " + std::to_string(actual) + " bytes, but " +
                     cfg + " needs " + std::to_string(expected) +
                     " (truncated, or weights of another network)");
  }
  net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  return net;
}

// The searched folders, absolute, for messages.
std::string lookedIn(const YoloConfig& config) {
  std::string looked;
  for (const std::string& d : modelDirCandidates(config))
    looked += (looked.empty() ? "" : ", ") + displayPath(d);
  return looked.empty() ? "nowhere: the executable's path is unknown" : looked;
}

void validate(const YoloConfig& c) {
  if (c.input_size < 32 || c.input_size % 32 != 0)
    throw std::invalid_argument("YOLO input_size must be a positive multiple of 32, got " +
                                std::to_string(c.input_size));
  if (!(c.confidence >= 0 && c.confidence <= 1) || !(c.nms >= 0 && c.nms <= 1))
    throw std::invalid_argument("YOLO confidence and nms must lie in [0, 1]");
}

struct Candidates {
  std::vector<cv::Rect2d> rects;
  std::vector<float> scores;
};

// One output row's box (centre and size normalised to the input) in image pixels, clipped.
cv::Rect2d rowBox(const float* row, const Letterbox& lb, const cv::Size& image) {
  const double s = lb.size;
  const double cx = row[0] * s, cy = row[1] * s, hw = 0.5 * row[2] * s, hh = 0.5 * row[3] * s;
  const cv::Point2d a = lb.toImage({cx - hw, cy - hh});
  const cv::Point2d b = lb.toImage({cx + hw, cy + hh});
  const double x1 = std::clamp(a.x, 0.0, static_cast<double>(image.width));
  const double y1 = std::clamp(a.y, 0.0, static_cast<double>(image.height));
  const double x2 = std::clamp(b.x, 0.0, static_cast<double>(image.width));
  const double y2 = std::clamp(b.y, 0.0, static_cast<double>(image.height));
  return {x1, y1, x2 - x1, y2 - y1};
}

bool finiteRow(const float* row, int n) {
  return std::all_of(row, row + n, [](float v) { return std::isfinite(v); });
}

}  // namespace

std::vector<std::string> modelDirCandidates(const YoloConfig& config, const std::string& exe) {
  if (!config.model_dir.empty()) return {config.model_dir};
  const char* env = std::getenv("LVDOT_MODEL_DIR");
  if (env != nullptr && *env != '\0') return {env};
  if (exe.empty()) return {};
  // Next to the executable, not the working directory: lvdot finds its model from any cwd.
  const fs::path bin = fs::path(exe).parent_path();
  return {(bin / "models" / kModelFolder).lexically_normal().string(),
          (bin / ".." / "share" / "lvdot" / "models" / kModelFolder).lexically_normal().string()};
}

std::vector<std::string> modelDirCandidates(const YoloConfig& config) {
  return modelDirCandidates(config, executablePath());
}

std::string findModelDir(const YoloConfig& config) {
  for (const std::string& dir : modelDirCandidates(config))
    if (isFile(joinPath(dir, config.cfg))) return dir;
  return "";
}

YoloDetector::YoloDetector(const YoloConfig& config) : config_(config) {
  validate(config_);
  const std::string dir = findModelDir(config_);
  if (dir.empty())
    throw ModelError("YOLO cfg " + config_.cfg + ": file not found (looked in " +
                     lookedIn(config_) + ")");
  config_.model_dir = dir;
  if (config_.threads > 0) cv::setNumThreads(config_.threads);
  const std::string cfg = joinPath(dir, config_.cfg);
  const std::string names = joinPath(dir, config_.names);
  net_ = loadNet(cfg, joinPath(dir, config_.weights));
  names_ = readNames(names);
  for (const std::string& cls : config_.classes) {
    const auto it = std::find(names_.begin(), names_.end(), cls);
    if (it == names_.end()) throw ModelError("YOLO names " + names + ": no class '" + cls + "'");
    kept_.push_back(static_cast<int>(it - names_.begin()));
  }
  outputs_ = net_.getUnconnectedOutLayersNames();

  // One pass on a blank input: checks the network runs and its outputs are detection rows
  // with one column per name (and warms up OpenCV's buffers for the first real frame).
  std::vector<cv::Mat> outs;
  try {
    outs = forward(
        cv::Mat(config_.input_size, config_.input_size, CV_8UC3, cv::Scalar::all(kLetterboxGrey)));
  } catch (const cv::Exception& e) {
    throw ModelError("YOLO cfg " + cfg + ": OpenCV cannot run the network (" + e.err + ")");
  }
  for (const cv::Mat& out : outs) {
    if (out.dims != 2 || out.type() != CV_32F || out.cols <= 5)
      throw ModelError("YOLO cfg " + cfg + ": the network does not output YOLO detection rows");
    if (out.cols != 5 + static_cast<int>(names_.size()))
      throw ModelError("YOLO names " + names + ": " + std::to_string(names_.size()) +
                       " names, but the network outputs " + std::to_string(out.cols - 5) +
                       " classes");
  }
}

std::vector<cv::Mat> YoloDetector::forward(const cv::Mat& input) {
  rgbBlobInto(input, blob_);  // RGB: the image is BGR, darknet weights expect RGB
  net_.setInput(blob_);
  std::vector<cv::Mat> outs;
  net_.forward(outs, outputs_);
  return outs;
}

Detections2D YoloDetector::detect(const ColorImage& image) {
  if (image.image.empty()) throw std::invalid_argument("YoloDetector::detect: empty image");
  if (image.image.type() != CV_8UC3)
    throw std::invalid_argument("YoloDetector::detect: expected a CV_8UC3 BGR image, got " +
                                cv::typeToString(image.image.type()));
  const cv::Size size = image.image.size();
  const Letterbox lb = letterboxFor(size, config_.input_size);
  letterboxInto(image.image, lb, canvas_);
  const std::vector<cv::Mat> outs = forward(canvas_);

  // OpenCV's region layer (4.6) already multiplies the class columns by the objectness
  // (column 4) and zeroes products below its own threshold, so a column is the score.
  std::vector<Candidates> per_class(kept_.size());
  for (const cv::Mat& out : outs) {
    for (int r = 0; r < out.rows; ++r) {
      const float* row = out.ptr<float>(r);
      if (!finiteRow(row, out.cols)) continue;
      for (std::size_t k = 0; k < kept_.size(); ++k) {
        const float score = row[5 + kept_[k]];
        if (score < config_.confidence) continue;
        const cv::Rect2d rect = rowBox(row, lb, size);
        if (rect.width <= 0 || rect.height <= 0) continue;
        per_class[k].rects.push_back(rect);
        per_class[k].scores.push_back(score);
      }
    }
  }

  Detections2D result;
  result.stamp = image.stamp;
  for (std::size_t k = 0; k < kept_.size(); ++k) {
    const Candidates& c = per_class[k];
    std::vector<int> keep;
    // Threshold 0 (OpenCV keeps scores > it): the candidates are already filtered.
    cv::dnn::NMSBoxes(c.rects, c.scores, 0.0f, static_cast<float>(config_.nms), keep);
    for (int i : keep) {
      const cv::Rect2d& r = c.rects[i];
      result.boxes.push_back({Box2{r.x, r.y, r.x + r.width, r.y + r.height},
                              static_cast<double>(c.scores[i]), names_[kept_[k]]});
    }
  }
  std::sort(result.boxes.begin(), result.boxes.end(),
            [](const Detection2D& a, const Detection2D& b) {
              return std::tie(b.score, a.box.x1, a.box.y1, a.box.x2, a.box.y2, a.label) <
                     std::tie(a.score, b.box.x1, b.box.y1, b.box.x2, b.box.y2, b.label);
            });
  return result;
}

std::unique_ptr<Detector2D> makeYoloDetector(const YoloConfig& config, std::string* warning) {
  const auto warn = [warning](const std::string& what) {
    if (warning != nullptr)
      *warning = "color detection off: " + what + "; set color.model_dir or LVDOT_MODEL_DIR";
  };
  const std::string dir = findModelDir(config);
  if (dir.empty()) {
    warn("no YOLO model found (looked in " + lookedIn(config) + " for " + config.cfg + ")");
    return nullptr;
  }
  if (!isFile(joinPath(dir, config.weights))) {
    warn("no YOLO weights found (" + displayPath(joinPath(dir, config.weights)) + ")");
    return nullptr;
  }
  YoloConfig found = config;
  found.model_dir = dir;
  return std::make_unique<YoloDetector>(found);
}

}  // namespace lvdot
