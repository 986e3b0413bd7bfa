// Stage timings: exact figures up to the sample bound, a bounded, evenly spaced record past it.
#include <gtest/gtest.h>

#include "lvdot/core/timing.hpp"

using namespace lvdot;

TEST(StageTimings, ExactUpToTheBound) {
  StageTimings t(1000);
  for (int i = 1; i <= 101; ++i) t.add("detect", i);
  const TimingSummary s = t.summary("detect");
  EXPECT_EQ(s.count, 101u);
  EXPECT_DOUBLE_EQ(s.mean_ms, 51.0);
  EXPECT_DOUBLE_EQ(s.median_ms, 51.0);
  EXPECT_DOUBLE_EQ(s.p95_ms, 96.0);
  EXPECT_EQ(t.kept("detect"), 101u);
  EXPECT_EQ(t.summary("other").count, 0u);
}

// A node running for days: the record stays within its bound, the count is exact and the
// quantiles are those of an evenly spaced subsample of the whole run.
TEST(StageTimings, BoundedPastTheBound) {
  StageTimings t(64);
  for (int i = 0; i < 10000; ++i) t.add("callback", i);
  EXPECT_LE(t.kept("callback"), 64u);
  EXPECT_GE(t.kept("callback"), 32u);
  const TimingSummary s = t.summary("callback");
  EXPECT_EQ(s.count, 10000u);
  EXPECT_NEAR(s.median_ms, 4999.5, 0.02 * 10000);
  EXPECT_NEAR(s.p95_ms, 9499.0, 0.02 * 10000);
  EXPECT_NEAR(s.mean_ms, 4999.5, 0.02 * 10000);
}
