#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lvdot/detection/box_clusters.hpp"
#include "lvdot/detection/cluster_split.hpp"
#include "lvdot/detection/whole_box.hpp"
#include "lvdot/lidar/lidar_detector.hpp"
#include "lvdot/lidar/preprocess.hpp"

using namespace lvdot;

namespace {
// The near half of a vertical cylinder seen from the origin, as a LiDAR samples it.
Cloud halfCylinder(const Eigen::Vector2d& axis, double r, double z0, double z1, int rings,
                   int per_ring) {
  Cloud out;
  const Eigen::Vector2d to_sensor = -axis.normalized();
  const double base = std::atan2(to_sensor.y(), to_sensor.x());
  for (int i = 0; i < rings; ++i) {
    const double z = z0 + (z1 - z0) * i / (rings - 1);
    for (int k = 0; k < per_ring; ++k) {
      const double a = base - M_PI / 2 * 0.95 + M_PI * 0.95 * k / (per_ring - 1);
      out.emplace_back(axis.x() + r * std::cos(a), axis.y() + r * std::sin(a), z);
    }
  }
  return out;
}
}  // namespace

TEST(Lidar, RangeFilterDropsNonFiniteAndCounts) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const Cloud in{{1, 0, 0}, {nan, 0, 0}, {0.1f, 0, 0}, {30, 0, 0}, {0, inf, 0}, {0, 5, 0}};
  std::size_t bad = 0;
  const Cloud out = rangeFilter(in, 0.3, 15, &bad);
  EXPECT_EQ(out.size(), 2u);
  EXPECT_EQ(bad, 2u);
}

TEST(Lidar, HeightBandAndTransform) {
  const Cloud in{{0, 0, -0.9f}, {0, 0, 0.0f}, {0, 0, 1.5f}};
  const Cloud world = transformCloud(in, makePose(1, 2, 1.0, M_PI / 2));
  ASSERT_EQ(world.size(), 3u);
  EXPECT_TRUE(world[1].isApprox(Eigen::Vector3f(1, 2, 1)));
  EXPECT_EQ(heightBand(world, 0.2, 2.0).size(), 1u);  // z 0.1 and 2.5 are dropped
}

TEST(Lidar, ThinningKeepsNearPointsMoreOftenAndIsSeeded) {
  Cloud near, far;
  for (int i = 0; i < 5000; ++i) {
    near.emplace_back(1, 0, 0);
    far.emplace_back(12, 0, 0);
  }
  Rng a(1), b(1);
  const double keep_near = double(thinByDistance(near, {0, 0, 0}, 6, a).size()) / 5000;
  const double keep_far = double(thinByDistance(far, {0, 0, 0}, 6, a).size()) / 5000;
  EXPECT_NEAR(keep_near, std::exp(-1.0 / 36), 0.02);
  EXPECT_NEAR(keep_far, std::exp(-12.0 / 36), 0.02);
  Rng c(1);
  EXPECT_EQ(thinByDistance(near, {0, 0, 0}, 6, b).size(),
            thinByDistance(near, {0, 0, 0}, 6, c).size());
}

TEST(Lidar, ThinningKeepsExactlyThePointsWhoseDrawIsBelowExp) {
  // The filter compares most draws with bounds on exp, not exp itself: the same points as
  // u < exp(-d / sigma²) must be kept, near (y <= 1, the bounds) and far (y > 1, exp).
  Rng place(4);
  Cloud points;
  for (int i = 0; i < 20000; ++i)
    points.emplace_back(static_cast<float>(place.uniform(-30, 30)),
                        static_cast<float>(place.uniform(-30, 30)),
                        static_cast<float>(place.uniform(0, 2)));
  for (const double sigma : {6.0, 3.0}) {
    Rng draws(8), reference_draws(8);
    const double inv_sigma_sq = 1.0 / (sigma * sigma);
    Cloud expected;
    for (const Point& p : points)
      if (reference_draws.uniform() < std::exp(-static_cast<double>(p.norm()) * inv_sigma_sq))
        expected.push_back(p);
    EXPECT_EQ(thinByDistance(points, {0, 0, 0}, sigma, draws), expected) << "sigma " << sigma;
  }
}

TEST(Lidar, WholeBoxOfAHalfSeenPersonReachesFloorAndFullDepth) {
  // A 0.5 m wide, 1.7 m tall person 4 m ahead; the LiDAR saw 0.8–1.65 m of the near half.
  const Cloud pts = halfCylinder({4, 0}, 0.25, 0.8, 1.65, 10, 12);
  const Box3 visible = boundingBox(pts);
  EXPECT_LT(visible.size.x(), 0.3);  // the visible half is shallow
  const Box3 truth{{4, 0, 0.85}, {0.5, 0.5, 1.7}};
  const Box3 whole = estimateWholeBox(pts, {0, 0, 1.1}, WholeBoxConfig{});
  EXPECT_NEAR(whole.center.x(), 4.0, 0.04);
  EXPECT_NEAR(whole.center.y(), 0.0, 0.02);
  EXPECT_DOUBLE_EQ(whole.min().z(), 0.0);
  EXPECT_GT(iou(whole, truth), 0.75);
  EXPECT_LT(iou(visible, truth), 0.3);
}

TEST(Lidar, WholeBoxDisabledGivesVisibleBox) {
  const Cloud pts = halfCylinder({3, 1}, 0.25, 0.8, 1.6, 5, 8);
  WholeBoxConfig cfg;
  cfg.enabled = false;
  const Box3 b = estimateWholeBox(pts, {0, 0, 1}, cfg);
  EXPECT_TRUE(b.center.isApprox(boundingBox(pts).center));
}

TEST(Lidar, DetectorFindsAPersonAndRejectsAWall) {
  LidarScan scan;
  scan.stamp = 100.0;
  Cloud person = halfCylinder({4, 0}, 0.25, -0.3, 0.6, 12, 14);  // LiDAR frame, sensor at 1.1 m
  scan.points = person;
  for (int i = 0; i < 400; ++i)  // a wall 6 m long at x = -3
    for (int k = 0; k < 4; ++k) scan.points.emplace_back(-3, -3 + 0.015f * i, -0.5f + 0.4f * k);
  scan.points.emplace_back(std::numeric_limits<float>::quiet_NaN(), 0, 0);
  const LidarDetector det(LidarDetectorConfig{}, WholeBoxConfig{});
  const LidarDetections out = det.detect(scan, makePose(0, 0, 1.1, 0));
  EXPECT_EQ(out.non_finite, 1u);
  ASSERT_EQ(out.detections.size(), 1u);
  EXPECT_NEAR(out.detections[0].box.center.x(), 4.0, 0.08);
  EXPECT_EQ(out.detections[0].sources, kFromLidar);
  EXPECT_FALSE(out.detections[0].points.empty());
}

TEST(Lidar, EmptyScanGivesNoBoxes) {
  const LidarDetector det(LidarDetectorConfig{}, WholeBoxConfig{});
  EXPECT_TRUE(det.detect(LidarScan{}, Pose::Identity()).detections.empty());
}

TEST(Lidar, DbscanMinPointsFallWithRangeWhenAsked) {
  // Six points 0.2 m apart, 12 m away: too few for min_points 10, enough for the
  // range-scaled threshold (10 · (5/12)² ≈ 1.7, floored at 4).
  Cloud far;
  for (int i = 0; i < 6; ++i) far.emplace_back(12.0f, 0.2f * i, 1.0f);
  DbscanConfig fixed{0.45, 10};
  EXPECT_TRUE(clustersFromLabels(far, dbscan(far, fixed)).empty());
  DbscanConfig scaled{0.45, 10, 5.0, 4};
  EXPECT_EQ(clustersFromLabels(far, dbscan(far, scaled)).size(), 1u);
  // Near the origin the full min_points still applies.
  Cloud near;
  for (int i = 0; i < 6; ++i) near.emplace_back(2.0f, 0.2f * i, 1.0f);
  EXPECT_TRUE(clustersFromLabels(near, dbscan(near, scaled)).empty());
}

TEST(Lidar, PersonTouchingACartIsSplitByHeight) {
  // A person (axis (4, 0), r 0.25, seen 0.3–1.7 m) with a 0.9 m tall cart touching them on
  // the sensor's left; one DBSCAN cluster, two objects.
  Cloud cluster = halfCylinder({4, 0}, 0.25, 0.3, 1.7, 15, 12);
  for (int i = 0; i < 12; ++i)
    for (int k = 0; k < 8; ++k)  // the cart's near face x = 3.9, y in [0.3, 1.2]
      cluster.emplace_back(3.9f, 0.3f + 0.075f * i, 0.25f + 0.08f * k);
  const auto parts = splitTallFromLow(cluster, {0, 0, 1.1}, ClusterSplitConfig{}, WholeBoxConfig{});
  ASSERT_EQ(parts.size(), 2u);
  const Box3 person = estimateWholeBox(parts[0], {0, 0, 1.1}, WholeBoxConfig{});
  EXPECT_GT(iou(person, Box3{{4, 0, 0.85}, {0.5, 0.5, 1.7}}), 0.6);
  EXPECT_GT(boundingBox(parts[1]).min().y(), 0.29);  // the cart part holds no person point
  // A lone low object, or a lone person, stays whole.
  EXPECT_EQ(splitTallFromLow(parts[1], {0, 0, 1.1}, {}, {}).size(), 1u);
  EXPECT_EQ(splitTallFromLow(parts[0], {0, 0, 1.1}, {}, {}).size(), 1u);
}

// Beam edge -7° from a sensor at z = 1.1: at 3 m it lies at 1.1 - 3 tan 7° = 0.732 m, at 8 m
// at 0.118 m (below the 0.2 m floor band: a cut there is the floor's, the object is flat).
TEST(Lidar, FlatClusterOnTheBeamEdgeIsCutNotFlat) {
  ClusterLimits limits;
  limits.cut_elevation_deg = -7.0;  // margin 0.1, ground 0.2
  const Eigen::Vector3d sensor(0, 0, 1.1);
  // A cart's top seen from 3 m: returns from 0.75 (on the edge) to 0.9.
  EXPECT_TRUE(cutByBeams(Box3::fromMinMax({3.0, -0.3, 0.75}, {3.6, 0.3, 0.9}), sensor, limits));
  // A slab floating 0.2 m above the edge (a tabletop seen whole): its bottom was seen.
  EXPECT_FALSE(cutByBeams(Box3::fromMinMax({3.0, -0.3, 0.95}, {3.6, 0.3, 1.0}), sensor, limits));
  // Far away the edge is under the floor band.
  EXPECT_FALSE(cutByBeams(Box3::fromMinMax({8.0, -0.3, 0.2}, {8.6, 0.3, 0.4}), sensor, limits));
  limits.cut_elevation_deg = std::numeric_limits<double>::quiet_NaN();  // disabled
  EXPECT_FALSE(cutByBeams(Box3::fromMinMax({3.0, -0.3, 0.75}, {3.6, 0.3, 0.9}), sensor, limits));

  // The detector keeps such a cluster (0.15 m tall, under min_object_height) as a box from
  // the floor, and drops it with the exception disabled.
  Cloud top;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k)
        top.push_back(Point(3.0f + 0.05f * j, -0.3f + 0.05f * i, 0.75f + 0.07f * k));
  ClusterLimits on = limits;
  on.cut_elevation_deg = -7.0;
  const auto kept = boxClusters({top}, sensor, on, WholeBoxConfig{}, kFromLidar);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_NEAR(kept[0].box.min().z(), 0.0, 1e-6);
  EXPECT_NEAR(kept[0].box.max().z(), 0.89, 1e-6);
  EXPECT_TRUE(boxClusters({top}, sensor, limits, WholeBoxConfig{}, kFromLidar).empty());
}
