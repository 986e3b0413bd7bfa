#pragma once
// The baseline lvdot's tracker is measured against on another detector's boxes: AB3DMOT
// (Weng et al., IROS 2020) without the heading — Hungarian matching on 3D IoU, a
// constant-velocity Kalman filter of centre and size, birth after min_hits detections,
// death after max_age frames unmatched. Only for comparisons (`lvdot run --det3d F
// --tracker ab3dmot`); it has none of the dynamic identification.
#include <Eigen/Core>
#include <vector>

#include "lvdot/core/types.hpp"

namespace lvdot {

struct BaselineConfig {
  double min_iou = 0.01;   // AB3DMOT's 3D IoU threshold
  int min_hits = 3;        // reported once detected this often (or in the first min_hits frames)
  int max_age = 2;         // frames unmatched before a track dies
  double min_score = 0.0;  // boxes below are dropped before tracking
};

class BaselineTracker {
 public:
  explicit BaselineTracker(const BaselineConfig& config = {}) : config_(config) {}

  // One frame of boxes (points ignored); the tracks matched this frame and old enough.
  ObstacleFrame update(const DetectionFrame& frame);

 private:
  // State [x y z l w h vx vy vz] as AB3DMOT's (less the heading); P, Q, R as its defaults.
  struct Track {
    int id = 0;
    Eigen::Matrix<double, 9, 1> x;
    Eigen::Matrix<double, 9, 9> P;
    int hits = 1, since_update = 0;
  };
  Track start(const Box3& box);
  static void predict(Track& t, double dt);
  static void correct(Track& t, const Box3& box);
  static Box3 boxOf(const Track& t);

  BaselineConfig config_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  long frames_ = 0;
  double last_stamp_ = 0.0;
};

}  // namespace lvdot
