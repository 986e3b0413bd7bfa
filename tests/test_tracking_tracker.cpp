// Scenario tests of the tracker: identities through crossings and occlusions, the
// one-to-one constraint, and odd input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "lvdot/core/rng.hpp"
#include "lvdot/tracking/tracker.hpp"
#include "tracking_fixtures.hpp"

using namespace lvdot;

using namespace lvdot::test;

// Two targets cross an X at 1 m/s (diagonals through the origin, closest approach 4 cm at
// t = 2.8 s). Whenever they are more than 0.3 m apart, each must be reported under the id
// it started with, and there are never more than two obstacles.
TEST(TrackingTracker, CrossingPathsKeepIds) {
  Tracker tracker;
  Rng rng(21);
  const Eigen::Vector3d a0(-2, -2, 0.85), b0(-2, 2, 0.85);
  const Eigen::Vector3d va = Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0);
  const Eigen::Vector3d vb = Eigen::Vector3d(1, -1, 0) / std::sqrt(2.0);
  int id_a = -1, id_b = -1;
  for (int i = 0; i <= 56; ++i) {
    const double t = 0.1 * i;
    const Eigen::Vector3d a = a0 + va * t, b = b0 + vb * t;
    Frame f = makeFrame(t, {{a}, {b}}, rng);
    const ObstacleFrame out = tracker.update(f.detections, &f.scene);
    ASSERT_EQ(out.obstacles.size(), 2u) << "frame " << i;
    if (i == 0) {
      id_a = nearest(out, a)->id;
      id_b = nearest(out, b)->id;
      ASSERT_NE(id_a, id_b);
    }
    if ((a - b).norm() < 0.3) continue;
    EXPECT_EQ(nearest(out, a)->id, id_a) << "frame " << i;
    EXPECT_EQ(nearest(out, b)->id, id_b) << "frame " << i;
  }
}

// A track is established; then two detections appear inside its gate. Exactly one inherits
// the id (the nearer), the other starts a new track, and both keep their ids afterwards.
TEST(TrackingTracker, TwoDetectionsNeverShareATrack) {
  Tracker tracker;
  Rng rng(5);
  const Eigen::Vector3d p(0, 3, 0.85);
  int id = -1;
  for (int i = 0; i < 10; ++i) {
    Frame f = makeFrame(0.1 * i, {{p}}, rng);
    const ObstacleFrame out = tracker.update(f.detections, &f.scene);
    ASSERT_EQ(out.obstacles.size(), 1u);
    id = out.obstacles[0].id;
  }
  const Eigen::Vector3d near = p + Eigen::Vector3d(0.05, 0, 0);
  const Eigen::Vector3d other = p + Eigen::Vector3d(-0.3, 0.1, 0);
  int new_id = -1;
  for (int i = 10; i < 20; ++i) {
    Frame f = makeFrame(0.1 * i, {{other}, {near}}, rng, 0.01);
    const ObstacleFrame out = tracker.update(f.detections, &f.scene);
    ASSERT_EQ(out.obstacles.size(), 2u) << "frame " << i;
    EXPECT_NE(out.obstacles[0].id, out.obstacles[1].id);
    EXPECT_EQ(nearest(out, near)->id, id) << "frame " << i;
    if (i == 10) new_id = nearest(out, other)->id;
    EXPECT_GT(new_id, id);
    EXPECT_EQ(nearest(out, other)->id, new_id) << "frame " << i;
  }
}

// A walker at 1 m/s is hidden for 5 frames (0.5 s). It is reported for the first
// coast_output_s = 0.2 s (2 frames) of them, close to where it really is (constant velocity:
// error = velocity error × 0.2 s, < 0.2 m), then kept unreported, and it comes back under
// the same id.
TEST(TrackingTracker, CoastsThroughOcclusionAndKeepsId) {
  const TrackerConfig cfg;
  ASSERT_EQ(cfg.coast_output_s, 0.2);
  Tracker tracker(cfg);
  Rng rng(8);
  const Eigen::Vector3d p0(-2, 3, 0.85), v(1, 0, 0);
  int id = -1;
  for (int i = 0; i < 40; ++i) {
    const double t = 0.1 * i;
    const Eigen::Vector3d p = p0 + v * t;
    const bool hidden = i >= 20 && i < 25;
    Frame f = makeFrame(t, hidden ? std::vector<Object>{} : std::vector<Object>{{p}}, rng);
    const ObstacleFrame out = tracker.update(f.detections, &f.scene);
    ASSERT_EQ(tracker.tracks().size(), 1u) << "frame " << i;
    if (i >= 22 && i < 25) {
      EXPECT_TRUE(out.obstacles.empty()) << "frame " << i;
      continue;
    }
    ASSERT_EQ(out.obstacles.size(), 1u) << "frame " << i;
    if (i == 0) id = out.obstacles[0].id;
    EXPECT_EQ(out.obstacles[0].id, id) << "frame " << i;
    EXPECT_EQ(out.obstacles[0].age, i);
    if (hidden) {
      EXPECT_LT((out.obstacles[0].box.center - p).norm(), 0.2) << "frame " << i;
    }
  }
}

// Hidden for good: reported while coasting for coast_output_s = 0.2 s (2 frames), alive but
// unreported up to max_coast_seconds = 0.85 s (8 frames at 10 Hz), gone on the 9th; a
// detection at the same place afterwards is a new track.
TEST(TrackingTracker, DiesAfterMaxCoastSeconds) {
  const TrackerConfig cfg;
  const int max_missed = 8;
  ASSERT_GT(cfg.max_coast_seconds, 0.1 * max_missed);
  ASSERT_LT(cfg.max_coast_seconds, 0.1 * (max_missed + 1));
  Tracker tracker(cfg);
  Rng rng(9);
  const Eigen::Vector3d p(1, 2, 0.85);
  int id = -1;
  for (int i = 0; i < 10; ++i) {
    Frame f = makeFrame(0.1 * i, {{p}}, rng);
    id = tracker.update(f.detections, &f.scene).obstacles.at(0).id;
  }
  for (int m = 1; m <= max_missed + 1; ++m) {
    Frame f = makeFrame(0.1 * (9 + m), {}, rng);
    const ObstacleFrame out = tracker.update(f.detections, &f.scene);
    if (m <= 2) {
      ASSERT_EQ(out.obstacles.size(), 1u) << "missed " << m;
      EXPECT_EQ(out.obstacles[0].id, id);
    } else if (m <= max_missed) {
      EXPECT_TRUE(out.obstacles.empty()) << "missed " << m;
      ASSERT_EQ(tracker.tracks().size(), 1u) << "missed " << m;
      EXPECT_EQ(tracker.tracks()[0].id(), id);
    } else {
      EXPECT_TRUE(out.obstacles.empty());
      EXPECT_TRUE(tracker.tracks().empty());
    }
  }
  Frame f = makeFrame(2.0, {{p}}, rng);
  const ObstacleFrame out = tracker.update(f.detections, &f.scene);
  ASSERT_EQ(out.obstacles.size(), 1u);
  EXPECT_GT(out.obstacles[0].id, id);
}

// Whole-object sizes jitter; the output is the per-axis median of the last 10. Sizes in x:
// 0.5, 0.9, 0.5, 0.5, 0.1 -> median 0.5 (a mean would give 0.5 too, so y uses 0.4, 0.4,
// 1.0, 0.4, 0.4 -> median 0.4, mean 0.52).
// The size gate is widened so that the outliers (0.6 m off) still associate.
TEST(TrackingTracker, SizeIsSmoothedByMedian) {
  const double xs[] = {0.5, 0.9, 0.5, 0.5, 0.1}, ys[] = {0.4, 0.4, 1.0, 0.4, 0.4};
  ObstacleFrame out;
  AssociationConfig loose;
  loose.gate_size = 1.0;
  Tracker tracker(TrackerConfig{}, loose);
  for (int i = 0; i < 5; ++i) {
    DetectionFrame f;
    f.stamp = 0.1 * i;
    Detection d;
    d.box = Box3{{0, 3, 0.85}, {xs[i], ys[i], 1.7}};
    f.detections.push_back(d);
    out = tracker.update(f, nullptr);
    ASSERT_EQ(out.obstacles.size(), 1u);
  }
  EXPECT_NEAR(out.obstacles[0].box.size.x(), 0.5, 1e-12);
  EXPECT_NEAR(out.obstacles[0].box.size.y(), 0.4, 1e-12);
  EXPECT_NEAR(out.obstacles[0].box.size.z(), 1.7, 1e-12);
  EXPECT_EQ(out.obstacles[0].age, 4);
}

TEST(TrackingTracker, OddInputDoesNotCrash) {
  Tracker tracker;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Cloud empty_cloud;
  const Cloud bad_cloud{{std::numeric_limits<float>::quiet_NaN(), 0, 0}, {1, 1, 1}};
  EXPECT_TRUE(tracker.update(DetectionFrame{}, nullptr).obstacles.empty());
  EXPECT_TRUE(tracker.update(DetectionFrame{}, &empty_cloud).obstacles.empty());
  DetectionFrame f;
  f.stamp = 1.0;
  Detection ok;
  ok.box = Box3{{0, 2, 0.85}, kPersonSize};
  Detection nan_box;
  nan_box.box = Box3{{nan, 0, 0}, kPersonSize};
  Detection negative;
  negative.box = Box3{{3, 3, 0}, {-1, 1, 1}};
  Detection nan_points = ok;
  nan_points.box.center.x() = 2.0;
  nan_points.points = bad_cloud;
  f.detections = {ok, nan_box, negative, nan_points};
  for (const double stamp : {1.0, 1.0, 0.5, nan, 1.1, 1e9, 1e9 + 0.1}) {
    f.stamp = stamp;
    const ObstacleFrame out = tracker.update(f, &bad_cloud);
    EXPECT_EQ(out.obstacles.size(), 2u) << stamp;  // the two trackable detections
    for (const Obstacle& o : out.obstacles) {
      EXPECT_TRUE(o.box.center.allFinite() && o.box.size.allFinite());
      EXPECT_TRUE(o.velocity.allFinite() && o.acceleration.allFinite());
    }
    if (out.obstacles.size() == 2u) {
      EXPECT_NE(out.obstacles[0].id, out.obstacles[1].id);
    }
  }
  EXPECT_TRUE(tracker.update(DetectionFrame{}, nullptr).obstacles.size() <= 2u);
}

TEST(TrackingTracker, Deterministic) {
  auto run = [] {
    Tracker tracker;
    Rng rng(99);
    std::vector<ObstacleFrame> outs;
    for (int i = 0; i < 30; ++i) {
      const double t = 0.1 * i;
      Frame f = makeFrame(t, {{{-2 + t, 3, 0.85}}, {{1, 2, 0.85}}}, rng);
      outs.push_back(tracker.update(f.detections, &f.scene));
    }
    return outs;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].obstacles.size(), b[i].obstacles.size());
    for (std::size_t j = 0; j < a[i].obstacles.size(); ++j) {
      const Obstacle &x = a[i].obstacles[j], &y = b[i].obstacles[j];
      EXPECT_EQ(x.id, y.id);
      EXPECT_EQ(x.box.center, y.box.center);
      EXPECT_EQ(x.velocity, y.velocity);
      EXPECT_EQ(x.dynamic, y.dynamic);
    }
  }
}
