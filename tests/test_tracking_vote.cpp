// Dynamic identification's votes in time: rise, hold, fall, person confirmation and decay.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lvdot/tracking/dynamic_classifier.hpp"

using namespace lvdot;

TEST(TrackingDynamicVote, FramesNeededHandComputed) {
  EXPECT_EQ(framesNeeded(0.6, 0.5, 0.1), 3);       // 3 of 5 at 10 Hz
  EXPECT_EQ(framesNeeded(0.6, 0.5, 0.05), 6);      // 6 of 10 at 20 Hz
  EXPECT_EQ(framesNeeded(0.6, 0.5, 1.0 / 30), 9);  // 9 of 15 at 30 Hz
  EXPECT_EQ(framesNeeded(0.6, 0.5, 1.0 / 15), 5);  // 4.5 of 7.5 at 15 Hz: 5
  EXPECT_EQ(framesNeeded(1.0 / 3, 3.0, 0.1), 10);  // 10 of 30
  EXPECT_EQ(framesNeeded(0.4, 0.5, 0.1), 2);       // 2 of 5
  EXPECT_EQ(framesNeeded(0.6, 0.5, 0.098), 3);     // jittered periods: still 3
  EXPECT_EQ(framesNeeded(0.6, 0.5, 0.102), 3);
  EXPECT_EQ(framesNeeded(0.0, 0.5, 0.1), 1);        // never fewer than one
  EXPECT_GT(framesNeeded(0.6, 0.5, 0.0), 1000000);  // unknown rate: never enough
  EXPECT_GT(framesNeeded(0.6, 0.5, 1e-300), 1000000);
}

namespace {

// Votes at 10 Hz: frame f at 0.1 f.
struct TenHertz {
  DynamicConfig cfg;
  DynamicState s;
  int f = 0;
  void operator()(bool candidate, bool person) { vote(s, 0.1 * f++, 0.1, candidate, person, cfg); }
};

}  // namespace

TEST(TrackingDynamicVote, RiseHoldAndFall) {
  TenHertz v;  // 0.6 of 0.5 s to rise (3 of 5 frames), 1.5 s (15 frames) to fall
  v(true, false);
  v(false, false);
  v(true, false);
  EXPECT_FALSE(v.s.dynamic);  // 2 of 3
  v(true, false);
  EXPECT_TRUE(v.s.dynamic);  // 3 of the last 4
  for (int i = 0; i < 14; ++i) {
    v(false, false);
    EXPECT_TRUE(v.s.dynamic) << i;
  }
  v(false, false);  // the last candidate frame is 1.5 s old
  EXPECT_FALSE(v.s.dynamic);
  EXPECT_FALSE(v.s.person);
}

// 10 candidate frames in a row (1 s), then none: dynamic from the 3rd, held while the 10
// candidates are 10 of the 30 frames of the force window (to frame 29; hold_s alone would
// end at frame 23), then static for good — one fall, no label every other frame.
TEST(TrackingDynamicVote, OneFallNoFlicker) {
  TenHertz v;
  for (int f = 0; f < 60; ++f) {
    v(f < 10, false);
    EXPECT_EQ(v.s.dynamic, f >= 2 && f < 30) << f;
  }
}

// Candidacy every 3rd frame never gives 3 of 5, but the 10th candidate (frame 27) gives
// 10 of the 30 frames of the last 3 s: the force-dynamic rule.
TEST(TrackingDynamicVote, ForceDynamicOnFlickeringCandidacy) {
  TenHertz v;
  for (int f = 0; f < 27; ++f) {
    v(f % 3 == 0, false);
    EXPECT_FALSE(v.s.dynamic) << f;
  }
  v(true, false);  // frame 27
  EXPECT_TRUE(v.s.dynamic);
}

// A poster: two 2D matches (frames 0 and 2) make it a person, dynamic; it stays one for
// person_hold_s = 2 s after the last match (to frame 22), then motion decides again: it
// does not move, so it is static.
TEST(TrackingDynamicVote, PersonOnTheSecondMatchHeldThenReleased) {
  TenHertz v;  // person_fraction 0.4 of person_window_s 0.5: 2 of 5 frames
  v(false, true);
  EXPECT_FALSE(v.s.dynamic || v.s.person);  // one match may be a spurious 2D box
  v(false, false);
  v(false, true);
  EXPECT_TRUE(v.s.dynamic);
  EXPECT_TRUE(v.s.person);
  for (int f = 3; f <= 22; ++f) {
    v(false, false);
    EXPECT_TRUE(v.s.dynamic && v.s.person) << f;
  }
  v(false, false);  // frame 23: 2.1 s after the last match
  EXPECT_FALSE(v.s.person);
  EXPECT_FALSE(v.s.dynamic);
  // A moving track keeps its motion label when the person label lapses.
  TenHertz w;
  for (int f = 0; f < 40; ++f) w(f >= 2, f < 3);
  EXPECT_FALSE(w.s.person);
  EXPECT_TRUE(w.s.dynamic);
}

TEST(TrackingDynamicVote, PersonMatchesTooFarApartDoNotConfirm) {
  TenHertz v;
  for (int i = 0; i < 30; ++i) v(false, i % 5 == 0);  // one match per 5 frames
  EXPECT_FALSE(v.s.person || v.s.dynamic);
}

// The same candidacy and 2D matches in time — moving during [1.0, 2.0) s, matched by
// person boxes during [4.0, 4.3) s — sampled at 10, 20 and 30 Hz. At 10 Hz, by hand:
// dynamic at 1.2 (3 candidates), static at 4.0 (the force vote, 10 candidates in the 30
// frames of 3 s, holds to 3.9), a person from 4.1 (2 matches) to 6.2 (2 s after 4.2). A
// frame speaks for the interval since the one before it, so a 10 Hz frame claims 0.1 s
// where a 30 Hz one claims 0.033: at the faster rates every change comes up to one 10 Hz
// frame later, never earlier and never more. Frame counts (3 of 5, 15 frames, 2 of 5)
// would rise at 30 Hz after 0.067 s and fall after 0.5 s.
TEST(TrackingDynamicVote, SameLabelsInTimeAt10And20And30Hz) {
  struct Change {
    double dynamic_on = -1, dynamic_off = -1, person_on = -1, person_off = -1;
  };
  auto run = [](int rate, std::vector<bool>* at_tenths) {
    const DynamicConfig cfg;
    DynamicState s;
    Change c;
    bool was_dynamic = false, was_person = false;
    for (int k = 0; k <= 8 * rate; ++k) {
      const double t = static_cast<double>(k) / rate;
      const bool moving = k >= rate && k < 2 * rate;                 // [1.0, 2.0) s
      const bool match = 10 * k >= 40 * rate && 10 * k < 43 * rate;  // [4.0, 4.3) s
      vote(s, t, 1.0 / rate, moving, match, cfg);
      if (s.dynamic && !was_dynamic && c.dynamic_on < 0) c.dynamic_on = t;
      if (!s.dynamic && was_dynamic && c.dynamic_off < 0) c.dynamic_off = t;
      if (s.person && !was_person) c.person_on = t;
      if (!s.person && was_person) c.person_off = t;
      was_dynamic = s.dynamic;
      was_person = s.person;
      if ((k * 10) % rate == 0) at_tenths->push_back(s.dynamic);
    }
    return c;
  };
  std::vector<bool> ten, twenty, thirty;
  const Change c10 = run(10, &ten);
  EXPECT_NEAR(c10.dynamic_on, 1.2, 1e-9);
  EXPECT_NEAR(c10.dynamic_off, 4.0, 1e-9);
  EXPECT_NEAR(c10.person_on, 4.1, 1e-9);
  EXPECT_NEAR(c10.person_off, 6.3, 1e-9);  // still a person at 6.2
  for (auto [rate, tenths] : {std::pair{20, &twenty}, std::pair{30, &thirty}}) {
    const Change c = run(rate, tenths);
    for (auto [a, b] :
         {std::pair{c.dynamic_on, c10.dynamic_on}, std::pair{c.dynamic_off, c10.dynamic_off},
          std::pair{c.person_on, c10.person_on}, std::pair{c.person_off, c10.person_off}}) {
      EXPECT_GE(a, b - 1e-9) << rate << " Hz";
      EXPECT_LE(a, b + 0.1 + 1e-9) << rate << " Hz";
    }
    // The person label lapses at 6.3 s at every rate (the last match was 0.1 s apart).
    EXPECT_NEAR(c.person_off, 6.3, 1e-9) << rate << " Hz";
    ASSERT_EQ(tenths->size(), ten.size());
    int differ = 0;
    for (std::size_t i = 0; i < ten.size(); ++i) differ += (*tenths)[i] != ten[i];
    EXPECT_LE(differ, 4) << rate << " Hz: at most one 10 Hz instant for each of the 4 changes";
  }
}

TEST(TrackingDynamicVote, CandidateNeedsSpeedAndDisplacement) {
  const DynamicConfig cfg;
  EXPECT_TRUE(isCandidate(1.0, 0.6, 2, cfg));
  EXPECT_FALSE(isCandidate(1.0, 0.4, 2, cfg));  // points not displaced
  // At 0.5 m/s a 0.5 m body moves half its width in reference_age_s 0.5 s: half of its
  // points can be displaced, and half of the majority is asked.
  EXPECT_DOUBLE_EQ(expectedDisplaced(0.5, cfg), 0.5);
  EXPECT_DOUBLE_EQ(expectedDisplaced(3.0, cfg), 1.0);
  EXPECT_TRUE(isCandidate(0.5, 0.3, 2, cfg));
  EXPECT_FALSE(isCandidate(0.5, 0.2, 2, cfg));
  DynamicConfig fixed = cfg;
  fixed.body_width = 0.0;  // the fixed majority at every speed
  EXPECT_FALSE(isCandidate(0.5, 0.4, 2, fixed));
  EXPECT_TRUE(isCandidate(0.5, 0.6, 2, fixed));
  EXPECT_FALSE(isCandidate(0.15, 0.9, 2, cfg));         // too slow
  EXPECT_FALSE(isCandidate(0.5, 0.9, 1, cfg));          // no velocity observation yet
  EXPECT_TRUE(isCandidate(0.5, std::nullopt, 2, cfg));  // no cloud: speed alone
  EXPECT_FALSE(isCandidate(std::numeric_limits<double>::quiet_NaN(), 0.9, 5, cfg));
}
