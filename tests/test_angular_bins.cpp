// AngularBins::of must give exactly the float formula's bins (exactOf): RangeImage's
// visibility test, and so the tracks, depend on every direction's bin.
#include <gtest/gtest.h>

#include <cmath>

#include "lvdot/core/rng.hpp"
#include "lvdot/tracking/angular_bins.hpp"

namespace lvdot {
namespace {

int mismatches(const AngularBins& bins, const Eigen::Vector3f& d) {
  const float range = d.norm();
  if (!(range > 1e-3f)) return 0;
  const int fast = bins.of(d, range), exact = bins.exactOf(d, range);
  EXPECT_EQ(fast, exact) << d.transpose() << " at " << bins.binDegrees() << "°";
  return fast != exact;
}

Eigen::Vector3f direction(double azimuth, double elevation, double range) {
  return Eigen::Vector3f(static_cast<float>(range * std::cos(elevation) * std::cos(azimuth)),
                         static_cast<float>(range * std::cos(elevation) * std::sin(azimuth)),
                         static_cast<float>(range * std::sin(elevation)));
}

TEST(AngularBins, RandomDirectionsGetTheFormulasBins) {
  for (const double deg : {2.0, 0.1, 1.0, 5.0, 7.3}) {
    const AngularBins bins(deg);
    Rng rng(17);
    int bad = 0;
    for (int i = 0; i < 300000 && bad < 5; ++i) {
      const Eigen::Vector3f d(static_cast<float>(rng.uniform(-30, 30)),
                              static_cast<float>(rng.uniform(-30, 30)),
                              static_cast<float>(rng.uniform(-10, 10)));
      bad += mismatches(bins, d);
    }
  }
}

// Directions a hair to either side of every bin edge, where the fast path must hand over.
TEST(AngularBins, DirectionsAtTheEdgesGetTheFormulasBins) {
  for (const double deg : {2.0, 0.1, 5.0, 7.3}) {
    const AngularBins bins(deg);
    const double step = std::max(deg, 0.1) * M_PI / 180.0;
    Rng rng(5);
    int bad = 0;
    for (int k = 0; k <= bins.cols() && bad < 5; ++k)
      for (const double off : {-1e-3, -1e-5, -1e-6, -1e-7, 0.0, 1e-7, 1e-6, 1e-5, 1e-3}) {
        const double elevation = rng.uniform(-1.2, 1.2), range = rng.uniform(0.5, 60.0);
        bad += mismatches(bins, direction(k * step - M_PI + off, elevation, range));
      }
    for (int k = 0; k <= bins.rows() && bad < 5; ++k)
      for (const double off : {-1e-3, -1e-5, -1e-6, -1e-7, 0.0, 1e-7, 1e-6, 1e-5, 1e-3}) {
        const double azimuth = rng.uniform(-M_PI, M_PI), range = rng.uniform(0.5, 60.0);
        bad += mismatches(bins, direction(azimuth, k * step - M_PI / 2 + off, range));
      }
  }
}

// The axes, both zeros' signs (atan2 tells -π from π by the sign of y = 0), the poles.
TEST(AngularBins, AxesZerosAndPolesGetTheFormulasBins) {
  const AngularBins bins(2.0);
  const float z = 0.0f, nz = -0.0f;
  for (const float x : {1.0f, -1.0f, z, nz, 1e-30f, -1e-30f})
    for (const float y : {1.0f, -1.0f, z, nz, 1e-30f, -1e-30f})
      for (const float h : {0.0f, 0.5f, -0.5f, 1e6f, -1e6f, 1e-30f}) mismatches(bins, {x, y, h});
}

}  // namespace
}  // namespace lvdot
