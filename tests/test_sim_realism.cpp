// The honest simulator (issue 11, item 6): the 2D detector boxes the visible part, misses
// more with range, fires on pillars, delivers late; odometry drifts; the rendered rig is
// off the reported one; depth edges have flying pixels. Each against the oracle options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "lvdot/sim/silhouette.hpp"
#include "lvdot/sim/simulator.hpp"
#include "sim_fixtures.hpp"

using namespace lvdot;
using namespace lvdot::sim;
using namespace lvdot::sim::test;

namespace {

// Honest boxes without chance: every visible person found, no jitter, no false positives,
// exact extrinsics (the geometry below is the reported rig's).
SimOptions certain() {
  SimOptions o;
  o.duration = 2.0;
  o.calibration = {0.0, 0.0};
  o.color.jitter = 0.0;
  o.color.miss_rate = 0.0;
  o.color.false_positive_rate = 0.0;
  o.color.smooth_misses = false;
  o.color.min_visible = 0.05;
  return o;
}

Box2 wholeBox(const Simulator& sim, int actor) {
  const World& w = sim.world();
  const Pose cam = w.robotPose(0.0) * sim.rig().cameras[0].body_from_color;
  return *sim.rig().cameras[0].color.projectBox(w.actorsAt(0.0)[actor].box, cam.inverse());
}

}  // namespace

TEST(SimRealism, AnUnhiddenPersonGetsItsSilhouetteInsideTheWholeBox) {
  World w = bareWorld(8.0);
  w.people.push_back(standing(1, 3.0, 0.3));
  Simulator sim(w, defaultRig(), certain());
  const Box2 whole = wholeBox(sim, 0);
  const Detections2D d = sim.detections(0);
  ASSERT_EQ(d.boxes.size(), 1u);
  const Box2& b = d.boxes[0].box;
  // The cylinder's outline lies inside its bounding box's projection and nearly fills it.
  EXPECT_GE(b.x1, whole.x1 - 0.5);
  EXPECT_LE(b.x2, whole.x2 + 0.5);
  EXPECT_GE(b.y1, whole.y1 - 0.5);
  EXPECT_LE(b.y2, whole.y2 + 0.5);
  EXPECT_GT(b.height(), 0.9 * whole.height());
  EXPECT_GT(b.width(), 0.75 * whole.width());
}

TEST(SimRealism, AnOccludedPersonIsBoxedWhereItShows) {
  // A 1 m high box hides the legs of a person 4 m ahead; another person hides a side.
  World w = bareWorld(8.0);
  w.boxes.push_back({"box", Box3{Eigen::Vector3d(2.0, 0.0, 0.5), Eigen::Vector3d(0.4, 1.2, 1.0)}});
  w.people.push_back(standing(1, 4.0, 0.0));
  Simulator sim(w, defaultRig(), certain());
  const Box2 whole = wholeBox(sim, 0);
  const Detections2D d = sim.detections(0);
  ASSERT_EQ(d.boxes.size(), 1u);
  const Box2& b = d.boxes[0].box;
  EXPECT_NEAR(b.y1, whole.y1, 0.05 * whole.height());  // the head shows
  EXPECT_LT(b.y2, whole.y2 - 0.25 * whole.height());   // the legs do not
  EXPECT_LT(b.height(), 0.8 * whole.height());
  // The oracle boxes the whole person all the same.
  SimOptions oracle = SimOptions::oracle();
  oracle.color.jitter = oracle.color.miss_rate = oracle.color.false_positive_rate = 0.0;
  const Detections2D o = Simulator(w, defaultRig(), oracle).detections(0);
  ASSERT_EQ(o.boxes.size(), 1u);
  EXPECT_NEAR(o.boxes[0].box.y2, whole.y2, 1e-9);

  World pair = bareWorld(8.0);
  pair.people.push_back(standing(1, 2.5, 0.25));  // in front, a little to the left
  pair.people.push_back(standing(2, 4.0, 0.0));
  Simulator sim_pair(pair, defaultRig(), certain());
  const Box2 behind = wholeBox(sim_pair, 1);
  bool found = false;
  for (const Detection2D& det : sim_pair.detections(0).boxes) {
    if (std::abs(det.box.y2 - behind.y2) > 0.1 * behind.height()) continue;  // the front one
    if (det.box.width() > 0.95 * behind.width()) continue;
    found = true;
  }
  EXPECT_TRUE(found) << "the person behind is boxed narrower than its whole projection";
}

TEST(SimRealism, APersonAtTheImageEdgeIsCutThere) {
  // 3 m ahead, far to the left: about half of the person is outside the 55° image.
  World edge = bareWorld(8.0);
  const double half_fov = std::atan(320.0 / 615.0);
  edge.people.push_back(standing(1, 3.0, 2.9 * std::tan(half_fov) + 0.1));
  World centre = bareWorld(8.0);
  centre.people.push_back(standing(1, std::hypot(3.0, 2.9 * std::tan(half_fov) + 0.1), 0.0));
  const Detections2D e = Simulator(edge, defaultRig(), certain()).detections(0);
  const Detections2D c = Simulator(centre, defaultRig(), certain()).detections(0);
  ASSERT_EQ(e.boxes.size(), 1u);
  ASSERT_EQ(c.boxes.size(), 1u);
  EXPECT_EQ(e.boxes[0].box.x1, 0.0);
  EXPECT_LT(e.boxes[0].box.width(), 0.8 * c.boxes[0].box.width());
}

TEST(SimRealism, MissesRiseWithRangeAsDocumented) {
  SimOptions o;
  o.duration = 60.0;
  o.calibration = {0.0, 0.0};
  o.color.false_positive_rate = 0.0;
  const int frames = 600;
  double last = 1.0;
  for (const double x : {5.0, 15.0, 22.0}) {
    World w = bareWorld(30.0);
    w.people.push_back(standing(1, x, 0.0));
    Simulator sim(w, defaultRig(), o);
    int hits = 0;
    for (int k = 0; k < frames; ++k) hits += !sim.detections(k).boxes.empty();
    const double rate = double(hits) / frames;
    // (1 − miss_rate) · L((h − 60) / 15), h the person's height in pixels.
    const double h = sim.rig().cameras[0].color.fy * 1.8 / (x - 0.1);
    const double expected = (1.0 - o.color.miss_rate) /
                            (1.0 + std::exp(-(h - o.color.range_half_px) / o.color.range_width_px));
    EXPECT_NEAR(rate, expected, 0.05) << x << " m";
    EXPECT_LT(rate, last) << x << " m";
    last = rate;
  }
  EXPECT_LT(last, 0.5);
}

TEST(SimRealism, MissesRiseWithOcclusion) {
  SimOptions o;
  o.calibration = {0.0, 0.0};
  o.color.false_positive_rate = 0.0;
  o.duration = 40.0;
  World clear = bareWorld(8.0);
  clear.people.push_back(standing(1, 4.0, 0.0));
  World hidden = clear;  // a shelf hides the person's left 60 % or so
  hidden.boxes.push_back(
      {"shelf", Box3{Eigen::Vector3d(2.0, 0.1, 0.9), Eigen::Vector3d(0.3, 0.3, 1.8)}});
  Simulator a(clear, defaultRig(), o), b(hidden, defaultRig(), o);
  int seen_a = 0, seen_b = 0;
  for (int k = 0; k < 500; ++k) {
    seen_a += !a.detections(k).boxes.empty();
    seen_b += !b.detections(k).boxes.empty();
  }
  EXPECT_GT(seen_a, 0.95 * 500);
  EXPECT_LT(seen_b, 0.9 * seen_a);
  EXPECT_GT(seen_b, 0);
}

TEST(SimRealism, PillarsDrawFalsePositivesAtTheConfiguredRate) {
  World w = bareWorld(8.0);
  w.cylinders.push_back({"pillar", Cylinder{Eigen::Vector2d(4.0, 0.8), 0.25, 0.0, 2.8}});
  SimOptions o;
  o.duration = 200.0;
  o.calibration = {0.0, 0.0};
  Simulator sim(w, defaultRig(), o);
  const Pose cam = w.robotPose(0.0) * sim.rig().cameras[0].body_from_color;
  const Silhouette pillar = visibleSilhouette(w.sceneAt(0.0), personLikeStatics(w, 1.9)[0], cam,
                                              sim.rig().cameras[0].color);
  ASSERT_TRUE(pillar.box);
  const int frames = 3000;
  int boxes = 0, on_pillar = 0;
  for (int k = 0; k < frames; ++k) {
    for (const Detection2D& b : sim.detections(k).boxes) {
      ++boxes;
      const double cx = 0.5 * (b.box.x1 + b.box.x2), cy = 0.5 * (b.box.y1 + b.box.y2);
      on_pillar += cx > pillar.box->x1 && cx < pillar.box->x2 && cy > pillar.box->y1 &&
                   cy < pillar.box->y2 && b.box.height() > 0.8 * pillar.box->height();
    }
  }
  EXPECT_NEAR(double(boxes) / frames, o.color.false_positive_rate, 0.012);
  EXPECT_EQ(on_pillar, boxes);
  // The oracle's false positives fall anywhere in the image.
  SimOptions oracle = SimOptions::oracle();
  oracle.duration = 200.0;
  Simulator old(w, defaultRig(), oracle);
  int elsewhere = 0;
  for (int k = 0; k < frames; ++k) {
    for (const Detection2D& b : old.detections(k).boxes)
      elsewhere += 0.5 * (b.box.x1 + b.box.x2) < pillar.box->x1 - 20.0;
  }
  EXPECT_GT(elsewhere, 0);
}

TEST(SimRealism, BoxesArriveThirtyToSixtyMillisecondsAfterTheirStamp) {
  SimOptions o;
  o.duration = 3.0;
  Simulator sim("office", 2, defaultRig(), o);
  std::vector<double> latencies;
  double clock = 0.0;         // the latest stamp of the other streams so far
  std::int64_t pending = -1;  // the detection frame just delivered
  std::int64_t frame = 0;
  while (auto msg = sim.next()) {
    const double stamp = stampOf(*msg);
    if (std::holds_alternative<Detections2D>(*msg)) {
      ASSERT_EQ(stamp, sim.stampOf(Simulator::kColor, frame)) << "stamped with the image's stamp";
      const double delivery = sim.deliveryOf(frame);
      latencies.push_back(delivery - stamp);
      EXPECT_LE(clock, delivery) << "nothing stamped after its delivery came first";
      const double last_odometry =
          sim.stampOf(Simulator::kOdometry, sim.frameCount(Simulator::kOdometry) - 1);
      if (delivery < last_odometry) {
        EXPECT_GE(clock, stamp + 0.03 - 0.01 - 1e-6) << "odometry at 100 Hz passed its stamp";
      }
      pending = frame++;
      continue;
    }
    EXPECT_GE(stamp, clock);
    clock = stamp;
    if (pending >= 0) {
      EXPECT_GE(stamp, sim.deliveryOf(pending)) << "delivered before this";
      pending = -1;
    }
  }
  ASSERT_EQ(frame, sim.frameCount(Simulator::kColor));
  const auto [lo, hi] = std::minmax_element(latencies.begin(), latencies.end());
  EXPECT_GE(*lo, 0.03 - 1e-6);
  EXPECT_LE(*hi, 0.06 + 1e-6);
  EXPECT_GT(*hi - *lo, 0.015) << "drawn per frame";
  Simulator oracle("office", 2, defaultRig(), SimOptions::oracle());
  EXPECT_EQ(oracle.deliveryOf(5), oracle.stampOf(Simulator::kColor, 5));
}

TEST(SimRealism, OdometryErrsWithinBoundsAndTruthStaysExact) {
  SimOptions o;
  o.duration = 20.0;
  o.depth.enabled = o.color.enabled = false;
  o.lidar.enabled = false;
  Simulator sim("moving_robot", 4, defaultRig(), o);
  double sum = 0.0, worst = 0.0, worst_yaw = 0.0;
  int n = 0;
  while (auto m = sim.next()) {
    const auto* odom = std::get_if<OdometryMsg>(&*m);
    ASSERT_NE(odom, nullptr);
    const Pose truth = sim.world().robotPose(sim.timeOf(Simulator::kOdometry, n++));
    const double e = (odom->pose.translation() - truth.translation()).norm();
    const Eigen::Matrix3d r = truth.linear().transpose() * odom->pose.linear();
    sum += e;
    worst = std::max(worst, e);
    worst_yaw = std::max(worst_yaw, std::abs(std::atan2(r(1, 0), r(0, 0))));
  }
  ASSERT_EQ(n, 2000);
  EXPECT_GT(sum / n, 0.5 * o.odometry.position_sigma) << "noisy";
  // White noise within 4.5 σ, drift within 4.5 σ·√20 s, per axis.
  const double axis = 4.5 * (o.odometry.position_sigma + o.odometry.position_walk * std::sqrt(20));
  EXPECT_LT(worst, std::sqrt(3.0) * axis);
  EXPECT_LT(worst_yaw, 4.5 * (o.odometry.yaw_sigma + o.odometry.yaw_walk * std::sqrt(20)));
  // The drift is slow: one second changes it by a few walk steps at most.
  Simulator again("moving_robot", 4, defaultRig(), o);
  const Pose a = again.odometry(1000).pose, b = again.odometry(1100).pose;
  const Pose ta = sim.world().robotPose(10.0), tb = sim.world().robotPose(11.0);
  const Eigen::Vector3d change =
      (b.translation() - tb.translation()) - (a.translation() - ta.translation());
  EXPECT_LT(change.norm(), std::sqrt(3.0) * 4.5 * (2 * o.odometry.position_sigma + 0.01));
  EXPECT_EQ(again.odometry(777).pose.matrix(), again.odometry(777).pose.matrix());
  // The oracle's odometry is the true pose.
  Simulator exact("moving_robot", 4, defaultRig(), SimOptions::oracle());
  EXPECT_LT((exact.odometry(1500).pose.matrix() - sim.world().robotPose(15.0).matrix()).norm(),
            1e-12);
}

TEST(SimRealism, TheRigRenderedIsOffTheRigReportedByTheCalibrationError) {
  const SensorRig nominal = defaultRig();
  Simulator a("office", 1, nominal), b("office", 1, nominal), c("office", 2, nominal);
  const CameraRig& n = nominal.cameras[0];
  const CameraRig& t = a.trueRig().cameras[0];
  EXPECT_EQ(a.rig().cameras[0].body_from_depth.matrix(), n.body_from_depth.matrix()) << "reported";
  const Pose e = t.body_from_depth * n.body_from_depth.inverse();  // the module's error
  EXPECT_NEAR(Eigen::AngleAxisd(e.linear()).angle(), 0.5 * std::numbers::pi / 180.0, 1e-9);
  EXPECT_NEAR((t.body_from_depth.translation() - n.body_from_depth.translation()).norm(), 0.01,
              1e-9);
  // Depth and color move together, as one module.
  const Pose ec = t.body_from_color * n.body_from_color.inverse();
  EXPECT_LT((ec.matrix() - e.matrix()).norm(), 1e-12);
  EXPECT_EQ(b.trueRig().cameras[0].body_from_depth.matrix(), t.body_from_depth.matrix())
      << "per seed";
  EXPECT_NE(c.trueRig().cameras[0].body_from_depth.matrix(), t.body_from_depth.matrix());
  EXPECT_TRUE(a.meta().contains("true_rig"));
  Simulator exact("office", 1, nominal, SimOptions::oracle());
  EXPECT_EQ(exact.trueRig().cameras[0].body_from_depth.matrix(), n.body_from_depth.matrix());
  EXPECT_FALSE(exact.meta().contains("true_rig"));
}

TEST(SimRealism, FlyingPixelsLieBetweenTheSidesOfAnEdgeAndNowhereElse) {
  World w = bareWorld(8.0);
  w.people.push_back(standing(1, 3.0, 0.0));
  SimOptions o = SimOptions::oracle();  // exact geometry, no noise, no holes
  o.depth.noise_coeff = o.depth.hole_rate = o.depth.edge_hole_prob = 0.0;
  SimOptions fly = o;
  fly.depth.flying_pixel_prob = 0.5;
  const cv::Mat clean = Simulator(w, defaultRig(), o).depthFrame(0).frame.depth;
  const cv::Mat flown = Simulator(w, defaultRig(), fly).depthFrame(0).frame.depth;
  int changed = 0;
  for (int v = 1; v + 1 < clean.rows; ++v) {
    for (int u = 1; u + 1 < clean.cols; ++u) {
      const float z0 = clean.at<float>(v, u), z1 = flown.at<float>(v, u);
      if (z0 == z1) continue;
      ++changed;
      ASSERT_GT(z0, 0.0f);
      float nearest = z0;
      for (const auto& [dv, du] : {std::pair{0, 1}, {0, -1}, {1, 0}, {-1, 0}})
        if (clean.at<float>(v + dv, u + du) > 0.0f)
          nearest = std::min(nearest, clean.at<float>(v + dv, u + du));
      ASSERT_LT(nearest, z0 - 0.05f * (1.0f + nearest)) << "at an edge, on its far side";
      EXPECT_GT(z1, nearest) << u << "," << v;
      EXPECT_LT(z1, z0) << u << "," << v;
    }
  }
  // Both silhouette edges and the top of the head: some hundreds of far-side pixels.
  EXPECT_GT(changed, 100);
  EXPECT_LT(changed, 2000);
}
