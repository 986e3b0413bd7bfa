// Simulated sensors against hand-computed geometry: LiDAR band, count, noise and pattern;
// depth values, columns, noise, holes and range; the 2D person detector.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "lvdot/sim/depth_noise.hpp"
#include "lvdot/sim/simulator.hpp"
#include "sim_fixtures.hpp"

using namespace lvdot;
using namespace lvdot::sim;
using namespace lvdot::sim::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// No random misses or false positives: deterministic expectations. The oracle sensors
// (exact extrinsics, the whole-box detector) that the geometry below is written for.
SimOptions quiet() {
  SimOptions o = SimOptions::oracle();
  o.duration = 1.0;
  o.color.miss_rate = 0.0;
  o.color.false_positive_rate = 0.0;
  return o;
}

double elevation(const Point& p) {
  return std::atan2(p.z(), std::hypot(p.x(), p.y()));
}

}  // namespace

TEST(SimLidar, PointsStayInTheElevationBandAndNumberAbout20000) {
  Simulator sim("office", 3);
  for (int k = 0; k < 3; ++k) {
    const LidarScan scan = sim.lidarScan(k).scan;
    // 20,000 rays, 3 % dropouts, an enclosed room: about 19,400 returns.
    EXPECT_GT(scan.points.size(), 19200u);
    EXPECT_LT(scan.points.size(), 19600u);
    double lo = 1e9, hi = -1e9;
    for (const Point& p : scan.points) {
      const double r = p.norm();
      ASSERT_GE(r, 0.1);
      ASSERT_LE(r, 40.0);
      lo = std::min(lo, elevation(p));
      hi = std::max(hi, elevation(p));
    }
    EXPECT_GE(lo, -7.0 * kDeg - 1e-5);
    EXPECT_LE(hi, 52.0 * kDeg + 1e-5);
    EXPECT_LT(lo, -6.5 * kDeg);  // the band is filled to its edges
    EXPECT_GT(hi, 51.5 * kDeg);
  }
}

// Range residuals against exact ray casts: zero mean, sigma 0.02 m; dropouts about 3 %.
TEST(SimLidar, RangeNoiseAndDropoutsMatchTheOptions) {
  World w = bareWorld(5.0);
  w.people.push_back(standing(1, 2.0, 1.0));
  Simulator sim(w, defaultRig(), quiet());
  const Pose pose = w.robotPose(0.0) * sim.rig().body_from_lidar;
  const Scene scene = w.sceneAt(0.0);
  const LidarScan scan = sim.lidarScan(0).scan;
  double sum = 0, sum2 = 0;
  for (const Point& p : scan.points) {
    const Eigen::Vector3d dir = p.cast<double>().normalized();
    const Hit hit = scene.cast(pose.translation(), pose.rotation() * dir);
    const double e = p.cast<double>().norm() - hit.t;
    sum += e;
    sum2 += e * e;
  }
  const double n = scan.points.size();
  EXPECT_NEAR(sum / n, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.001);
  EXPECT_NEAR(1.0 - n / 20000.0, 0.03, 0.005);
  // The person at 2.24 m is about 0.22 × 0.75 rad of view: hundreds of returns.
  EXPECT_GT(sim.lidarScan(0).points_per_actor[0], 200);
}

// Non-repetitive: five scans cover far more distinct 0.5° cells than one; a repeating
// pattern would cover the same cells again.
TEST(SimLidar, PatternDoesNotRepeatAcrossScans) {
  const LidarOptions o;
  const auto cell = [](const Eigen::Vector3d& d) {
    const int az = static_cast<int>(std::floor((std::atan2(d.y(), d.x()) + M_PI) / (0.5 * kDeg)));
    const int el = static_cast<int>(std::floor((std::asin(d.z()) + 7.0 * kDeg) / (0.5 * kDeg)));
    return az * 1000 + el;
  };
  std::set<int> one, five;
  for (std::int64_t i = 0; i < 5 * 20000; ++i) {
    const int c = cell(lidarDirection(i, o));
    if (i < 20000) one.insert(c);
    five.insert(c);
  }
  EXPECT_GT(one.size(), 15000u);  // low discrepancy: few rays share a cell
  EXPECT_GT(five.size(), 2.5 * one.size());
  EXPECT_NE(lidarDirection(0, o), lidarDirection(20000, o));
}

// The rays stay inside the configured band (rig.lidar_fov, given as LidarOptions::fov).
TEST(SimLidar, RaysFillTheFieldOfViewGiven) {
  LidarOptions o;
  o.fov = {-15.0, 15.0};
  double lo = 90.0, hi = -90.0;
  for (std::int64_t i = 0; i < 20000; ++i) {
    const double el = std::asin(lidarDirection(i, o).z()) / kDeg;
    lo = std::min(lo, el);
    hi = std::max(hi, el);
  }
  EXPECT_GE(lo, -15.0 - 1e-9);
  EXPECT_LE(hi, 15.0 + 1e-9);
  EXPECT_LT(lo, -14.5);  // and reach its edges
  EXPECT_GT(hi, 14.5);
}

// Body at (0, 0, 1), LiDAR 0.1 m above it: in the LiDAR frame the walls sit at x = ±5,
// y = ±4 and the ceiling at z = 2.8 − 1.1; the floor lies beyond the −7° edge's reach
// (1.1 m / tan 7° = 9 m), so it is never hit in this room.
TEST(SimLidar, EveryReturnLiesOnARoomSurfaceInTheLidarFrame) {
  World w = bareWorld(5.0);
  Simulator sim(w, defaultRig(), quiet());
  int ceiling = 0;
  const LidarScan scan = sim.lidarScan(0).scan;
  for (const Point& p : scan.points) {
    const double d = std::min(
        {std::abs(std::abs(p.x()) - 5.0), std::abs(std::abs(p.y()) - 4.0), std::abs(p.z() - 1.7)});
    ASSERT_LT(d, 0.1) << p.transpose();
    EXPECT_GT(p.z(), -1.0);
    ceiling += std::abs(p.z() - 1.7) < 0.1;
  }
  EXPECT_GT(ceiling, 1000);
}

// A person 3 m ahead (front surface 2.65 m from the camera at x = 0.1) fills columns
// 320 ± fx·tan(asin(0.25 / 2.9)) = 320 ± 29.2 at that depth.
TEST(SimDepth, PersonInFrontShowsAtItsDistanceAndColumns) {
  World w = bareWorld(8.0);
  w.people.push_back(standing(1, 3.0, 0.0));
  Simulator sim(w, defaultRig(), quiet());
  const DepthFrame f = sim.depthFrame(0).frame;
  ASSERT_EQ(f.depth.type(), CV_32FC1);
  ASSERT_EQ(f.depth.cols, 640);
  ASSERT_EQ(f.depth.rows, 480);
  const double sigma = 0.002 * 2.65 * 2.65;
  int holes = 0, on_person = 0;
  for (int v = 200; v <= 280; ++v) {
    for (int u = 293; u <= 347; ++u) {
      const float z = f.depth.at<float>(v, u);
      if (z == 0.0f) {
        ++holes;
        continue;
      }
      // Cylinder depth at column u: front surface, curving back towards the silhouette.
      const double a = (u - 320.0) / 337.2;  // lateral slope y/x in the body frame
      const double b = 1.0 + a * a, c = 2.9 * 2.9 - 0.25 * 0.25;
      const double x = (2.9 - std::sqrt(2.9 * 2.9 - b * c)) / b;  // ray: (x, −a·x), centre 2.9
      ASSERT_NEAR(z, x, 5 * sigma) << "u=" << u << " v=" << v;
      ++on_person;
    }
  }
  EXPECT_LT(holes, 0.05 * (holes + on_person));
  for (int v = 200; v <= 280; ++v) {
    for (const int u : {280, 286, 354, 360}) {  // beside the person: the far wall at 7.9 m
      const float z = f.depth.at<float>(v, u);
      EXPECT_TRUE(z == 0.0f || std::abs(z - 7.9) < 5 * 0.002 * 7.9 * 7.9)
          << u << "," << v << " " << z;
    }
  }
  // Pixels counted for the person: about 58 columns × the rows of 1.8 m at 2.65 m.
  const int pixels = sim.depthFrame(0).pixels_per_actor[0];
  EXPECT_GT(pixels, 150);
  EXPECT_LT(pixels, 58 * 480);
}

// A frontal wall at z = 4 m: sigma = 0.002·16 = 0.032 m, about 2 % holes.
TEST(SimDepth, NoiseGrowsWithDepthSquaredAndHolesAreRare) {
  World w = bareWorld(4.1);
  Simulator sim(w, defaultRig(), quiet());
  const DepthFrame f = sim.depthFrame(0).frame;
  double sum = 0, sum2 = 0;
  int n = 0, holes = 0;
  for (int v = 180; v < 300; ++v) {
    for (int u = 200; u < 440; ++u) {
      const float z = f.depth.at<float>(v, u);
      if (z == 0.0f) {
        ++holes;
        continue;
      }
      sum += z - 4.0;
      sum2 += (z - 4.0) * (z - 4.0);
      ++n;
    }
  }
  EXPECT_NEAR(sum / n, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.032, 0.0015);
  EXPECT_NEAR(double(holes) / (holes + n), 0.02, 0.004);
}

TEST(SimDepth, NothingBeyondTenMetres) {
  World w = bareWorld(12.1);  // wall 12 m ahead of the camera
  Simulator sim(w, defaultRig(), quiet());
  const DepthFrame f = sim.depthFrame(0).frame;
  for (int v = 220; v < 260; ++v) {
    for (int u = 300; u < 340; ++u) EXPECT_EQ(f.depth.at<float>(v, u), 0.0f);
  }
  // The floor near the bottom edge is close and valid.
  int valid = 0;
  for (int u = 0; u < 640; ++u) valid += f.depth.at<float>(479, u) > 0.0f;
  EXPECT_GT(valid, 600);
}

TEST(SimDepth, DepthJumpsLeaveHolesOnTheirFarSide) {
  World w = bareWorld(8.0);
  w.people.push_back(standing(1, 3.0, 0.0));
  Simulator sim(w, defaultRig(), quiet());
  const DepthFrame f = sim.depthFrame(0).frame;
  int edge_holes = 0, edge = 0;
  for (int v = 150; v < 330; ++v) {
    // The first background column beside each silhouette edge (320 ± 29.2 → 290, 350).
    for (const int u : {290, 350}) {
      ++edge;
      edge_holes += f.depth.at<float>(v, u) == 0.0f;
    }
  }
  EXPECT_GT(edge_holes, 0.35 * edge);  // 50 % edge holes plus 2 % random ones
  EXPECT_LT(edge_holes, 0.70 * edge);
}

TEST(SimDepth, QuantileTableIsAStandardNormal) {
  const auto& t = DepthNoise::table();
  double sum = 0, sum2 = 0;
  for (const double x : t) {
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / t.size(), 0.0, 1e-12);
  EXPECT_NEAR(sum2 / t.size(), 1.0, 1e-12);
  EXPECT_NEAR(normalQuantile(0.975), 1.959964, 1e-6);
  EXPECT_NEAR(normalQuantile(0.001), -3.090232, 1e-6);
}

TEST(SimDetector, VisiblePersonGetsAJitteredWholeBox) {
  World w = bareWorld(8.0);
  w.people.push_back(standing(1, 3.0, 0.3));
  Simulator sim(w, defaultRig(), quiet());
  const Pose cam = w.robotPose(0.0) * sim.rig().cameras[0].body_from_color;
  const Box2 expected =
      *sim.rig().cameras[0].color.projectBox(w.actorsAt(0.0)[0].box, cam.inverse());
  EXPECT_DOUBLE_EQ(visibleFraction(w.sceneAt(0.0), 0, w.actorsAt(0.0)[0].cylinder, cam,
                                   sim.rig().cameras[0].color),
                   1.0);
  for (int k = 0; k < 10; ++k) {
    const Detections2D d = sim.detections(k);
    ASSERT_EQ(d.boxes.size(), 1u);
    const Detection2D& b = d.boxes[0];
    EXPECT_EQ(b.label, "person");
    EXPECT_GE(b.score, 0.5);
    EXPECT_LE(b.score, 0.99);
    const double tol_x = 0.15 * expected.width(), tol_y = 0.15 * expected.height();
    EXPECT_NEAR(b.box.x1, expected.x1, tol_x);
    EXPECT_NEAR(b.box.x2, expected.x2, tol_x);
    EXPECT_NEAR(b.box.y1, expected.y1, tol_y);
    EXPECT_NEAR(b.box.y2, expected.y2, tol_y);
    EXPECT_NEAR(d.stamp, sim.stampOf(Simulator::kColor, k), 1e-9);
  }
}

TEST(SimDetector, OccludedPersonIsMissed) {
  World w = bareWorld(8.0);
  w.cylinders.push_back({"pillar", Cylinder{Eigen::Vector2d(2.5, 0.0), 0.4, 0.0, 2.8}});
  w.people.push_back(standing(1, 4.0, 0.0));
  Simulator sim(w, defaultRig(), quiet());
  const Pose cam = w.robotPose(0.0) * sim.rig().cameras[0].body_from_color;
  EXPECT_EQ(visibleFraction(w.sceneAt(0.0), 0, w.actorsAt(0.0)[0].cylinder, cam,
                            sim.rig().cameras[0].color),
            0.0);
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(sim.detections(k).boxes.empty());
  // Behind the camera is not in view either.
  World back = bareWorld(8.0);
  back.people.push_back(standing(1, -3.0, 0.0));
  Simulator sim_back(back, defaultRig(), quiet());
  EXPECT_TRUE(sim_back.detections(0).boxes.empty());
}

TEST(SimDetector, MissAndFalsePositiveRatesMatchTheOptions) {
  World w = bareWorld(8.0);
  w.people.push_back(standing(1, 3.0, 0.0));
  SimOptions o;  // defaults: 3 % misses, 5 % false-positive frames
  Simulator sim(w, defaultRig(), o);
  int hits = 0, extra = 0;
  const int frames = 2000;
  for (int k = 0; k < frames; ++k) {
    const Detections2D d = sim.detections(k);
    int on_person = 0;
    for (const Detection2D& b : d.boxes) {
      const bool centred =
          std::abs(0.5 * (b.box.x1 + b.box.x2) - 320.0) < 30.0 && b.box.height() > 300;
      on_person += centred;
      extra += !centred;
    }
    hits += on_person > 0;
  }
  EXPECT_NEAR(double(hits) / frames, 0.97, 0.015);
  EXPECT_NEAR(double(extra) / frames, 0.05, 0.015);
}
