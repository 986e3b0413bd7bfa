#pragma once
// The color stage's interface (paper §III-B): one color image in, 2D boxes of the dynamic
// classes out. Implementations: YoloDetector (OpenCV DNN); replays of outside detections
// and the simulator's detector produce Detections2D messages directly.
#include "lvdot/core/types.hpp"

namespace lvdot {

class Detector2D {
 public:
  virtual ~Detector2D() = default;
  // Boxes in the image's pixel coordinates, stamped with the image's stamp.
  virtual Detections2D detect(const ColorImage& image) = 0;
};

}  // namespace lvdot
