// What the tracker reports of another detector's boxes between detections and at birth:
// coasting in plain view (coast_output_in_view_s), the line-of-sight test behind it, the
// score that confirms a track at once (confirm_score), and the range-scaled noise of the
// filter (kalman.range_noise_per_m), and the low-score boxes a coasting track may take
// (low_score_coast_s, low_score_gate).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "lvdot/tracking/kalman_filter.hpp"
#include "lvdot/tracking/line_of_sight.hpp"
#include "lvdot/tracking/tracker.hpp"
#include "tracking_box_frames.hpp"

namespace lvdot {
namespace {

Box3 personBox(double x, double y) {
  return Box3{Eigen::Vector3d(x, y, 0.85), Eigen::Vector3d(0.5, 0.5, 1.7)};
}

TEST(LineOfSight, OnlyABoxBetweenTheSensorAndTheTargetHidesIt) {
  const Eigen::Vector3d sensor(1.0, 1.0, 0.5);
  const Box3 target = personBox(6.0, 1.0);
  EXPECT_TRUE(hiddenBehind(sensor, target, {personBox(3.0, 1.3)}, 0.2));    // in front
  EXPECT_FALSE(hiddenBehind(sensor, target, {personBox(3.0, 1.5)}, 0.2));   // beside the ray
  EXPECT_FALSE(hiddenBehind(sensor, target, {personBox(8.0, 1.0)}, 0.2));   // behind it
  EXPECT_FALSE(hiddenBehind(sensor, target, {personBox(-2.0, 1.0)}, 0.2));  // behind the sensor
  EXPECT_FALSE(hiddenBehind(sensor, target, {personBox(5.9, 1.3)}, 0.2));   // at its own range
  EXPECT_FALSE(hiddenBehind(sensor, target, {}, 0.2));
  EXPECT_FALSE(hiddenBehind(target.center, target, {personBox(3.0, 1.0)}, 0.2));  // no ray
}

TrackerConfig inViewConfig() {
  TrackerConfig config;
  config.coast_output_s = 0.2;
  config.coast_output_in_view_s = 0.6;
  return config;
}

// Person A at 5 m is seen for 0.5 s beside person B, then the detector misses A. Returns
// whether A is reported `unseen` seconds after its last box.
bool reportedAfter(double unseen, const Eigen::Vector2d& b, const Eigen::Vector3d& origin,
                   const TrackerConfig& config = inViewConfig()) {
  Tracker tracker(config);
  int a_id = 0;
  double t = 0.0;
  for (int i = 0; i < 5; ++i, t = 0.1 * i) {
    DetectionFrame f = frame(t, {person(5.0, 0.0), person(b.x(), b.y())});
    f.origin = origin;
    a_id = ids(tracker.update(f, nullptr)).at(0);
  }
  ObstacleFrame out;
  for (int i = 5; 0.1 * (i - 4) < unseen + 1e-6; ++i) {
    DetectionFrame f = frame(0.1 * i, {person(b.x(), b.y())});
    f.origin = origin;
    out = tracker.update(f, nullptr);
  }
  const std::vector<int> shown = ids(out);
  return std::find(shown.begin(), shown.end(), a_id) != shown.end();
}

TEST(TrackingCoast, APersonInPlainViewIsReportedLongerThanAHiddenOne) {
  const Eigen::Vector3d sensor = Eigen::Vector3d::Zero();
  const Eigen::Vector2d in_front(2.5, 0.0), aside(2.5, 2.0);
  // The short rule (0.2 s) reports A either way.
  EXPECT_TRUE(reportedAfter(0.2, in_front, sensor));
  EXPECT_TRUE(reportedAfter(0.2, aside, sensor));
  // At 0.4 s only in plain view; B in front hides A.
  EXPECT_TRUE(reportedAfter(0.4, aside, sensor));
  EXPECT_FALSE(reportedAfter(0.4, in_front, sensor));
  // Past coast_output_in_view_s not at all.
  EXPECT_FALSE(reportedAfter(0.8, aside, sensor));
  // Seen from elsewhere (sensor at (2.5, 4): B is no longer in front of A).
  EXPECT_TRUE(reportedAfter(0.4, in_front, Eigen::Vector3d(2.5, 4.0, 0.0)));
  // Off (0) the short rule alone.
  TrackerConfig off = inViewConfig();
  off.coast_output_in_view_s = 0.0;
  EXPECT_FALSE(reportedAfter(0.4, aside, sensor, off));
}

TEST(TrackingCoast, AnUnknownOriginKeepsTheShortRule) {
  const Eigen::Vector3d unknown =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(reportedAfter(0.2, Eigen::Vector2d(2.5, 2.0), unknown));
  EXPECT_FALSE(reportedAfter(0.4, Eigen::Vector2d(2.5, 2.0), unknown));
}

TEST(TrackingCoast, ASureBoxConfirmsItsTrackAtOnce) {
  TrackerConfig config;
  config.confirm_hits = 3;
  config.confirm_score = 0.6;
  Tracker tracker(config);
  // Score 0.9: reported from its first box; 0.55 (above high_score, so it starts a track):
  // only once seen three times.
  EXPECT_EQ(ids(tracker.update(frame(0.0, {person(0, 0, 0.9), person(4, 4, 0.55)}), nullptr)),
            std::vector<int>{1});
  EXPECT_EQ(ids(tracker.update(frame(0.1, {person(0, 0, 0.9), person(4, 4, 0.55)}), nullptr)),
            std::vector<int>{1});
  EXPECT_EQ(ids(tracker.update(frame(0.2, {person(0, 0, 0.9), person(4, 4, 0.55)}), nullptr)),
            (std::vector<int>{1, 2}));
  config.confirm_score = 0.0;  // off: three boxes for every track
  Tracker plain(config);
  EXPECT_TRUE(ids(plain.update(frame(0.0, {person(0, 0, 0.9)}), nullptr)).empty());
}

TEST(KalmanRangeNoise, AnObservationWithMoreNoiseMovesTheStateLess) {
  const KalmanConfig config;
  KalmanFilter near(config, Eigen::Vector3d::Zero()), far(config, Eigen::Vector3d::Zero());
  KalmanObservation z;
  z.position = Eigen::Vector3d(0.3, 0.0, 0.0);
  near.update(z);
  z.noise_scale = 9.0;
  far.update(z);
  EXPECT_GT(near.position().x(), 0.0);
  EXPECT_LT(far.position().x(), 0.8 * near.position().x());
  z.noise_scale = std::numeric_limits<double>::quiet_NaN();  // ignored: scale 1
  KalmanFilter nan_scale(config, Eigen::Vector3d::Zero());
  nan_scale.update(z);
  EXPECT_DOUBLE_EQ(nan_scale.position().x(), near.position().x());
}

// Two still people, at 1 m and 20 m from the sensor, both jump 0.3 m sideways in one
// frame: with range_noise_per_m the far track follows less of the jump; without, the same.
double followed(double range, double range_noise_per_m) {
  KalmanConfig kalman;
  kalman.range_noise_per_m = range_noise_per_m;
  Tracker tracker(TrackerConfig{}, AssociationConfig{}, kalman);
  for (int i = 0; i < 10; ++i) tracker.update(frame(0.1 * i, {person(range, 0.0)}), nullptr);
  const ObstacleFrame out = tracker.update(frame(1.0, {person(range, 0.3)}), nullptr);
  return out.obstacles.at(0).box.center.y();
}

TEST(KalmanRangeNoise, AFarTrackFollowsAJumpLessThanANearOne) {
  EXPECT_NEAR(followed(1.0, 0.0), followed(20.0, 0.0), 1e-9);
  EXPECT_LT(followed(20.0, 0.25), 0.5 * followed(1.0, 0.25));
  EXPECT_GT(followed(20.0, 0.25), 0.0);
}

// A person walking at 1 m/s along x, seen with confident boxes at 0.0-0.4 s.
Tracker walkingTrack(const TrackerConfig& config) {
  Tracker tracker(config);
  for (int i = 0; i < 5; ++i) tracker.update(frame(0.1 * i, {person(0.1 * i, 0.0)}), nullptr);
  return tracker;
}

TEST(LowScoreStage, ACoastingTrackTakesAnUnsureBoxOnItsPrediction) {
  TrackerConfig config;
  config.low_score_coast_s = 1.0;
  config.low_score_gate = 0.5;
  for (const bool enabled : {false, true}) {
    Tracker tracker = walkingTrack(enabled ? config : TrackerConfig{});
    const int id = tracker.tracks().at(0).id();
    tracker.update(frame(0.5, {}), nullptr);  // missed once: coasting
    tracker.update(frame(0.6, {person(0.6, 0.0, 0.3)}), nullptr);
    ASSERT_EQ(tracker.tracks().size(), 1u) << "an unsure box starts no track";
    EXPECT_EQ(tracker.tracks()[0].id(), id);
    EXPECT_EQ(tracker.tracks()[0].missed(), enabled ? 0 : 2) << "enabled " << enabled;
  }
}

TEST(LowScoreStage, AnUnsureBoxOutsideTheGateIsNotTaken) {
  TrackerConfig config;
  config.low_score_coast_s = 1.0;
  config.low_score_gate = 0.5;
  // 0.7 m off the prediction: inside the box gate (1 m) but not the low-score gate, both
  // for a track seen last frame and for one coasting.
  for (const double gate : {0.0, 0.5}) {
    config.low_score_gate = gate;
    Tracker seen = walkingTrack(config);
    seen.update(frame(0.5, {person(0.5, 0.7, 0.3)}), nullptr);
    EXPECT_EQ(seen.tracks().at(0).missed(), gate > 0.0 ? 1 : 0) << "gate " << gate;
  }
  Tracker coasting = walkingTrack(config);
  coasting.update(frame(0.5, {}), nullptr);
  coasting.update(frame(0.6, {person(0.6, 0.7, 0.3)}), nullptr);
  EXPECT_EQ(coasting.tracks().at(0).missed(), 2);
  // Unseen longer than low_score_coast_s, even a box on the prediction is not taken.
  config.low_score_coast_s = 0.15;
  Tracker lost = walkingTrack(config);
  lost.update(frame(0.5, {}), nullptr);
  lost.update(frame(0.6, {}), nullptr);
  lost.update(frame(0.7, {person(0.7, 0.0, 0.3)}), nullptr);
  EXPECT_EQ(lost.tracks().at(0).missed(), 3);
}

}  // namespace
}  // namespace lvdot
