#pragma once
// Parameters of the YOLO color detector (color/yolo_detector.hpp), apart from it so that
// the configuration does not pull in OpenCV's DNN headers.
#include <string>
#include <vector>

namespace lvdot {

struct YoloConfig {
  std::string model_dir;                     // "" = search (see findModelDir)
  std::string cfg = "yolo-fastest-1.1.cfg";  // darknet network description, in model_dir
  std::string weights = "yolo-fastest-1.1.weights";
  std::string names = "coco.names";  // one class name per line, in output order
  int input_size = 320;              // square network input, a multiple of 32
  // Minimum objectness × class probability. 0.4: Yolo-Fastest scores people in full view
  // 0.5–0.98, a partly hidden one 0.4–0.5; below that duplicates and clutter dominate.
  // A false person box marks an obstacle dynamic, a missed one is still caught by the
  // LiDAR velocity test, so precision weighs more. (OpenCV zeroes scores below 0.2 itself.)
  double confidence = 0.4;
  double nms = 0.45;                           // IoU above which a lower-scored box is dropped
  std::vector<std::string> classes{"person"};  // the dynamic classes kept (names-file names)
  // OpenCV's worker threads. cv::setNumThreads is process-wide: it changes every OpenCV
  // call in the program, so it is only set when > 0. 0 leaves OpenCV's setting alone (by
  // default one thread per core): on 2 idle cores a 320 frame took 5.9 ms against 10.0 ms
  // on one, the same boxes to the last bit (docs/benchmarks.md, "YOLO on OpenCV's threads").
  int threads = 0;
};

}  // namespace lvdot
