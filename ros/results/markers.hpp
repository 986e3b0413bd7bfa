#pragma once
// RViz markers of the node's output: tracked obstacles (/lvdot/markers) and the fused
// detections of the last tick (/lvdot/debug_markers).
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "lvdot/core/types.hpp"
#include "result_msgs.hpp"

namespace lvdot::ros1 {

// Namespaces of the markers, one marker per obstacle in each (marker id = track id).
inline constexpr const char* kBoxNs = "boxes";              // CUBE, red dynamic / blue static
inline constexpr const char* kIdNs = "ids";                 // TEXT_VIEW_FACING, the id
inline constexpr const char* kVelocityNs = "velocity";      // ARROW from centre by 1 s of velocity
inline constexpr const char* kTrailNs = "trails";           // LINE_STRIP, the recent centres
inline constexpr const char* kPredictionNs = "prediction";  // LINE_STRIP, the predicted path
inline constexpr const char* kDetectionNs = "detections";   // LINE_LIST wire box, grey

// Builds each output frame's markers and keeps every live track's recent trajectory.
class ObstacleMarkers {
 public:
  explicit ObstacleMarkers(double trail_seconds = 2.0) : trail_seconds_(trail_seconds) {}

  // DELETEALL first, then per obstacle a box, its id and its velocity arrow, and a trail
  // of its centres over the last trail_seconds of stamps (once it has two). Tracks absent
  // from `frame` lose their trail. Obstacles with a non-finite box are skipped.
  msg::MarkerArray update(const ObstacleFrame& frame);

  std::size_t trailLength(int id) const;

 private:
  struct Sample {
    double stamp;
    Eigen::Vector3d center;
  };
  double trail_seconds_;
  std::map<int, std::deque<Sample>> trails_;
};

// DELETEALL, then one grey wire box (12 edges, LINE_LIST) per detection with a finite box.
msg::MarkerArray detectionMarkers(const std::vector<Detection>& detections, double stamp,
                                  const std::string& frame_id);

}  // namespace lvdot::ros1
