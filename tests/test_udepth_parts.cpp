// U-depth detector parts: the map, line grouping and height search against hand-built
// inputs.
#include <gtest/gtest.h>

#include <limits>
#include <opencv2/core.hpp>

#include "lvdot/config.hpp"
#include "lvdot/depth/udepth_map.hpp"
#include "lvdot/depth/udepth_pixels.hpp"
#include "lvdot/depth/udepth_regions.hpp"

using namespace lvdot;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// The D435i-like depth camera of the default rig: 87° × 58°.
PinholeCamera d435() {
  return Config{}.rig.toRig().cameras[0].depth;
}

}  // namespace

TEST(UDepthMap, CountsEachSampledPixelOnceInItsBinAndColumnGroup) {
  UDepthConfig config;  // 120 bins over [0.5, 5): 0.0375 m each
  config.column_bin = 2;
  config.row_stride = 2;  // rows 0, 2, 4 are counted
  cv::Mat depth(6, 5, CV_32FC1, cv::Scalar(0.0f));
  depth.at<float>(0, 0) = 1.0f;   // bin (1.0 − 0.5) / 0.0375 = 13.3 → 13, group 0
  depth.at<float>(2, 1) = 1.0f;   // the same cell
  depth.at<float>(4, 4) = 4.99f;  // bin 119, group 2 (the odd last column)
  depth.at<float>(1, 0) = 1.0f;   // row 1 is skipped
  depth.at<float>(0, 2) = 5.0f;   // at max_depth: out
  depth.at<float>(0, 3) = 0.4f;   // below min_depth: out
  depth.at<float>(2, 2) = kNaN;
  depth.at<float>(2, 3) = kInf;
  depth.at<float>(4, 0) = -1.0f;
  cv::Mat counts, smoothed;
  buildUDepthMap(depth, config, counts, smoothed);
  ASSERT_EQ(counts.rows, 120);
  ASSERT_EQ(counts.cols, 3);
  EXPECT_EQ(counts.at<float>(13, 0), 2.0f);
  EXPECT_EQ(counts.at<float>(119, 2), 1.0f);
  EXPECT_EQ(cv::sum(counts)[0], 3.0);
  EXPECT_EQ(smoothed.size(), counts.size());
  EXPECT_EQ(smoothed.type(), CV_32FC1);
}

TEST(UDepthMap, SmoothingKeepsTheMassOfAnInteriorBlob) {
  UDepthConfig config;
  config.row_stride = 1;
  cv::Mat depth(40, 60, CV_32FC1, cv::Scalar(0.0f));
  depth(cv::Rect(20, 0, 10, 40)).setTo(2.01f);  // bin 40, groups 10–14, 40 rows each
  cv::Mat counts, smoothed;
  buildUDepthMap(depth, config, counts, smoothed);
  EXPECT_EQ(counts.at<float>(40, 12), 80.0f);         // 2 columns × 40 rows
  EXPECT_NEAR(cv::sum(smoothed)[0], 5 * 80.0, 1e-2);  // the kernel is normalised
  // A one-bin line is spread over ±2 bins: its peak is 40 % of the count (σ = 1 bin).
  EXPECT_NEAR(smoothed.at<float>(40, 12), 80.0 * 0.4026, 0.5);
  EXPECT_LT(smoothed.at<float>(43, 12), 1e-6);
}

TEST(UDepthMap, ThresholdsFallAsOneOverDepthAndAreCappedNearby) {
  const UDepthConfig config;  // factor 0.3, h_min 0.5 m, column_bin 2, row_stride 2
  const std::vector<float> t = obstacleThresholds(config, d435());
  ASSERT_EQ(t.size(), 120u);
  // Last bin: centre 4.98125 m → 432.9 · 0.5 / 4.98125 = 43.45 rows → 13.04.
  EXPECT_NEAR(t[119], 0.3 * 432.9 * 0.5 / 4.98125, 1e-3);
  // Bin 40, centre 2.01875 m.
  EXPECT_NEAR(t[40], 0.3 * 432.9 * 0.5 / 2.01875, 1e-3);
  // First bin, centre 0.51875 m: 417 rows exceed half the image, capped at 240 → 72.
  EXPECT_NEAR(t[0], 0.3 * 240.0, 1e-4);
  // A row stride of 4 halves the samples per cell, and so the threshold.
  UDepthConfig sparse = config;
  sparse.row_stride = 4;
  EXPECT_NEAR(obstacleThresholds(sparse, d435())[119], 0.5 * t[119], 1e-4);
}

TEST(UDepthRegions, GroupsOverlappingRunsAndDropsShortOnes) {
  cv::Mat map(10, 60, CV_32FC1, cv::Scalar(0.0f));
  const auto run = [&](int bin, int c0, int c1) {
    for (int c = c0; c <= c1; ++c) map.at<float>(bin, c) = 2.0f;
  };
  run(0, 53, 59);  // 7 columns ending at the last column
  run(2, 5, 14);   // a blob over bins 2–4 whose bin-3 run is shifted right
  run(3, 8, 17);
  run(4, 5, 14);
  run(2, 25, 33);  // same bin, no column overlap: its own region
  run(5, 40, 48);  // a U: two runs joined by the one below them
  run(5, 52, 59);
  run(6, 40, 59);
  run(7, 0, 5);    // 6 columns: not longer than 6, dropped
  run(8, 20, 27);  // a staircase touching at one column
  run(9, 27, 34);
  const std::vector<float> thresholds(10, 1.0f);
  const std::vector<UDepthRegion> r = groupRegions(map, thresholds, 6);
  ASSERT_EQ(r.size(), 5u);
  const auto expect = [&](int i, int c0, int c1, int b0, int b1) {
    EXPECT_EQ(r[i].col0, c0) << i;
    EXPECT_EQ(r[i].col1, c1) << i;
    EXPECT_EQ(r[i].bin0, b0) << i;
    EXPECT_EQ(r[i].bin1, b1) << i;
  };
  expect(0, 53, 59, 0, 0);
  expect(1, 5, 17, 2, 4);
  expect(2, 25, 33, 2, 2);
  expect(3, 40, 59, 5, 6);
  expect(4, 20, 34, 8, 9);
  EXPECT_DOUBLE_EQ(r[2].mass, 9 * 2.0);
  EXPECT_DOUBLE_EQ(r[1].mass, 30 * 2.0);
  // Thresholds above the cells leave nothing; an empty map gives nothing.
  EXPECT_TRUE(groupRegions(map, std::vector<float>(10, 3.0f), 6).empty());
  EXPECT_TRUE(groupRegions(cv::Mat(), thresholds, 6).empty());
}

TEST(UDepthPixels, HeightSearchFollowsTheObstacleNotTheCeilingBesideIt) {
  cv::Mat depth(100, 10, CV_32FC1, cv::Scalar(6.0f));
  depth(cv::Rect(2, 30, 6, 60)).setTo(2.0f);  // the obstacle: columns 2–7, rows 30–89
  depth.at<float>(50, 3) = 0.0f;              // a one-row hole, bridged
  depth(cv::Rect(4, 60, 1, 5)).setTo(0.0f);   // a 5-row hole splits column 4's run
  depth(cv::Rect(8, 0, 1, 20)).setTo(2.0f);   // ceiling at the same depth, above it
  depth(cv::Rect(1, 80, 1, 20)).setTo(2.0f);  // floor beside its foot, down to the edge
  depth(cv::Rect(9, 40, 1, 10)).setTo(2.0f);  // a run of 10 rows: too short
  UDepthConfig config;
  config.search_column_step = 1;  // min_run_rows 15, max_gap_rows 3
  const DepthGate gate{1.9f, 2.1f};
  const auto box = searchHeight(depth, -5, 100, gate, config);  // clipped to the image
  ASSERT_TRUE(box.has_value());
  EXPECT_EQ(box->x1, 1.0);
  EXPECT_EQ(box->x2, 8.0);
  EXPECT_EQ(box->y1, 30.0);
  EXPECT_EQ(box->y2, 100.0);
  EXPECT_FALSE(searchHeight(depth, 0, 9, DepthGate{3.0f, 4.0f}, config).has_value());
  EXPECT_FALSE(searchHeight(depth, 9, 0, gate, config).has_value());
}

TEST(UDepthPixels, RegionCloudKeepsGatedPixelsInTheHeightBand) {
  const PinholeCamera cam{100.0, 100.0, 5.0, 5.0, 10, 10};
  const Pose pose = makePose(0.0, 0.0, 1.0, 0.0) * Pose(bodyToOpticalRotation());
  cv::Mat depth(10, 10, CV_32FC1, cv::Scalar(2.0f));
  depth.at<float>(0, 0) = 9.0f;  // outside the gate
  UDepthConfig config;
  config.ground_height = 0.95;  // rows v: world z = 1 − (v − 5) · 2 / 100
  config.roof_height = 1.05;    // keeps rows 3..7 (z 1.04 … 0.96)
  Cloud cloud;
  double top = 0.0;
  regionCloud(depth, cam, pose, Box2{0, 0, 10, 10}, DepthGate{1.5f, 2.5f}, config, cloud, &top);
  EXPECT_EQ(cloud.size(), 50u);            // 5 rows × 10 columns
  EXPECT_NEAR(top, 1.0 + 5 * 0.02, 1e-5);  // row 0 is above the band but still the top
  // Pixel (u 7, v 3): optical (0.04, −0.04, 2) → world (2, −0.04, 1.04).
  bool found = false;
  for (const Point& p : cloud) found |= (p - Point(2.0f, -0.04f, 1.04f)).norm() < 1e-5f;
  EXPECT_TRUE(found);
}
