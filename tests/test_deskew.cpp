// Deskewing: a sensor yawing at 1 rad/s beside a straight wall sees a bent wall unless each
// point goes to the world with the pose at its own time; the pipeline waits for the poses
// of a scan's last point, falls back to the scan's pose without them, and leaves scans
// without times as they were.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>

#include "lvdot/lidar/deskew.hpp"
#include "lvdot/pipeline/pipeline.hpp"

using namespace lvdot;

namespace {

constexpr double kYawRate = 1.0;  // rad/s
constexpr double kSweep = 0.1;    // s
constexpr double kT0 = 100.0;     // the scan's stamp, the sweep's start

// The body yawing about its origin at (0, 0, 1).
Pose bodyAt(double t) {
  return makePose(0.0, 0.0, 1.0, kYawRate * (t - kT0));
}

// A wall along y = 5 (x in [-4, 4], z in [0.5, 1.4]) swept left to right over kSweep,
// each point measured from the LiDAR pose of its time.
LidarScan wallScan(const Pose& body_from_lidar) {
  LidarScan scan;
  scan.stamp = kT0;
  constexpr int kPoints = 2000;
  for (int i = 0; i < kPoints; ++i) {
    const double f = static_cast<double>(i) / kPoints;
    const double t = kT0 + kSweep * f;
    const Eigen::Vector3d world(-4.0 + 8.0 * f, 5.0, 0.5 + 0.1 * (i % 10));
    const Pose world_from_lidar = bodyAt(t) * body_from_lidar;
    scan.points.push_back((world_from_lidar.inverse() * world).cast<float>());
    scan.times.push_back(t);
  }
  return scan;
}

// Largest distance of the points (x, y) from their total-least-squares line.
double lineDeviation(const Cloud& cloud) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Point& p : cloud) mean += p.head<2>().cast<double>();
  mean /= static_cast<double>(cloud.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const Point& p : cloud) {
    const Eigen::Vector2d d = p.head<2>().cast<double>() - mean;
    cov += d * d.transpose();
  }
  const Eigen::Vector2d normal =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvectors().col(0);
  double worst = 0.0;
  for (const Point& p : cloud)
    worst = std::max(worst, std::abs(normal.dot(p.head<2>().cast<double>() - mean)));
  return worst;
}

Cloud toWorld(const LidarScan& scan, const Pose& world_from_lidar) {
  Cloud out;
  for (const Point& p : scan.points)
    out.push_back((world_from_lidar * p.cast<double>()).cast<float>());
  return out;
}

PoseBuffer yawingPoses(double from, double to) {
  PoseBuffer poses;
  for (double t = from; t <= to + 1e-9; t += 0.01) poses.add(t, bodyAt(t));
  return poses;
}

// The wall through the pipeline (LiDAR mode, odometry at 100 Hz around the sweep); the
// filtered world cloud of the scan.
Cloud pipelineWall(bool deskew, DeskewCounters* counters = nullptr) {
  Config config;
  config.lidar.deskew = deskew;
  Pipeline pipeline(config, Mode::kLidar);
  const Pose body_from_lidar = config.rig.toRig().body_from_lidar;
  for (int k = -5; k <= 0; ++k)
    pipeline.process(OdometryMsg{kT0 + 0.01 * k, bodyAt(kT0 + 0.01 * k)});
  pipeline.process(wallScan(body_from_lidar));
  for (int k = 1; k <= 20; ++k)
    pipeline.process(OdometryMsg{kT0 + 0.01 * k, bodyAt(kT0 + 0.01 * k)});
  pipeline.flush();
  EXPECT_EQ(pipeline.counters().scans_processed, 1);
  if (counters) *counters = pipeline.deskew();
  return pipeline.last().cloud;
}

}  // namespace

TEST(Deskew, YawingPastAWallTheDeskewedWallIsStraight) {
  const PoseBuffer poses = yawingPoses(kT0 - 0.05, kT0 + 0.2);
  const LidarPoseAt pose_at = [&](double t) { return poses.at(t, 0.1); };
  const LidarScan scan = wallScan(Pose::Identity());
  const Pose at_stamp = bodyAt(kT0);
  DeskewCounters counters;
  const LidarScan fixed = deskewScan(scan, at_stamp, pose_at, &counters);
  const double straight = lineDeviation(toWorld(fixed, at_stamp));
  const double bent = lineDeviation(toWorld(scan, at_stamp));
  std::cout << "[ figures  ] wall 5 m away, 1 rad/s, 0.1 s sweep: max deviation from the fitted "
               "line "
            << straight * 100 << " cm deskewed, " << bent * 100 << " cm as measured\n";
  EXPECT_LT(straight, 0.02);
  EXPECT_GT(bent, 0.02);
  EXPECT_EQ(counters.scans, 1);
  EXPECT_EQ(counters.points, 2000);
  EXPECT_EQ(counters.fallback_points, 0);
}

TEST(Deskew, PipelineWaitsForTheLastPointsPoseAndStraightensTheWall) {
  DeskewCounters counters;
  const double straight = lineDeviation(pipelineWall(true, &counters));
  const double bent = lineDeviation(pipelineWall(false));
  std::cout << "[ figures  ] the same wall through the pipeline's filtered cloud: "
            << straight * 100 << " cm deskewed, " << bent * 100 << " cm with lidar.deskew false\n";
  EXPECT_LT(straight, 0.02);
  EXPECT_GT(bent, 0.02);
  EXPECT_EQ(counters.scans, 1);
  EXPECT_EQ(counters.fallback_points, 0);
}

TEST(Deskew, PointsWithoutAPoseKeepTheScansPoseAndAreCounted) {
  PoseBuffer poses = yawingPoses(kT0 - 0.05, kT0 + 0.03);  // poses end mid-sweep
  const LidarPoseAt pose_at = [&](double t) { return poses.at(t, 0.01); };
  LidarScan scan = wallScan(Pose::Identity());
  scan.times[5] = std::numeric_limits<double>::quiet_NaN();
  DeskewCounters counters;
  const LidarScan out = deskewScan(scan, bodyAt(kT0), pose_at, &counters);
  long unchanged = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) unchanged += out.points[i] == scan.points[i];
  EXPECT_GT(counters.fallback_points, 1000);  // the points after kT0 + 0.04
  EXPECT_EQ(unchanged, counters.fallback_points);
  EXPECT_TRUE(out.points[5] == scan.points[5]);
  scan.times.pop_back();  // times that do not match the points: nothing is moved
  DeskewCounters mismatch;
  const LidarScan same = deskewScan(scan, bodyAt(kT0), pose_at, &mismatch);
  EXPECT_EQ(mismatch.fallback_points, 2000);
  EXPECT_TRUE(same.points == scan.points);
}

TEST(Deskew, SameInputSameOutputBitForBit) {
  const PoseBuffer poses = yawingPoses(kT0 - 0.05, kT0 + 0.2);
  const LidarPoseAt pose_at = [&](double t) { return poses.at(t, 0.1); };
  const LidarScan scan = wallScan(Pose::Identity());
  const LidarScan a = deskewScan(scan, bodyAt(kT0), pose_at);
  const LidarScan b = deskewScan(scan, bodyAt(kT0), pose_at);
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(0, std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(Point)));
}

TEST(Deskew, WithoutTimesOrWithDeskewOffTheScanIsUsedAsMeasured) {
  // The same scan with and without times, deskew on and off: the detector sees the same
  // points exactly when it should.
  const Pose body_from_lidar = Config{}.rig.toRig().body_from_lidar;
  LidarScan timed = wallScan(body_from_lidar);
  LidarScan untimed = timed;
  untimed.times.clear();
  const auto cloudOf = [](const LidarScan& scan, bool deskew) {
    Config config;
    config.lidar.deskew = deskew;
    Pipeline pipeline(config, Mode::kLidar);
    for (int k = -5; k <= 20; ++k) {
      if (k == 1) pipeline.process(scan);
      pipeline.process(OdometryMsg{kT0 + 0.01 * k, bodyAt(kT0 + 0.01 * k)});
    }
    pipeline.flush();
    EXPECT_EQ(pipeline.deskew().scans, deskew && !scan.times.empty() ? 1 : 0);
    return pipeline.last().cloud;
  };
  const Cloud reference = cloudOf(untimed, false);
  ASSERT_FALSE(reference.empty());
  EXPECT_TRUE(cloudOf(untimed, true) == reference);
  EXPECT_TRUE(cloudOf(timed, false) == reference);
  EXPECT_FALSE(cloudOf(timed, true) == reference);
}
