#pragma once
// YOLO person detector (paper §III-B, color stage) run through OpenCV DNN on darknet files:
// Yolo-Fastest 1.1 by default (COCO, ~1.4 MB). The model ships with the project in
// models/yolo-fastest-1.1 (installed to share/lvdot/models); findModelDir finds it.
#include <memory>
#include <opencv2/dnn.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "lvdot/color/detector_2d.hpp"
#include "lvdot/color/yolo_config.hpp"
#include "lvdot/core/executable.hpp"

namespace lvdot {

// The default model's folder name, under a models/ folder.
inline constexpr const char* kModelFolder = "yolo-fastest-1.1";

// The folders searched for the model, in order: the configured model_dir if non-empty;
// else $LVDOT_MODEL_DIR if set and non-empty; else, beside the executable `exe`,
// <exe dir>/models/yolo-fastest-1.1 (the build tree, where CMake links the source's
// models/) and <exe dir>/../share/lvdot/models/yolo-fastest-1.1 (an install tree), both
// normalised; none when `exe` is "". An explicit folder is never followed by the search
// list: a wrong setting is reported, not silently replaced.
std::vector<std::string> modelDirCandidates(const YoloConfig& config, const std::string& exe);
// The same for the running program (executablePath()).
std::vector<std::string> modelDirCandidates(const YoloConfig& config);

// The first candidate folder holding config.cfg; "" when none does.
std::string findModelDir(const YoloConfig& config);

// A model file that is missing, unreadable, corrupt or inconsistent; the message names it.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class YoloDetector : public Detector2D {
 public:
  // Loads cfg, weights and names from findModelDir(config) (or config.model_dir when the
  // search finds nothing, so the error names the file looked for). Throws ModelError when
  // a file is missing or corrupt (a weights file whose size does not match the cfg's
  // parameter count, a names file whose line count does not match the network's classes)
  // or a kept class is not in the names file; std::invalid_argument for a bad input_size.
  explicit YoloDetector(const YoloConfig& config = {});

  // Boxes of the kept classes in image pixels, clipped to the image, after per-class NMS,
  // sorted by score (descending), then x1, y1. Stamped with the image's stamp.
  // Throws std::invalid_argument for an empty image or one that is not CV_8UC3.
  Detections2D detect(const ColorImage& image) override;

  const YoloConfig& config() const { return config_; }
  const std::vector<std::string>& classNames() const { return names_; }

 private:
  std::vector<cv::Mat> forward(const cv::Mat& input);

  YoloConfig config_;
  cv::dnn::Net net_;
  std::vector<std::string> names_;
  std::vector<int> kept_;  // indices into names_ of config_.classes
  std::vector<std::string> outputs_;
  cv::Mat canvas_, blob_;  // the letterboxed image and the network input, reused per frame
};

// The detector, or nullptr with one sentence in *warning (when non-null) if no model is
// found: no folder holds the cfg, or it lacks the weights. A model that is found but
// corrupt still throws ModelError: that is a user error to report, not to hide.
std::unique_ptr<Detector2D> makeYoloDetector(const YoloConfig& config, std::string* warning);

}  // namespace lvdot
