// The floor fit on synthetic scans of a box room, and the beam-edge geometry of a pitched
// sensor (the coverage test and the cut-by-beams test use it).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lvdot/core/beam_edge.hpp"
#include "lvdot/core/floor.hpp"
#include "lvdot/core/rng.hpp"
#include "lvdot/detection/box_clusters.hpp"
#include "lvdot/fusion/lidar_coverage.hpp"

using namespace lvdot;

namespace {

constexpr double kDeg = M_PI / 180.0;

// A room with walls at x = ±5, y = ±4 and a floor z = floor_z + slope · x, scanned by a
// Mid-360-like sensor (-7° to 52°, one ray per 1° × 0.5°) at `origin` turned by
// `world_from_sensor`; world points of the first surface each ray hits.
Cloud scanRoom(const Eigen::Vector3d& origin, const Eigen::Matrix3d& world_from_sensor,
               double floor_z, double slope = 0.0) {
  Cloud out;
  for (double az = 0.0; az < 360.0; az += 1.0) {
    for (double el = -7.0; el <= 52.0; el += 0.5) {
      const Eigen::Vector3d s(std::cos(el * kDeg) * std::cos(az * kDeg),
                              std::cos(el * kDeg) * std::sin(az * kDeg), std::sin(el * kDeg));
      const Eigen::Vector3d d = world_from_sensor * s;
      double t = std::numeric_limits<double>::infinity();
      for (const double wall : {5.0, -5.0})
        if (d.x() * wall > 0) t = std::min(t, (wall - origin.x()) / d.x());
      for (const double wall : {4.0, -4.0})
        if (d.y() * wall > 0) t = std::min(t, (wall - origin.y()) / d.y());
      // Floor: origin.z + t d.z = floor_z + slope (origin.x + t d.x).
      const double denom = d.z() - slope * d.x();
      if (denom < 0) {
        const double tf = (floor_z + slope * origin.x() - origin.z()) / denom;
        if (tf > 0) t = std::min(t, tf);
      }
      if (std::isfinite(t)) out.push_back((origin + t * d).cast<float>());
    }
  }
  return out;
}

Eigen::Matrix3d pitched(double deg) {
  return Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

}  // namespace

TEST(Floor, FlatFloorHalfAMetreBelowTheWorldOrigin) {
  // An odometry world whose origin is at the sensor (FAST-LIO's camera_init): the sensor
  // sees the floor from 4 m on (0.5 m / tan 7°).
  const Eigen::Vector3d origin(0.3, -0.2, 0.0);
  const FloorFit fit = fitFloor(scanRoom(origin, pitched(0), -0.5), origin, FloorConfig{});
  ASSERT_TRUE(fit.found);
  EXPECT_NEAR(fit.height, -0.5, 0.01);
  EXPECT_LT(fit.slope_deg, 0.5);
  EXPECT_GE(fit.inliers, FloorConfig{}.min_cells);
}

TEST(Floor, SlopedFloorGivesTheHeightBelowTheSensor) {
  const Eigen::Vector3d origin(1.0, 0.5, 0.0);
  const double slope = std::tan(4.0 * kDeg);
  const FloorFit fit = fitFloor(scanRoom(origin, pitched(10), -0.6, slope), origin, FloorConfig{});
  ASSERT_TRUE(fit.found);
  EXPECT_NEAR(fit.height, -0.6 + slope * origin.x(), 0.02);
  EXPECT_NEAR(fit.slope_deg, 4.0, 0.5);
}

TEST(Floor, NoFloorInViewIsNoFitAndTheLastHeightIsKept) {
  // 1.1 m up, level: the floor is beyond 9 m, outside this room. The walls' lowest
  // returns lie on the beam edge at every distance (not flat): no fit.
  const Eigen::Vector3d origin(0.0, 0.0, 1.1);
  const FloorFit none = fitFloor(scanRoom(origin, pitched(0), 0.0), origin, FloorConfig{});
  EXPECT_FALSE(none.found);
  FloorEstimator floor(FloorConfig{}, -0.25);
  EXPECT_DOUBLE_EQ(floor.update(10.0, none), -0.25);  // before any fit: rig.floor_z
  FloorFit seen;
  seen.found = true;
  seen.height = 0.02;
  EXPECT_DOUBLE_EQ(floor.update(10.1, seen), 0.02);  // the first fit as it is
  EXPECT_DOUBLE_EQ(floor.update(10.2, none), 0.02);  // then the last height
  EXPECT_EQ(floor.fits(), 1);
  EXPECT_EQ(floor.misses(), 2);
  // Nothing at all in view, or nothing finite: no fit either.
  EXPECT_FALSE(fitFloor({}, origin, FloorConfig{}).found);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(fitFloor(Cloud(100, Point(nan, nan, nan)), origin, FloorConfig{}).found);
}

TEST(Floor, StraysBelowTheFloorDoNotPullItDown) {
  const Eigen::Vector3d origin(0.0, 0.0, 0.0);
  Cloud scan = scanRoom(origin, pitched(15), -0.5);
  Rng rng(7);
  const std::size_t n = scan.size();
  for (std::size_t i = 0; i < n / 20; ++i) {  // 5 % multipath returns up to 1 m below
    const Point& p = scan[static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(n) - 1))];
    scan.emplace_back(p.x(), p.y(), static_cast<float>(-0.5 - rng.uniform(0.05, 1.0)));
  }
  const FloorFit fit = fitFloor(scan, origin, FloorConfig{});
  ASSERT_TRUE(fit.found);
  EXPECT_NEAR(fit.height, -0.5, 0.02);
}

TEST(Floor, ATableTopIsNotTheFloor) {
  const Eigen::Vector3d origin(0.0, 0.0, 0.0);
  Cloud scan = scanRoom(origin, pitched(15), -0.5);
  for (double x = 1.0; x < 3.0; x += 0.05)  // a dense 2 × 2 m flat top, 0.7 m up
    for (double y = -1.0; y < 1.0; y += 0.05) scan.emplace_back(x, y, 0.2f);
  const FloorFit fit = fitFloor(scan, origin, FloorConfig{});
  ASSERT_TRUE(fit.found);
  EXPECT_NEAR(fit.height, -0.5, 0.02);
}

TEST(Floor, SmoothingIsInSeconds) {
  FloorConfig c;
  c.smoothing_s = 2.0;
  FloorFit fit;
  fit.found = true;
  const auto run = [&](double dt) {
    FloorEstimator floor(c, 0.0);
    fit.height = 0.0;
    floor.update(0.0, fit);
    fit.height = 0.1;
    for (double t = dt; t < 1.0 + 1e-9; t += dt) floor.update(t, fit);
    return floor.height();
  };
  // One second of fits at 10 Hz or at 20 Hz: the same weight, 1 - exp(-1 / 2).
  EXPECT_NEAR(run(0.1), 0.1 * (1.0 - std::exp(-0.5)), 1e-9);
  EXPECT_NEAR(run(0.05), 0.1 * (1.0 - std::exp(-0.5)), 1e-9);
}

TEST(Floor, Modes) {
  EXPECT_TRUE(validFloorMode("auto"));
  EXPECT_TRUE(validFloorMode("fixed"));
  EXPECT_FALSE(validFloorMode("Auto"));
}

TEST(BeamEdge, LevelSensorIsRangeTimesTangent) {
  const Eigen::Vector3d o(1.0, 2.0, 1.1);
  const double z = beamEdgeHeight(o, Eigen::Matrix3d::Identity(), {4.0, 6.0}, -7.0);
  EXPECT_NEAR(z, 1.1 + 5.0 * std::tan(-7.0 * kDeg), 1e-12);
  EXPECT_DOUBLE_EQ(beamEdgeHeight(o, Eigen::Matrix3d::Identity(), {1.0, 2.0}, -7.0), 1.1);
}

TEST(BeamEdge, PitchedSensorsEdgeIsLowerAheadAndHigherBehind) {
  const Eigen::Vector3d o(0.0, 0.0, 1.0);
  const Eigen::Matrix3d r = pitched(15);  // forward beams down
  EXPECT_NEAR(beamEdgeHeight(o, r, {3.0, 0.0}, -7.0), 1.0 + 3.0 * std::tan(-22.0 * kDeg), 1e-9);
  EXPECT_NEAR(beamEdgeHeight(o, r, {-3.0, 0.0}, -7.0), 1.0 + 3.0 * std::tan(8.0 * kDeg), 1e-9);
  // Sideways the pitch barely moves the edge (it tilts the band, not lowers it).
  EXPECT_NEAR(beamEdgeHeight(o, r, {0.0, 3.0}, -7.0), 1.0 + 3.0 * std::tan(-7.0 * kDeg), 0.02);
  EXPECT_NEAR(beamEdgeHeight(o, r, {3.0, 0.0}, 52.0), 1.0 + 3.0 * std::tan(37.0 * kDeg), 1e-9);
}

TEST(BeamEdge, CoverageOfAPitchedLidarFollowsItsBeams) {
  // A 0.9 m cart whose near face is 1.75 m behind a LiDAR 1.1 m up. Level, the -7° edge
  // is at 0.885 m there: 1.5 cm of it in view, not covered. Pitched 15° forward-up the
  // rear edge is -22° (0.39 m): covered. Pitched 15° forward-down it is +8°: not.
  LidarCoverage c;
  c.origin = Eigen::Vector3d(0, 0, 1.1);
  const Box3 behind{{-2.0, 0, 0.45}, Eigen::Vector3d(0.5, 0.5, 0.9)};
  const Box3 ahead{{2.0, 0, 0.45}, Eigen::Vector3d(0.5, 0.5, 0.9)};
  EXPECT_FALSE(c.covers(behind));
  EXPECT_FALSE(c.covers(ahead));
  c.world_from_lidar = pitched(-15);
  EXPECT_TRUE(c.covers(behind));
  EXPECT_FALSE(c.covers(ahead));
  c.world_from_lidar = pitched(15);
  EXPECT_FALSE(c.covers(behind));
  EXPECT_TRUE(c.covers(ahead));
}

TEST(BeamEdge, CutByBeamsIsJudgedInTheSensorFrame) {
  // A flat cluster 0.75-0.85 m up, its near face 1.75 m ahead of a LiDAR 1.1 m up. Level,
  // the -7° edge is at 0.885 m there: the bottom lies on it (cut by the field of view).
  // Pitched 10° forward-down the edge ahead is -17° (0.565 m): the beams pass below it,
  // so it is seen whole (flat clutter). Pitched 10° up (+3°, 1.19 m): cut again.
  ClusterLimits limits;
  limits.cut_elevation_deg = -7.0;
  const Eigen::Vector3d at(0, 0, 1.1);
  const Box3 top{{2.0, 0.0, 0.8}, Eigen::Vector3d(0.5, 0.5, 0.1)};
  EXPECT_TRUE(cutByBeams(top, at, limits));
  limits.world_from_sensor = pitched(10);
  EXPECT_FALSE(cutByBeams(top, at, limits));
  limits.world_from_sensor = pitched(-10);
  EXPECT_TRUE(cutByBeams(top, at, limits));
}

TEST(BeamEdge, ACutClusterReachesTheFloorHoweverHighTheEdge) {
  // A head and shoulders 2.85-3.15 m behind a LiDAR 1.1 m up, 1.55-1.75 m high: pitched 15°
  // forward-down the rear edge is +8° (1.5 m there), so the beams cut the person: the
  // whole box goes to the floor. Level, the edge is at 0.75 m: a flat thing seen whole.
  Cloud head;
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k)
      head.emplace_back(-2.85f - 0.06f * static_cast<float>(i),
                        -0.15f + 0.06f * static_cast<float>(k),
                        1.55f + 0.04f * static_cast<float>((i + k) % 6));
  ClusterLimits limits;
  limits.cut_elevation_deg = -7.0;
  const Eigen::Vector3d at(0, 0, 1.1);
  EXPECT_TRUE(boxClusters({head}, at, limits, WholeBoxConfig{}, 0).empty());
  limits.world_from_sensor = pitched(15);
  const std::vector<Detection> cut = boxClusters({head}, at, limits, WholeBoxConfig{}, 0);
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_NEAR(cut[0].box.min().z(), 0.0, 1e-9);
  EXPECT_NEAR(cut[0].box.max().z(), 1.75, 1e-3);
}
