#pragma once
// Boxes and frames of another detector (det3d) for the tracker's tests.
#include <string>
#include <utility>
#include <vector>

#include "lvdot/core/types.hpp"

namespace lvdot {

// A person's whole box at (x, y), as a learned detector reports it (no points).
inline Detection person(double x, double y, double score = 0.9, const std::string& cls = "person") {
  Detection d;
  d.box = d.visible = Box3{Eigen::Vector3d(x, y, 0.85), Eigen::Vector3d(0.5, 0.5, 1.7)};
  d.score = score;
  d.cls = cls;
  d.person = cls == "person";
  return d;
}

// A frame of boxes at `stamp`, seen from the world origin.
inline DetectionFrame frame(double stamp, std::vector<Detection> detections) {
  DetectionFrame f;
  f.stamp = stamp;
  f.detections = std::move(detections);
  return f;
}

// The ids a frame reports, in order.
inline std::vector<int> ids(const ObstacleFrame& out) {
  std::vector<int> v;
  for (const Obstacle& o : out.obstacles) v.push_back(o.id);
  return v;
}

}  // namespace lvdot
