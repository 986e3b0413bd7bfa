// ScanWindow: which earlier scans a LiDAR scan is clustered with.
#include <gtest/gtest.h>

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
