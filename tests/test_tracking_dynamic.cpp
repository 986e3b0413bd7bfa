// Scenario tests of dynamic identification: static boxes stay static, walkers turn
// dynamic quickly and stay so, the 2D person flag, speed alone without a cloud.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "lvdot/core/rng.hpp"
#include "lvdot/tracking/tracker.hpp"
#include "tracking_fixtures.hpp"

using namespace lvdot;

using namespace lvdot::test;

// A person-sized box standing still for 100 frames (10 s): centre noise 3 cm, size noise
// 3 cm, its points resampled every frame. Its points always have a neighbour in the scene
// of 5 frames earlier, so it is never a candidate: one id, never dynamic.
TEST(TrackingDynamic, StaticBoxNeverDynamic) {
  Tracker tracker;
  Rng rng(12);
  int id = -1;
  for (int i = 0; i < 100; ++i) {
    Frame f = makeFrame(0.1 * i, {{{1, 3, 0.85}}}, rng, 0.03);
    const ObstacleFrame out = tracker.update(f.detections, &f.scene);
    ASSERT_EQ(out.obstacles.size(), 1u) << "frame " << i;
    if (i == 0) id = out.obstacles[0].id;
    EXPECT_EQ(out.obstacles[0].id, id);
    EXPECT_FALSE(out.obstacles[0].dynamic) << "frame " << i;
    EXPECT_FALSE(out.obstacles[0].person);
  }
}

// After 10 frames of an empty scene a person walks across the view at 1 m/s. At birth
// (frame b) the track has no velocity; from b+1 on it moves (filter speed ~0.5 m/s after one
// V_t) and its points are displaced with respect to the scene 5 frames earlier, so it is a
// candidate at b+1, b+2, b+3: dynamic at b+3 (0.3 s), no earlier than that is possible
// (3 votes), and never static again while it walks (points still ~70% displaced once the
// earlier scene holds its own body: lateral shift 0.5 m over 5 frames).
TEST(TrackingDynamic, WalkerBecomesDynamicQuicklyAndStays) {
  Tracker tracker;
  Rng rng(13);
  const int b = 10;
  int first = -1, id = -1;
  for (int i = 0; i < 60; ++i) {
    const double t = 0.1 * i;
    std::vector<Object> objects;
    if (i >= b) objects.push_back({{-3.0 + (t - 1.0), 3, 0.85}});
    Frame f = makeFrame(t, objects, rng);
    const ObstacleFrame out = tracker.update(f.detections, &f.scene);
    if (i < b) continue;
    ASSERT_EQ(out.obstacles.size(), 1u);
    if (i == b) id = out.obstacles[0].id;
    EXPECT_EQ(out.obstacles[0].id, id);
    if (first < 0 && out.obstacles[0].dynamic) first = i;
    if (first >= 0) {
      EXPECT_TRUE(out.obstacles[0].dynamic) << "frame " << i;
    }
    EXPECT_FALSE(out.obstacles[0].person);
  }
  EXPECT_EQ(first, b + 3);
}

// Walking from the very first frame: the displacement check needs a scene 0.5 s (5 frames)
// old, so candidacy starts at frame 5 and the label at frame 7.
TEST(TrackingDynamic, WalkerFromStartWaitsForTheSceneHistory) {
  Tracker tracker;
  Rng rng(14);
  int first = -1;
  for (int i = 0; i < 30; ++i) {
    const double t = 0.1 * i;
    Frame f = makeFrame(t, {{{-2.0 + t, 3, 0.85}}}, rng);
    const ObstacleFrame out = tracker.update(f.detections, &f.scene);
    ASSERT_EQ(out.obstacles.size(), 1u);
    if (first < 0 && out.obstacles[0].dynamic) first = i;
    if (first >= 0) {
      EXPECT_TRUE(out.obstacles[0].dynamic) << "frame " << i;
    }
  }
  ASSERT_EQ(DynamicConfig{}.reference_age_s, 0.5);
  EXPECT_EQ(first, 5 + 2);
}

// Without a scene cloud, speed alone decides: a 1 m/s walker is dynamic at frame 3 (candidate
// from frame 1, when the track has its first velocity), a static box with 1 cm noise never.
TEST(TrackingDynamic, SpeedAloneWithoutCloud) {
  Tracker tracker;
  Rng rng(15);
  int first = -1;
  for (int i = 0; i < 50; ++i) {
    const double t = 0.1 * i;
    Frame f = makeFrame(t, {{{-2.0 + t, 3, 0.85}}, {{2, 1, 0.85}}}, rng, 0.01);
    const ObstacleFrame out = tracker.update(f.detections, nullptr);
    ASSERT_EQ(out.obstacles.size(), 2u);
    const Obstacle* walker = nearest(out, {-2.0 + t, 3, 0.85});
    const Obstacle* still = nearest(out, {2, 1, 0.85});
    if (first < 0 && walker->dynamic) first = i;
    if (first >= 0) {
      EXPECT_TRUE(walker->dynamic) << "frame " << i;
    }
    EXPECT_FALSE(still->dynamic) << "frame " << i;
  }
  EXPECT_EQ(first, 3);
}

// The 2D check confirms a person standing still: dynamic and person at once, and both stay
// person_hold_s = 2 s after the last match when later detections lack the 2D confirmation
// (e.g. it left the camera's view); then motion decides: it stands still, so static.
TEST(TrackingDynamic, PersonFlagMakesDynamicAndPerson) {
  Tracker tracker;
  Rng rng(16);
  int id = -1;
  for (int i = 0; i < 30; ++i) {
    Frame f = makeFrame(0.1 * i, {{{0, 2, 0.85}, i < 3}, {{2, 2, 0.85}, false}}, rng);
    const ObstacleFrame out = tracker.update(f.detections, &f.scene);
    ASSERT_EQ(out.obstacles.size(), 2u);
    const Obstacle* p = nearest(out, {0, 2, 0.85});
    const Obstacle* other = nearest(out, {2, 2, 0.85});
    if (i == 0) id = p->id;
    EXPECT_EQ(p->id, id);
    // Confirmed at the second match (2 of the 5 frames of 0.5 s), held to 2.0 s after the
    // last (frame 2): frames 1 to 22.
    EXPECT_EQ(p->dynamic, i >= 1 && i <= 22) << "frame " << i;
    EXPECT_EQ(p->person, i >= 1 && i <= 22) << "frame " << i;
    EXPECT_FALSE(other->dynamic || other->person) << "frame " << i;
    EXPECT_NE(byId(out, other->id), nullptr);
  }
}

// A slow walker (0.5 m/s across the view) moves only 0.25 m per 5 frames, half its width:
// once the earlier scene holds its own body most of its points have a neighbour there. It
// enters the dynamic label while the scene behind it was still empty (b+3, as above) and,
// being dynamic, is held by its speed (0.5 > 0.2 m/s) for as long as it walks. After it stops
// (frame 50), V_t over 10 frames falls linearly to 0 within 10 frames (below 0.2 m/s from
// frame 57), the filter follows with some lag, and 15 frames without candidacy later it is
// static: last dynamic frame after 50 + 15 and before 50 + 10 + 15 + 5 (lag allowance),
// hold_s = 1.5 s being 15 frames.
TEST(TrackingDynamic, SlowWalkerIsHeldBySpeedThenReleased) {
  Tracker tracker;
  Rng rng(17);
  const int b = 10, stop = 50;
  int first = -1, last_dynamic = -1;
  for (int i = 0; i < 100; ++i) {
    const double t = 0.1 * std::min(i, stop);
    std::vector<Object> objects;
    if (i >= b) objects.push_back({{-2.0 + 0.5 * (t - 1.0), 3, 0.85}});
    Frame f = makeFrame(0.1 * i, objects, rng);
    const ObstacleFrame out = tracker.update(f.detections, &f.scene);
    if (i < b) continue;
    ASSERT_EQ(out.obstacles.size(), 1u);
    if (out.obstacles[0].dynamic) last_dynamic = i;
    if (first < 0 && out.obstacles[0].dynamic) first = i;
    if (first >= 0 && i <= stop) {
      EXPECT_TRUE(out.obstacles[0].dynamic) << "frame " << i;
    }
  }
  EXPECT_EQ(first, b + 3);
  ASSERT_EQ(DynamicConfig{}.hold_s, 1.5);
  EXPECT_GE(last_dynamic, stop + 15);
  EXPECT_LT(last_dynamic, stop + 10 + 15 + 5);
}

// A box moving at 1 m/s whose every point lies where the earlier scans could not see (a
// dense curtain stands between it and the sensor in every scene): the displacement check
// has no verdict. That is what a wall strip seen through a moving gap in a crowd looks
// like, so without evidence it is no candidate; with need_displacement_evidence off, speed
// alone makes it dynamic.
TEST(TrackingDynamic, NoDisplacementVerdictIsNoEvidence) {
  Cloud curtain;  // y = 2, x in [-5, 5], z in [0, 2.4], 3 cm apart: no gap at 2° bins
  for (double x = -5.0; x <= 5.0; x += 0.03)
    for (double z = 0.0; z <= 2.4; z += 0.03)
      curtain.emplace_back(static_cast<float>(x), 2.0f, static_cast<float>(z));
  for (const bool need_evidence : {true, false}) {
    DynamicConfig dynamic;
    dynamic.need_displacement_evidence = need_evidence;
    Tracker tracker(TrackerConfig{}, AssociationConfig{}, KalmanConfig{}, dynamic);
    Rng rng(17);
    int dynamic_frames = 0;
    bool dynamic_at_end = false;
    for (int i = 0; i < 40; ++i) {
      const double t = 0.1 * i;
      Frame f = makeFrame(t, {{{-2.0 + t, 3, 0.85}}}, rng);
      f.scene.insert(f.scene.end(), curtain.begin(), curtain.end());
      const ObstacleFrame out = tracker.update(f.detections, &f.scene);
      ASSERT_EQ(out.obstacles.size(), 1u);
      dynamic_frames += out.obstacles[0].dynamic ? 1 : 0;
      dynamic_at_end = out.obstacles[0].dynamic;
    }
    if (need_evidence) {
      EXPECT_EQ(dynamic_frames, 0);
    } else {  // once the scene history exists (reference_age_s), within 2 s and for good
      EXPECT_TRUE(dynamic_at_end);
      EXPECT_GE(dynamic_frames, 20);
    }
  }
}

// A poster (a static box) matched by 2D person boxes during 0.2 s from t = 1 s: twice at
// 10 Hz, 4 times at 20 Hz — the vote's 2 of 5 frames, 4 of 10. It is a person, dynamic,
// from the match that meets the vote to person_hold_s = 2 s after the last match, and
// static again after that: it does not move. A person label "for good" fails the end.
TEST(TrackingDynamic, PosterMatchedTwiceIsStaticAgainAfterTheHold) {
  for (const int rate : {10, 20}) {
    Tracker tracker;
    Rng rng(18);
    const double last_match = 1.2 - 1.0 / rate;
    double person_from = -1, person_to = -1, dynamic_to = -1;
    for (int k = 0; k <= 6 * rate; ++k) {
      const double t = static_cast<double>(k) / rate;
      const bool match = 10 * k >= 10 * rate && 10 * k < 12 * rate;  // [1.0, 1.2) s
      Frame f = makeFrame(t, {{{0, 2, 0.85}, match}}, rng);
      const ObstacleFrame out = tracker.update(f.detections, &f.scene);
      ASSERT_EQ(out.obstacles.size(), 1u) << rate << " Hz, t " << t;
      const Obstacle& o = out.obstacles[0];
      EXPECT_EQ(o.dynamic, o.person) << rate << " Hz, t " << t;  // never moving
      if (o.person && person_from < 0) person_from = t;
      if (o.person) person_to = t;
      if (o.dynamic) dynamic_to = t;
    }
    EXPECT_NEAR(person_from, rate == 10 ? 1.1 : 1.15, 1e-9) << rate << " Hz";
    EXPECT_NEAR(person_to, last_match + DynamicConfig{}.person_hold_s, 1e-9) << rate << " Hz";
    EXPECT_NEAR(dynamic_to, person_to, 1e-9) << rate << " Hz";
  }
}

// The same walk sampled at 10, 20 and 30 Hz: a person-sized box walks across at 1 m/s from
// t = 1 s to 4 s and stands still after; a static box stands by. The walker turns dynamic
// 0.3 s after it appears at 10 Hz (as above) and static again 1.5 s (hold_s) after its
// speed has fallen under 0.2 m/s; at the faster rates each change comes at most one 10 Hz
// frame later (the vote's sampling, TrackingDynamicVote.SameLabelsInTimeAt10And20And30Hz)
// plus what the filter's speed does differently at that rate. The static box never is.
TEST(TrackingDynamic, WalkerLabelsFollowTimeAt10And20And30Hz) {
  struct Changes {
    double on = -1, off = -1;
  };
  auto run = [](int rate) {
    Tracker tracker;
    Rng rng(19);
    Changes c;
    bool was = false;
    for (int k = 0; k <= 8 * rate; ++k) {
      const double t = static_cast<double>(k) / rate;
      std::vector<Object> objects{{{2, 1, 0.85}}};
      if (k >= rate) objects.push_back({{-3.0 + std::min(t, 4.0) - 1.0, 3, 0.85}});
      Frame f = makeFrame(t, objects, rng);
      const ObstacleFrame out = tracker.update(f.detections, &f.scene);
      const Obstacle* still = nearest(out, {2, 1, 0.85});
      EXPECT_TRUE(still && !still->dynamic) << rate << " Hz, t " << t;
      if (k < rate) continue;
      const Obstacle* walker = nearest(out, {-3.0 + std::min(t, 4.0) - 1.0, 3, 0.85});
      EXPECT_TRUE(walker != nullptr && walker != still) << rate << " Hz, t " << t;
      if (walker == nullptr) continue;
      if (walker->dynamic && !was && c.on < 0) c.on = t;
      if (!walker->dynamic && was && c.off < 0) c.off = t;
      was = walker->dynamic;
    }
    return c;
  };
  const Changes c10 = run(10);
  EXPECT_NEAR(c10.on, 1.3, 1e-9);
  ASSERT_GT(c10.off, 4.0 + DynamicConfig{}.hold_s);
  for (const int rate : {20, 30}) {
    const Changes c = run(rate);
    EXPECT_GE(c.on, c10.on - 1e-9) << rate << " Hz";
    EXPECT_LE(c.on, c10.on + 0.1 + 1e-9) << rate << " Hz";
    EXPECT_NEAR(c.off, c10.off, 0.1 + 1e-9) << rate << " Hz";
  }
}
