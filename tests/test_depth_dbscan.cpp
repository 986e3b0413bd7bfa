// Depth DBSCAN detector on analytically rendered depth images (flat walls, box-shaped
// people, a floor) and on the simulator's noisy D435i frames.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "lvdot/config.hpp"
#include "lvdot/depth/depth_dbscan_detector.hpp"
#include "lvdot/depth/depth_image.hpp"
#include "lvdot/sim/simulator.hpp"

using namespace lvdot;

namespace {

const PinholeCamera kCamera{337.2, 432.9, 320.0, 240.0, 640, 480};  // D435i-like, 87° × 58°

// Entry distance of the ray o + t·d into the box; +inf when it misses or starts inside.
double rayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box3& box) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d lo = box.min(), hi = box.max();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1 && t0 > 0.0 ? t0 : std::numeric_limits<double>::infinity();
}

// Exact z-depth image of boxes on a floor at z = 0: the optical ray of pixel (u, v) has
// z = 1, so its hit parameter is the depth itself. No noise, no holes.
DepthFrame render(const std::vector<Box3>& solids, const Pose& world_from_cam) {
  DepthFrame f;
  f.depth = cv::Mat(kCamera.height, kCamera.width, CV_32FC1, cv::Scalar(0.0));
  const Eigen::Vector3d o = world_from_cam.translation();
  for (int v = 0; v < kCamera.height; ++v) {
    for (int u = 0; u < kCamera.width; ++u) {
      const Eigen::Vector3d d = world_from_cam.rotation() * kCamera.backProject(u, v, 1.0);
      double t = d.z() < 0.0 ? -o.z() / d.z() : std::numeric_limits<double>::infinity();
      for (const Box3& b : solids) t = std::min(t, rayBox(o, d, b));
      if (std::isfinite(t)) f.depth.at<float>(v, u) = static_cast<float>(t);
    }
  }
  return f;
}

// Camera (optical frame) on a body at (x, y, z) with yaw about z and pitch down.
Pose cameraPose(double x, double y, double z, double yaw, double pitch_down = 0.0) {
  Pose body = Pose::Identity();
  body.translate(Eigen::Vector3d(x, y, z));
  body.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  body.rotate(Eigen::AngleAxisd(pitch_down, Eigen::Vector3d::UnitY()));
  Pose optical = Pose::Identity();
  optical.linear() = bodyToOpticalRotation();
  return body * optical;
}

Box3 boxOf(double x0, double x1, double y0, double y1, double z0, double z1) {
  return Box3::fromMinMax({x0, y0, z0}, {x1, y1, z1});
}

DepthDbscanDetector detector() {
  return DepthDbscanDetector({}, WholeBoxConfig{});
}

}  // namespace

// Camera at (0, 0, 1) looking along +x. A 0.4 × 0.5 × 1.8 m box person at x = 2.0–2.4 in
// front of a wall at 4.5 m. The wall (8.5 m wide in view, split by the person's shadow
// into two halves wider than 3 m, reaching above the 2 m roof band) is structure. The
// camera sees only the person's front face at x = 2.0, z 0–1.8 (the floor at their feet
// is in view: v = 240 + 432.9 · 1 / 2 = 456). The height band keeps z 0.2–1.8; the whole
// box reaches down to the floor and is a cylinder of radius ~0.24 behind the face.
TEST(DepthDbscan, WallAndPersonGiveOneWholeBoxOnTheFloor) {
  const Box3 person = boxOf(2.0, 2.4, -0.25, 0.25, 0.0, 1.8);
  const Pose pose = cameraPose(0, 0, 1.0, 0.0);
  const DepthFrame f = render({person, boxOf(4.5, 4.6, -6, 6, 0, 3)}, pose);
  const DepthDetections out = detector().detect(f, kCamera, pose);

  ASSERT_EQ(out.detections.size(), 1u);
  const Detection& d = out.detections[0];
  EXPECT_EQ(d.sources, kFromDepth);
  EXPECT_NEAR(d.visible.min().x(), 2.0, 0.01);  // the front face
  EXPECT_LT(d.visible.size.x(), 0.02);
  EXPECT_GT(d.visible.min().y(), -0.25 - 1e-3);
  EXPECT_LT(d.visible.max().y(), 0.25 + 1e-3);
  EXPECT_GT(d.visible.size.y(), 0.4);
  EXPECT_NEAR(d.box.min().z(), 0.0, 1e-9);  // extended to the floor
  EXPECT_GT(d.box.max().z(), 1.7);
  EXPECT_LE(d.box.max().z(), 1.8 + 1e-3);
  EXPECT_NEAR(d.box.center.x(), 2.2, 0.05);  // hidden depth behind the face
  EXPECT_NEAR(d.box.center.y(), 0.0, 0.02);
  EXPECT_GT(iou(d.box, person), 0.6);
  EXPECT_LT(iou(d.visible, person), 0.1);  // the face alone is a thin slab
  for (const Point& p : d.points) EXPECT_NEAR(p.x(), 2.0, 0.01);

  // The clustered cloud: the person and the wall, all inside the height band.
  int on_wall = 0;
  for (const Point& p : out.cloud) {
    EXPECT_GT(p.z(), 0.2);
    EXPECT_LT(p.z(), 2.0);
    EXPECT_TRUE(std::abs(p.x() - 2.0) < 0.01 || std::abs(p.x() - 4.5) < 0.01) << p.transpose();
    on_wall += std::abs(p.x() - 4.5) < 0.01;
  }
  EXPECT_GT(on_wall, 1000);  // ~7.6 m × 1.8 m of 0.1 m voxels, less the shadow
}

// The same scene seen from a camera at (3, −2, 1.2) facing +y (yaw 90°) and pitched 10°
// down: the box must come out at the person's world position, (3, 0.2).
TEST(DepthDbscan, CameraPoseGivesWorldPositions) {
  const Box3 person = boxOf(2.75, 3.25, 0.0, 0.4, 0.0, 1.8);
  const Pose pose = cameraPose(3.0, -2.0, 1.2, std::numbers::pi / 2, 10.0 * std::numbers::pi / 180);
  const DepthFrame f = render({person, boxOf(-3, 9, 2.5, 2.6, 0, 3)}, pose);
  const DepthDetections out = detector().detect(f, kCamera, pose);
  ASSERT_EQ(out.detections.size(), 1u);
  const Detection& d = out.detections[0];
  EXPECT_NEAR(d.visible.min().y(), 0.0, 0.01);
  EXPECT_NEAR(d.box.center.x(), 3.0, 0.02);
  EXPECT_NEAR(d.box.center.y(), 0.2, 0.05);
  EXPECT_NEAR(d.box.min().z(), 0.0, 1e-9);
  EXPECT_GT(iou(d.box, person), 0.6);
}

// Two people 1.2 m apart, one 3 m and one 4 m away: two boxes, each on its person.
TEST(DepthDbscan, TwoPeopleGiveTwoBoxes) {
  const Box3 a = boxOf(3.0, 3.5, -0.8, -0.3, 0, 1.7), b = boxOf(4.0, 4.5, 0.4, 0.9, 0, 1.8);
  const Pose pose = cameraPose(0, 0, 1.0, 0.0);
  const DepthDetections out = detector().detect(render({a, b}, pose), kCamera, pose);
  ASSERT_EQ(out.detections.size(), 2u);
  const double ab = iou(out.detections[0].box, a) + iou(out.detections[1].box, b);
  const double ba = iou(out.detections[0].box, b) + iou(out.detections[1].box, a);
  EXPECT_GT(std::max(ab, ba), 2 * 0.6);
}

// Depth range 0.5–5 m and the 10 px margin. Depth only in the border columns 0–9 and
// 630–639 (2 m: world z 0–2) and rows 0–9 (1 m: world z ≈ 1.5, inside the height band):
// all of it lies in the margin. One pixel further in, the strips are seen.
TEST(DepthDbscan, DepthRangeAndImageMarginAreRespected) {
  const Pose pose = cameraPose(0, 0, 1.0, 0.0);
  const auto border = [](int inset) {
    DepthFrame f;
    f.depth = cv::Mat(480, 640, CV_32FC1, cv::Scalar(0.0));
    f.depth.colRange(inset, inset + 10).setTo(2.0);
    f.depth.colRange(630 - inset, 640 - inset).setTo(2.0);
    f.depth.rowRange(inset, inset + 10).setTo(1.0);
    return f;
  };
  EXPECT_TRUE(detector().filter(border(0), kCamera, pose).empty());
  const Cloud inside = detector().filter(border(2), kCamera, pose);  // stride 2: columns 10, 12
  int left = 0, right = 0, top = 0;
  for (const Point& p : inside) {
    left += std::abs(p.x() - 2.0) < 1e-3 && p.y() > 0;
    right += std::abs(p.x() - 2.0) < 1e-3 && p.y() < 0;
    top += std::abs(p.x() - 1.0) < 1e-3;
  }
  EXPECT_GT(left, 0);
  EXPECT_GT(right, 0);
  EXPECT_GT(top, 0);
  const auto pole = [](double y0) { return boxOf(2.0, 2.3, y0, y0 + 0.3, 0, 1.8); };
  EXPECT_EQ(detector().detect(render({pole(1.35)}, pose), kCamera, pose).detections.size(), 1u);

  const DepthDetections near =
      detector().detect(render({boxOf(0.45, 0.6, -0.2, 0.2, 0, 1.8)}, pose), kCamera, pose);
  EXPECT_TRUE(near.detections.empty());
  for (const Point& p : near.cloud) EXPECT_GE(p.x(), 0.5 - 1e-3);  // floor beyond, not the box
  const DepthDetections far =
      detector().detect(render({boxOf(5.2, 5.6, -0.25, 0.25, 0, 1.8)}, pose), kCamera, pose);
  EXPECT_TRUE(far.detections.empty());
  for (const Point& p : far.cloud) EXPECT_LE(p.x(), 5.0 + 1e-3);
}

TEST(DepthDbscan, EmptyFarAndInvalidFramesGiveNoBoxes) {
  const Pose pose = cameraPose(0, 0, 1.0, 0.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (const float z : {0.0f, 6.0f, nan, inf, -1.0f}) {
    DepthFrame f;
    f.depth = cv::Mat(480, 640, CV_32FC1, cv::Scalar(z));
    const DepthDetections out = detector().detect(f, kCamera, pose);
    EXPECT_TRUE(out.detections.empty()) << z;
    EXPECT_TRUE(out.cloud.empty()) << z;
  }
  EXPECT_TRUE(detector().detect(DepthFrame{}, kCamera, pose).detections.empty());
  DepthFrame small;
  small.depth = cv::Mat(240, 320, CV_32FC1, cv::Scalar(2.0));
  EXPECT_THROW(detector().detect(small, kCamera, pose), DepthFormatError);
}

// The simulator's D435i (noise 0.002 z², holes, edge holes) and a cylinder person 3 m
// ahead of a robot at (0, 0, 1); the room's far wall at 7.9 m is beyond the 5 m range and
// its side walls reach above the roof band.
TEST(DepthDbscan, SimulatedPersonIsFoundDespiteNoiseAndHoles) {
  sim::World w;
  w.room.min = Eigen::Vector2d(-5, -4);
  w.room.max = Eigen::Vector2d(8, 4);
  w.robot.home = Eigen::Vector3d(0, 0, 1.0);
  w.robot.drift = w.robot.yaw_drift = w.robot.tilt = w.robot.jitter = 0.0;
  sim::Person p;
  p.id = 1;
  p.radius = 0.25;
  p.height = 1.8;
  p.path = sim::Trajectory(Eigen::Vector2d(3.0, 0.0), Eigen::Vector2d::UnitX());
  w.people.push_back(p);
  sim::SimOptions o;
  o.duration = 1.0;
  const Config config;
  const sim::Simulator sim(w, config.rig.toRig(), o);
  const Box3 truth = boxOf(2.75, 3.25, -0.25, 0.25, 0, 1.8);
  const DepthDbscanDetector det(DepthDetectorConfig{}, config.whole_box);
  for (int k = 0; k < 3; ++k) {
    const Pose pose =
        w.robotPose(sim.timeOf(sim::Simulator::kDepth, k)) * sim.rig().cameras[0].body_from_depth;
    const DepthDetections out =
        det.detect(sim.depthFrame(k).frame, sim.rig().cameras[0].depth, pose);
    ASSERT_EQ(out.detections.size(), 1u) << "frame " << k;
    const Box3& b = out.detections[0].box;
    EXPECT_NEAR(b.center.x(), 3.0, 0.1);
    EXPECT_NEAR(b.center.y(), 0.0, 0.05);
    EXPECT_NEAR(b.min().z(), 0.0, 1e-9);
    EXPECT_GT(iou(b, truth), 0.6);
  }
}

TEST(DepthDbscan, SameFrameGivesIdenticalBoxes) {
  const Pose pose = cameraPose(0.5, 0.2, 1.0, 0.3);
  const DepthFrame f = render({boxOf(3.0, 3.4, 0.8, 1.3, 0, 1.7)}, pose);
  const DepthDetections a = detector().detect(f, kCamera, pose);
  const DepthDetections b = detector().detect(f, kCamera, pose);
  ASSERT_EQ(a.detections.size(), 1u);
  ASSERT_EQ(b.detections.size(), 1u);
  EXPECT_EQ(a.cloud, b.cloud);
  EXPECT_EQ(a.detections[0].box.center, b.detections[0].box.center);
  EXPECT_EQ(a.detections[0].box.size, b.detections[0].box.size);
}
