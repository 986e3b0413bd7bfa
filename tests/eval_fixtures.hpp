#pragma once
// Small builders of truth and output frames shared by the evaluation tests.
#include <gtest/gtest.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "lvdot/core/rng.hpp"
#include "lvdot/eval/metrics.hpp"

namespace lvdot::test {

inline Box3 box(double x, double y = 0.0, double sx = 1.0) {
  return Box3{Eigen::Vector3d(x, y, 0.5), Eigen::Vector3d(sx, 1.0, 1.0)};
}

inline TruthObject object(int id, const Box3& b, bool observable = true) {
  TruthObject o;
  o.id = id;
  o.box = b;
  o.observable = observable;
  return o;
}

inline Obstacle prediction(int id, const Box3& b, bool dynamic = true) {
  Obstacle o;
  o.id = id;
  o.box = b;
  o.dynamic = dynamic;
  return o;
}

inline ObstacleFrame outputFrame(double stamp, std::vector<Obstacle> obstacles) {
  ObstacleFrame f;
  f.stamp = stamp;
  f.obstacles = std::move(obstacles);
  return f;
}

inline const ThresholdResult& at(const EvalResult& r, double tau) {
  const ThresholdResult* t = findThreshold(r, tau);
  EXPECT_NE(t, nullptr) << tau;
  static const ThresholdResult none;
  return t ? *t : none;
}

inline TruthFrame truthAt(double t, const std::vector<int>& ids) {
  TruthFrame f{t, {}};
  for (int id : ids) f.objects.push_back(object(id, box(3.0 * id)));
  return f;
}

// Random scene: jittered, dropped and extra boxes, all observable.
inline std::pair<std::vector<TruthFrame>, std::vector<ObstacleFrame>> randomScene(
    std::uint64_t seed) {
  Rng rng(seed);
  std::vector<TruthFrame> truth;
  std::vector<ObstacleFrame> out;
  for (int k = 0; k < 30; ++k) {
    TruthFrame tf{100.0 + 0.1 * k, {}};
    ObstacleFrame of = outputFrame(tf.stamp + rng.uniform(-0.03, 0.03), {});
    for (int i = 0; i < 6; ++i) {
      const double y = rng.uniform(-1, 1);  // sequenced, y first: the order first drawn in
      const Box3 b{Eigen::Vector3d(2.0 * i + rng.uniform(-0.3, 0.3), y, 0.85),
                   Eigen::Vector3d(0.5, 0.5, 1.7)};
      tf.objects.push_back(object(i, b));
      if (rng.bernoulli(0.15)) continue;
      Box3 p = b;
      const double dz = rng.normal(0, 0.1), dy = rng.normal(0, 0.12);  // sequenced, z first
      p.center += Eigen::Vector3d(rng.normal(0, 0.12), dy, dz);
      p.size = p.size.cwiseProduct(Eigen::Vector3d::Constant(1.0 + rng.normal(0, 0.1)));
      of.obstacles.push_back(prediction(i, p));
    }
    if (rng.bernoulli(0.3)) of.obstacles.push_back(prediction(99, box(rng.uniform(0, 12))));
    truth.push_back(tf);
    out.push_back(of);
  }
  return {truth, out};
}

}  // namespace lvdot::test
