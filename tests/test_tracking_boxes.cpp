// The tracker on another detector's boxes (det3d.jsonl): no points, scores and classes.
// Box-only association, the two score stages, confirmation and birth clearance.
#include <gtest/gtest.h>

#include <cmath>

#include "lvdot/tracking/association.hpp"
#include "lvdot/tracking/baseline_tracker.hpp"
#include "lvdot/tracking/tracker.hpp"
#include "tracking_box_frames.hpp"

namespace lvdot {
namespace {

TEST(TrackingBoxes, BoxGateIsInMetresAndGrowsWhileUnseen) {
  const AssociationConfig config;  // 1 m, +1 m/s unseen, at most 2 m
  TrackCandidate track;
  track.expected.center = Eigen::Vector3d(0, 0, 0.85);
  track.expected.size = Eigen::Vector3d(0.5, 0.5, 1.7);
  FeatureInput near = track.expected, far = track.expected;
  near.center.x() = 0.9;
  far.center.x() = 1.5;
  EXPECT_LT(boxCost(config, track, near), 1.0);
  EXPECT_EQ(boxCost(config, track, far), kForbidden);
  track.unseen_seconds = 0.6;  // gate 1.6 m
  EXPECT_LT(boxCost(config, track, far), 1.0);
  track.unseen_seconds = 10.0;  // capped at 2 m
  far.center.x() = 2.1;
  EXPECT_EQ(boxCost(config, track, far), kForbidden);
  near.size *= 2.0;  // a box twice the size costs more than the same box
  EXPECT_GT(boxCost(config, track, near), boxCost(config, track, track.expected) + 0.2);
}

TEST(TrackingBoxes, LowScoreBoxesKeepATrackButStartNone) {
  Tracker tracker;
  int id = 0;
  for (int i = 0; i < 3; ++i)
    id = ids(tracker.update(frame(0.1 * i, {person(0.1 * i, 0)}), nullptr)).at(0);
  // Unsure for two frames (0.3): the track goes on with the same id; the clutter box at
  // (5, 5), as unsure, starts nothing.
  for (int i = 3; i < 5; ++i) {
    const ObstacleFrame out =
        tracker.update(frame(0.1 * i, {person(0.1 * i, 0, 0.3), person(5, 5, 0.3)}), nullptr);
    EXPECT_EQ(ids(out), std::vector<int>{id}) << "frame " << i;
  }
  EXPECT_EQ(tracker.tracks().size(), 1u);
  // Below low_score (0.1) a box is not used at all: the track coasts.
  tracker.update(frame(0.5, {person(0.5, 0, 0.05)}), nullptr);
  EXPECT_EQ(tracker.tracks().at(0).missed(), 1);
}

TEST(TrackingBoxes, ClassesDoNotMatchEachOther) {
  Tracker tracker;
  const int id = ids(tracker.update(frame(0.0, {person(0, 0)}), nullptr)).at(0);
  const ObstacleFrame out = tracker.update(frame(0.1, {person(0.05, 0, 0.9, "car")}), nullptr);
  ASSERT_EQ(tracker.tracks().size(), 2u);  // the car box is a new track, the person coasts
  EXPECT_EQ(tracker.tracks()[0].id(), id);
  EXPECT_EQ(tracker.tracks()[0].missed(), 1);
  EXPECT_NE(ids(out).back(), id);
}

TEST(TrackingBoxes, BirthClearanceStopsDuplicatesAndConfirmHitsHidesNewTracks) {
  TrackerConfig config;
  config.birth_clearance = 0.6;
  config.confirm_hits = 3;
  Tracker tracker(config);
  for (int i = 0; i < 5; ++i) {
    // A duplicate 0.3 m off the person, every frame: never a second track.
    const ObstacleFrame out = tracker.update(
        frame(0.1 * i, {person(0.1 * i, 0), person(0.1 * i + 0.3, 0, 0.7)}), nullptr);
    EXPECT_EQ(out.obstacles.size(), i < 2 ? 0u : 1u) << "frame " << i;  // after 3 hits
  }
  EXPECT_EQ(tracker.tracks().size(), 1u);
  // Without the clearance the duplicate starts a track of its own.
  Tracker loose;
  loose.update(frame(0.0, {person(0, 0)}), nullptr);
  loose.update(frame(0.1, {person(0.1, 0), person(0.4, 0, 0.7)}), nullptr);
  EXPECT_EQ(loose.tracks().size(), 2u);
}

TEST(TrackingBoxes, NonFiniteScoreIsNotTracked) {
  Tracker tracker;
  const ObstacleFrame out =
      tracker.update(frame(0.0, {person(0, 0, std::numeric_limits<double>::quiet_NaN())}), nullptr);
  EXPECT_TRUE(out.obstacles.empty());
  EXPECT_TRUE(tracker.tracks().empty());
}

}  // namespace
}  // namespace lvdot

namespace lvdot {
namespace {

TEST(TrackingBoxes, MeanScoreGateReportsOnlyConfidentTracks) {
  TrackerConfig config;
  config.min_mean_score = 0.6;
  Tracker tracker(config);
  // A confident person and a box that scores 0.55 each frame: only the person is shown.
  for (int i = 0; i < 4; ++i) {
    const ObstacleFrame out =
        tracker.update(frame(0.1 * i, {person(0.1 * i, 0), person(4, 4, 0.55)}), nullptr);
    ASSERT_EQ(out.obstacles.size(), 1u) << "frame " << i;
    EXPECT_LT(out.obstacles[0].box.center.x(), 1.0);
  }
  EXPECT_EQ(tracker.tracks().size(), 2u);  // the unsure one is tracked, not reported
}

// AB3DMOT as a baseline: one id along a walk, reported from the third detection (after
// the first frames), gone after max_age = 2 missed frames.
TEST(BaselineTracker, Ab3dmotBirthAndDeath) {
  BaselineTracker tracker;
  std::vector<ObstacleFrame> out;
  for (int i = 0; i < 8; ++i) out.push_back(tracker.update(frame(0.1 * i, {person(0.1 * i, 0)})));
  for (int i = 0; i < 8; ++i) {
    ASSERT_EQ(out[i].obstacles.size(), 1u) << "frame " << i;  // first min_hits frames shown
    EXPECT_EQ(out[i].obstacles[0].id, 1);
  }
  EXPECT_NEAR(out.back().obstacles[0].velocity.x(), 1.0, 0.3);
  // A newcomer later is not shown until its third hit.
  const ObstacleFrame one = tracker.update(frame(0.8, {person(0.8, 0), person(5, 5)}));
  EXPECT_EQ(one.obstacles.size(), 1u);
  tracker.update(frame(0.9, {person(0.9, 0), person(5, 5)}));
  EXPECT_EQ(tracker.update(frame(1.0, {person(1.0, 0), person(5, 5)})).obstacles.size(), 2u);
  // Missed three frames: the walker's track dies, the box that comes back is a new id.
  for (int i = 0; i < 3; ++i) tracker.update(frame(1.1 + 0.1 * i, {person(5, 5)}));
  const ObstacleFrame back = tracker.update(frame(1.4, {person(1.4, 0), person(5, 5)}));
  for (const Obstacle& o : back.obstacles) EXPECT_NE(o.id, 1);
}

}  // namespace
}  // namespace lvdot

namespace lvdot {
namespace {

// Two tracks that come to follow one person (a duplicate box kept the second alive) are
// merged: the one matched this frame stays, with its id.
TEST(TrackingBoxes, MergeDistanceDropsTheDuplicateTrack) {
  const auto run = [](double merge_distance) {
    TrackerConfig config;
    config.merge_distance = merge_distance;
    config.max_coast_seconds = 2.0;
    Tracker tracker(config);
    // Two boxes 0.8 m apart start two tracks; the second one's box then comes within 0.2 m
    // of the first, and from frame 6 on only the first box is detected.
    for (int i = 0; i < 12; ++i) {
      std::vector<Detection> boxes{person(0.05 * i, 0)};
      if (i < 6) boxes.push_back(person(0.05 * i, 0.8 - 0.12 * i));
      tracker.update(frame(0.1 * i, boxes), nullptr);
    }
    return tracker.tracks();
  };
  const std::vector<Track> merged = run(0.3);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(merged[0].id(), 1);    // the track matched every frame
  EXPECT_EQ(run(0.0).size(), 2u);  // without: the duplicate coasts beside the person
}

// A person hidden longer than the coast time keeps their id when seen again where their
// track's prediction says, if lost tracks are kept (reid_seconds).
TEST(TrackingBoxes, LostTrackIsRevivedWithItsId) {
  const auto idAfterGap = [](double reid_seconds, double reappear_x) {
    TrackerConfig config;
    config.max_coast_seconds = 1.0;
    config.reid_seconds = reid_seconds;
    Tracker tracker(config);
    for (int i = 0; i < 10; ++i)  // walking along x at 0.5 m/s
      tracker.update(frame(0.1 * i, {person(0.05 * i, 0)}), nullptr);
    for (int i = 10; i < 30; ++i) tracker.update(frame(0.1 * i, {}), nullptr);  // 2 s hidden
    const ObstacleFrame out = tracker.update(frame(3.0, {person(reappear_x, 0)}), nullptr);
    return out.obstacles.empty() ? -1 : out.obstacles[0].id;
  };
  EXPECT_EQ(idAfterGap(3.0, 1.5), 1);   // 0.45 m + 2.1 s × 0.5 m/s: where it was heading
  EXPECT_EQ(idAfterGap(0.0, 1.5), 2);   // without: a new track
  EXPECT_EQ(idAfterGap(3.0, -4.0), 2);  // far from the prediction: a new person
}

// A second, weaker box 0.3 m off the person: with nms_distance it is dropped before
// matching, so it neither starts a track nor is matched; without, it starts its own.
TEST(TrackingBoxes, NmsDistanceDropsTheWeakerDuplicateBox) {
  const auto tracksAfter = [](double nms_distance) {
    TrackerConfig config;
    config.nms_distance = nms_distance;
    Tracker tracker(config);
    for (int i = 0; i < 5; ++i)
      tracker.update(frame(0.1 * i, {person(0.6, 0.3, 0.6), person(0.6, 0, 0.9)}), nullptr);
    return tracker.tracks();
  };
  const std::vector<Track> suppressed = tracksAfter(0.45);
  ASSERT_EQ(suppressed.size(), 1u);
  EXPECT_NEAR(suppressed[0].position().y(), 0.0, 1e-9);  // the better-scoring box's
  EXPECT_EQ(tracksAfter(0.0).size(), 2u);
  EXPECT_EQ(tracksAfter(0.25).size(), 2u);  // 0.3 m apart: two people at this distance
}

TEST(TrackingBoxes, NmsDistanceKeepsBoxesOfAnotherClass) {
  TrackerConfig config;
  config.nms_distance = 0.45;
  Tracker tracker(config);
  tracker.update(frame(0.0, {person(0, 0.3, 0.6, "cart"), person(0, 0, 0.9)}), nullptr);
  EXPECT_EQ(tracker.tracks().size(), 2u);
}

// A young duplicate track wins the assignment of the person's box (its prediction is
// nearer): the box is handed to the established track beside it, which keeps its id, and
// the young one is merged away. Before the hand-over the established track was dropped.
TEST(TrackingBoxes, MergeHandsTheBoxToTheEstablishedTrack) {
  TrackerConfig config;
  config.merge_distance = 0.5;
  Tracker tracker(config);
  for (int i = 0; i < 10; ++i) tracker.update(frame(0.1 * i, {person(0, 0)}), nullptr);
  tracker.update(frame(1.0, {person(0, 0), person(0.55, 0)}), nullptr);  // a duplicate, born
  ASSERT_EQ(tracker.tracks().size(), 2u);
  std::vector<int> out;
  for (int i = 11; i < 14; ++i)
    out = ids(tracker.update(frame(0.1 * i, {person(0.4, 0)}), nullptr));
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id(), 1);
  EXPECT_EQ(out, std::vector<int>{1});
}

// An unseen track whose prediction walked on while its person stopped: the box beside
// where it was last seen is inside the gate with box_gate_from_last_seen, not without.
TEST(TrackingBoxes, BoxGateFromLastSeenCoversAPersonWhoStopped) {
  AssociationConfig config;  // gate 1 m + 1 m/s unseen
  TrackCandidate track;
  track.expected.center = Eigen::Vector3d(2.0, 0, 0.85);  // predicted: walked on 2 m in 1 s
  track.expected.size = Eigen::Vector3d(0.5, 0.5, 1.7);
  track.last_seen = Eigen::Vector3d(0, 0, 0.85);
  track.unseen_seconds = 0.5;  // gate 1.5 m
  FeatureInput stopped = track.expected;
  stopped.center = Eigen::Vector3d(0.1, 0.2, 0.85);
  EXPECT_EQ(boxCost(config, track, stopped), kForbidden);
  config.box_gate_from_last_seen = true;
  EXPECT_LT(boxCost(config, track, stopped), 0.1);
  FeatureInput aside = stopped;  // 1.6 m beside the path: outside either way
  aside.center.y() = 1.6;
  EXPECT_EQ(boxCost(config, track, aside), kForbidden);
  track.last_seen = Eigen::Vector3d::Constant(std::nan(""));  // unknown: the prediction alone
  EXPECT_EQ(boxCost(config, track, stopped), kForbidden);
}

TEST(TrackingBoxes, UnmatchedCostStopsTwoTracksTradingPeople) {
  // Person A's track predicted at (0, 0), person B's 0.8 m behind at (0, 0.8); B is missed
  // this frame, A's box is on A and a newly seen person stands 0.75 m aside at (0.75, 0). The
  // most pairs give B's track A's box and A's track the new person (each 0.75-0.8 m off);
  // weighing each pair against leaving a track and a box out keeps A on A.
  AssociationConfig config;
  config.box_gate = 0.8;
  auto candidate = [](double x, double y) {
    TrackCandidate t;
    t.expected.center = Eigen::Vector3d(x, y, 0.85);
    t.expected.size = Eigen::Vector3d(0.5, 0.5, 1.7);
    return t;
  };
  const std::vector<TrackCandidate> tracks{candidate(0, 0), candidate(0, 0.8)};
  std::vector<FeatureInput> boxes{tracks[0].expected, tracks[0].expected};
  boxes[0].center.y() = 0.05;  // A's box
  boxes[1].center.x() = 0.75;  // the new person's
  const auto most = associate(config, tracks, boxes, 0.1);
  ASSERT_EQ(most.size(), 2u);
  EXPECT_EQ(most[0], std::make_pair(0, 1));  // A's track on the new person
  config.unmatched_cost = 1.2;
  const auto weighed = associate(config, tracks, boxes, 0.1);
  ASSERT_EQ(weighed.size(), 1u);
  EXPECT_EQ(weighed[0], std::make_pair(0, 0));
}

TEST(TrackingBoxes, UnseenWeightPrefersTheTrackSeenJustNow) {
  // One box between two tracks: one seen last frame, 0.3 m off; one unseen for 0.5 s (its
  // gate 1.5 m), 0.1 m off. Relative to their gates the unseen one is nearer; weighing in
  // its wider spread gives the box to the track seen just now.
  AssociationConfig config;  // gate 1 m + 1 m/s unseen
  TrackCandidate seen, unseen;
  seen.expected.center = Eigen::Vector3d(0.3, 0, 0.85);
  seen.expected.size = Eigen::Vector3d(0.5, 0.5, 1.7);
  unseen.expected = seen.expected;
  unseen.expected.center.x() = -0.1;
  unseen.unseen_seconds = 0.5;
  FeatureInput box = seen.expected;
  box.center.x() = 0.0;
  const std::vector<TrackCandidate> tracks{seen, unseen};
  const auto plain = associate(config, tracks, {box}, 0.1);
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_EQ(plain[0].first, 1);
  config.box_unseen_weight = 0.25;
  EXPECT_NEAR(boxCost(config, unseen, box), (0.1 / 1.5) * (0.1 / 1.5) + 0.5 * std::log(1.5), 1e-12);
  EXPECT_DOUBLE_EQ(boxCost(config, seen, box), 0.09);  // no spread term when just seen
  const auto weighed = associate(config, tracks, {box}, 0.1);
  ASSERT_EQ(weighed.size(), 1u);
  EXPECT_EQ(weighed[0].first, 0);
}

// A cart's box (0.9 m tall) is not a person's (1.7 m): outside the height gate wherever it
// lies, as a footprint without yaw changes with the cart's heading and its height does not.
TEST(TrackingBoxes, HeightGateKeepsACartFromAPersonsTrack) {
  AssociationConfig config;
  TrackCandidate track;
  track.expected.center = Eigen::Vector3d(0, 0, 0.85);
  track.expected.size = Eigen::Vector3d(0.5, 0.5, 1.7);
  FeatureInput cart{Eigen::Vector3d(0.3, 0, 0.45), Eigen::Vector3d(1.0, 0.6, 0.9), 0.0, {}, ""};
  EXPECT_LT(boxCost(config, track, cart), kForbidden);  // no gate by default
  config.box_max_height_change = 0.35;                  // 0.8 / 1.7 = 0.47 is too much
  EXPECT_EQ(boxCost(config, track, cart), kForbidden);
  FeatureInput shorter = track.expected;  // a person seen 1.3 m tall: 0.24, kept
  shorter.size.z() = 1.3;
  EXPECT_LT(boxCost(config, track, shorter), kForbidden);
}

// A pusher hidden behind a cart: their established track coasts next to the cart's box. The
// hand-over to an established track obeys the association's gates, so the cart keeps its own
// track; before, the box went to the pusher's track (and the cart's was merged away).
TEST(TrackingBoxes, HandOverObeysTheHeightGate) {
  TrackerConfig config;
  config.merge_distance = 0.5;
  AssociationConfig association;
  association.box_max_height_change = 0.35;
  Tracker tracker(config, association);
  auto cart = [](double x) {
    Detection d = person(x, 0);
    d.box = d.visible = Box3{Eigen::Vector3d(x, 0, 0.45), Eigen::Vector3d(0.6, 0.6, 0.9)};
    return d;
  };
  for (int i = 0; i < 10; ++i) tracker.update(frame(0.1 * i, {person(0, 0)}), nullptr);
  tracker.update(frame(1.0, {person(0, 0), cart(0.8)}), nullptr);
  ASSERT_EQ(tracker.tracks().size(), 2u);
  const int pusher = tracker.tracks()[0].id(), cart_id = tracker.tracks()[1].id();
  for (int i = 11; i < 14; ++i) {
    const ObstacleFrame out =
        tracker.update(frame(0.1 * i, {cart(0.8 - 0.15 * (i - 10))}), nullptr);
    for (const Obstacle& o : out.obstacles) {
      if (std::abs(o.box.center.x() - (0.8 - 0.15 * (i - 10))) >= 0.2) continue;
      EXPECT_EQ(o.id, cart_id) << "frame " << i << ", the pusher's track is " << pusher;
    }
  }
}

// A walker hidden behind a person standing still: their coasting track passes the standing
// person's within merge_distance. It is no duplicate (unseen for 0.6 s by then), so with
// merge_max_unseen_s it survives to be matched again; without, it was merged away.
TEST(TrackingBoxes, MergeSparesATrackUnseenForLong) {
  auto run = [](double max_unseen) {
    TrackerConfig config;
    config.merge_distance = 0.3;
    config.merge_max_unseen_s = max_unseen;
    config.max_coast_seconds = 2.0;  // coasts through the 1 s hidden
    Tracker tracker(config);
    for (int i = 0; i < 20; ++i) {
      std::vector<Detection> boxes{person(0, 0)};
      if (i < 10) boxes.push_back(person(2.0 - 0.1 * i, 0.05));  // walks at 1 m/s, then hidden
      tracker.update(frame(0.1 * i, boxes), nullptr);
    }
    return tracker.tracks().size();
  };
  EXPECT_EQ(run(0.0), 1u);
  EXPECT_EQ(run(0.4), 2u);
}

}  // namespace
}  // namespace lvdot
