#pragma once
// Synthetic detections shared by the tracker tests.
#include <vector>

#include "lvdot/core/rng.hpp"
#include "lvdot/tracking/tracker.hpp"

namespace lvdot::test {

inline const Eigen::Vector3d kPersonSize(0.5, 0.5, 1.7);

// The face of a box that looks toward -y (sensor side), as a voxel-filtered sweep sees it:
// one point per 0.1 m world voxel, jittered, 20% dropped, resampled every frame.
inline Cloud facePoints(const Box3& box, Rng& rng) {
  Cloud pts;
  const Eigen::Vector3d lo = box.min(), hi = box.max();
  for (double x = std::floor(lo.x() / 0.1) * 0.1 + 0.05; x < hi.x(); x += 0.1)
    for (double z = std::floor(lo.z() / 0.1) * 0.1 + 0.05; z < hi.z(); z += 0.1) {
      if (x < lo.x() || z < lo.z() || rng.bernoulli(0.2)) continue;
      // Sequenced draws, last first: the order gcc evaluated these arguments in.
      const double dz = rng.uniform(-0.03, 0.03);
      const double dy = rng.normal(0, 0.01);
      pts.emplace_back(x + rng.uniform(-0.03, 0.03), lo.y() + dy, z + dz);
    }
  return pts;
}

// A static wall at y = 6 m, 12 m wide, 2 m high.
inline Cloud wall(Rng& rng) {
  return facePoints(Box3{{0, 6.1, 1.0}, {12, 0.2, 2.0}}, rng);
}

struct Object {
  Eigen::Vector3d center;
  bool person = false;
};

// One frame: detections of the objects (centre and size noise `sigma`) and the scene cloud.
struct Frame {
  DetectionFrame detections;
  Cloud scene;
};

inline Frame makeFrame(double stamp, const std::vector<Object>& objects, Rng& rng,
                       double sigma = 0.02) {
  Frame f;
  f.detections.stamp = stamp;
  f.scene = wall(rng);
  for (const Object& o : objects) {
    Detection d;
    const double nz = rng.normal(0, sigma);  // sequenced, last first (as gcc evaluated them)
    const double ny = rng.normal(0, sigma);
    const Eigen::Vector3d noise(rng.normal(0, sigma), ny, nz);
    d.box = Box3{o.center + noise, kPersonSize + Eigen::Vector3d::Constant(rng.normal(0, sigma))};
    d.points = facePoints(Box3{o.center, kPersonSize}, rng);
    d.visible = boundingBox(d.points);
    d.sources = kFromLidar;
    d.person = o.person;
    f.scene.insert(f.scene.end(), d.points.begin(), d.points.end());
    f.detections.detections.push_back(std::move(d));
  }
  return f;
}

inline const Obstacle* nearest(const ObstacleFrame& out, const Eigen::Vector3d& p) {
  const Obstacle* best = nullptr;
  for (const Obstacle& o : out.obstacles)
    if (!best || (o.box.center - p).norm() < (best->box.center - p).norm()) best = &o;
  return best;
}

inline const Obstacle* byId(const ObstacleFrame& out, int id) {
  for (const Obstacle& o : out.obstacles)
    if (o.id == id) return &o;
  return nullptr;
}

}  // namespace lvdot::test
