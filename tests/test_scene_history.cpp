// The displacement check's earlier scene (SceneHistory) at different LiDAR rates.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lvdot/core/rng.hpp"
#include "lvdot/tracking/dynamic_classifier.hpp"

namespace lvdot {
namespace {

// A walker's surface (a 0.25 m cylinder, 0.3–1.7 m up) at `x`, sampled with `n` random
// points: the voxel cap leaves about as many on a near person whatever the rate.
Cloud walker(double x, int n, Rng& rng) {
  Cloud out;
  for (int i = 0; i < n; ++i) {
    const double z = rng.uniform(0.3, 1.7);
    const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
    out.emplace_back(static_cast<float>(x + 0.25 * std::cos(a)),
                     static_cast<float>(0.25 * std::sin(a)), static_cast<float>(z));
  }
  return out;
}

struct WalkerCheck {
  std::size_t reference_points = 0;
  double displaced = -1.0;
};

// A walker at 0.6 m/s after 1.5 s of scans at `rate`, each scan with 1000 points on them:
// the size of the earlier scene it is compared with, and its displaced fraction.
WalkerCheck walkerAt(double rate, double reference_voxel) {
  DynamicConfig config;
  config.reference_voxel = reference_voxel;
  SceneHistory history(config);
  Rng rng(7);
  const double period = 1.0 / rate, speed = 0.6;
  const int scans = static_cast<int>(std::lround(1.5 * rate));
  for (int k = 0; k < scans; ++k)
    history.push(k * period, period, walker(speed * k * period, 1000, rng));
  const double now = scans * period;
  const PastScene past = history.past(now, period);
  EXPECT_FALSE(past.empty());
  const PastScene points_only{past.grid, past.centroids, nullptr};  // no visibility test
  const auto fraction =
      points_only.displaced(walker(speed * now, 1000, rng), config.displacement_threshold);
  EXPECT_TRUE(fraction.has_value());
  return {past.size(), fraction.value_or(-1.0)};
}

// reference_span_s merges 3 scans at 10 Hz and 6 at 20 Hz: unfiltered, the reference holds
// twice the points at 20 Hz; filtered, about as many at both rates.
TEST(SceneHistory, FilteredReferenceSizeDoesNotDependOnTheScansMerged) {
  EXPECT_EQ(walkerAt(20.0, 0.0).reference_points, 2 * walkerAt(10.0, 0.0).reference_points);
  const double ratio = static_cast<double>(walkerAt(20.0, 0.2).reference_points) /
                       static_cast<double>(walkerAt(10.0, 0.2).reference_points);
  EXPECT_NEAR(ratio, 1.0, 0.1);
}

// A walker overlaps their own earlier body. Against the dense reference, points of the
// overlap find an earlier neighbour however little of the body is there; against the
// filtered one (a point per 0.2 m voxel) the verdict follows where the body was, not how
// densely it was sampled: more of the walker is displaced, at both rates alike.
TEST(SceneHistory, WalkerIsMoreDisplacedAgainstTheFilteredReference) {
  for (const double rate : {10.0, 20.0}) {
    const double dense = walkerAt(rate, 0.0).displaced, filtered = walkerAt(rate, 0.2).displaced;
    EXPECT_GT(filtered, dense + 0.05) << rate << " Hz: " << dense << " " << filtered;
  }
}

// A static surface stays undisplaced against a filtered reference: its points lie within
// voxel / √2 of a centroid, under the threshold.
TEST(SceneHistory, StaticSurfaceIsNotDisplacedAgainstTheFilteredReference) {
  DynamicConfig config;  // reference_voxel 0.2, threshold 0.15
  SceneHistory history(config);
  Rng rng(3);
  const auto wall = [&rng] {
    Cloud c;
    for (int i = 0; i < 400; ++i) {
      const double z = rng.uniform(0.3, 1.9);
      c.emplace_back(4.0f, static_cast<float>(rng.uniform(-2.0, 2.0)), static_cast<float>(z));
    }
    return c;
  };
  for (int k = 0; k < 10; ++k) history.push(0.1 * k, 0.1, wall());
  const PastScene past = history.past(1.0, 0.1);
  ASSERT_NE(past.centroids, nullptr);
  const auto fraction = displacedFraction(wall(), *past.centroids, config.displacement_threshold);
  ASSERT_TRUE(fraction.has_value());
  EXPECT_LT(*fraction, 0.02);
}

}  // namespace
}  // namespace lvdot
