// ScanWindow: which earlier scans a LiDAR scan is clustered with.
#include <gtest/gtest.h>

#include "lvdot/lidar/lidar_detector.hpp"
#include "lvdot/lidar/scan_window.hpp"

namespace lvdot {
namespace {

// One point per scan, its x the scan's index: the merged cloud names the scans it holds.
std::size_t scansHeld(double rate, double jitter, int scans, double integration_s) {
  ScanWindow window;
  std::size_t held = 0;
  for (int k = 0; k < scans; ++k) {
    const double stamp = k / rate + ((k % 2) ? jitter : -jitter);
    const Cloud& merged =
        window.add(stamp, Cloud{Point(static_cast<float>(k), 0, 0)}, integration_s);
    EXPECT_EQ(merged.back().x(), static_cast<float>(k));  // the newest scan always
    held = merged.size();
  }
  return held;
}

TEST(ScanWindow, HoldsTheScansOfItsDurationAtEveryRate) {
  EXPECT_EQ(scansHeld(10.0, 0.0, 20, 0.1), 1u);
  EXPECT_EQ(scansHeld(10.0, 0.005, 20, 0.1), 1u);  // a real driver's jittered stamps
  EXPECT_EQ(scansHeld(20.0, 0.0, 20, 0.1), 2u);
  EXPECT_EQ(scansHeld(20.0, 0.004, 20, 0.1), 2u);
  EXPECT_EQ(scansHeld(30.0, 0.0, 20, 0.1), 3u);
  EXPECT_EQ(scansHeld(20.0, 0.0, 20, 0.0), 1u);      // off
  EXPECT_EQ(scansHeld(1000.0, 0.0, 100, 1.0), 16u);  // bounded
}

TEST(ScanWindow, StartsAgainWhenTheClockGoesBackOrJumps) {
  ScanWindow window;
  window.add(10.0, Cloud{Point(1, 0, 0)}, 0.1);
  EXPECT_EQ(window.add(10.05, Cloud{Point(2, 0, 0)}, 0.1).size(), 2u);
  EXPECT_EQ(window.add(5.0, Cloud{Point(3, 0, 0)}, 0.1).size(), 1u);     // back: a new recording
  EXPECT_EQ(window.add(3600.0, Cloud{Point(4, 0, 0)}, 0.1).size(), 1u);  // an hour on
  EXPECT_EQ(window.add(3600.05, Cloud{Point(5, 0, 0)}, 0.1).size(), 2u);
}

}  // namespace
}  // namespace lvdot

namespace lvdot {
namespace {

TEST(ScanWindow, CountsTheReturnsItHolds) {
  ScanWindow window;
  window.add(0.0, Cloud{Point(1, 0, 0)}, 0.1, 9700);
  window.add(0.05, Cloud{Point(2, 0, 0)}, 0.1, 9600);
  EXPECT_EQ(window.returns(), 19300u);
  window.add(0.1, Cloud{Point(3, 0, 0)}, 0.1, 9500);  // the first one leaves
  EXPECT_EQ(window.returns(), 19100u);
}

// DBSCAN's counts follow the returns a steradian, by hand: a Mid-360's 0.1 s (19,400 over
// 5.72 sr) keeps them, half of it halves them, a denser sensor keeps them (its near cloud
// is thinned to the voxel cap anyway).
TEST(LidarDensity, CountsScaleWithTheDensityOfTheWindow) {
  EXPECT_NEAR(densityScale(19400, 5.717, 3400.0), 0.998, 0.001);
  EXPECT_NEAR(densityScale(9700, 5.717, 3400.0), 0.499, 0.001);
  EXPECT_DOUBLE_EQ(densityScale(80000, 5.717, 3400.0), 1.0);
  EXPECT_DOUBLE_EQ(densityScale(100, 5.717, 3400.0), 0.25);  // never below min_scale
  EXPECT_DOUBLE_EQ(densityScale(9700, 5.717, 0.0), 1.0);     // off
  const DbscanConfig base{0.3, 10, 5.0};                     // min_points_far 4
  EXPECT_EQ(scaledDbscan(base, 0.998).min_points, 10);
  EXPECT_EQ(scaledDbscan(base, 0.998).min_points_far, 4);
  EXPECT_EQ(scaledDbscan(base, 0.5).min_points, 5);
  EXPECT_EQ(scaledDbscan(base, 0.5).min_points_far, 2);
  EXPECT_EQ(scaledDbscan(base, 0.25).min_points_far, 2);  // at least 2
  EXPECT_EQ(scaledDbscan(base, 1.0).min_points, 10);
}

}  // namespace
}  // namespace lvdot
