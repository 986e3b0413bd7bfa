// Unit tests of the tracking building blocks: features, Kalman filter, neighbour grid,
// association (the dynamic vote: test_tracking_vote.cpp). Expectations are computed by hand in the
// comments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lvdot/core/rng.hpp"
#include "lvdot/tracking/association.hpp"
#include "lvdot/tracking/dynamic_classifier.hpp"
#include "lvdot/tracking/features.hpp"
#include "lvdot/tracking/kalman_filter.hpp"
#include "lvdot/tracking/neighbor_grid.hpp"
#include "lvdot/tracking/track.hpp"
#include "random_fixtures.hpp"

using namespace lvdot;

namespace {

const FeatureWeights kWeights = AssociationConfig{}.feature_weights;

FeatureInput person(const Eigen::Vector3d& c) {
  return FeatureInput{c, {0.5, 0.5, 1.7}, 50.0, {0.1, 0.1, 0.4}, ""};
}

Measurement at(const Eigen::Vector3d& c) {
  return Measurement{Box3{c, {0.5, 0.5, 1.7}}, 50.0, {0.1, 0.1, 0.4}, false, 1.0, ""};
}

}  // namespace

TEST(TrackingFeatures, AnchoredCosineHandComputed) {
  const Eigen::Vector3d anchor(10, 10, 0.85);
  const Feature track = makeFeature(person(anchor), anchor, kWeights);
  EXPECT_NEAR(cosineSimilarity(track, track), 1.0, 1e-12);
  EXPECT_TRUE(track.head<3>().isZero());
  // Weighted shape S = [0.25 0.25 0.085 | 0.1 | 0.05 0.05 0.02], |S|² = 0.147625; an offset
  // of 0.1 m in x weighs 0.3: cos = |S| / sqrt(|S|² + 0.09).
  const Feature det = makeFeature(person(anchor + Eigen::Vector3d(0.1, 0, 0)), anchor, kWeights);
  EXPECT_NEAR(cosineSimilarity(track, det), std::sqrt(0.147625 / (0.147625 + 0.09)), 1e-12);
  // The same offset along y (line of sight or not) scores the same: no direction is blind.
  const Feature dety = makeFeature(person(anchor + Eigen::Vector3d(0, 0.1, 0)), anchor, kWeights);
  EXPECT_NEAR(cosineSimilarity(track, dety), cosineSimilarity(track, det), 1e-12);
  // Farther is less similar.
  const Feature far = makeFeature(person(anchor + Eigen::Vector3d(0.3, 0, 0)), anchor, kWeights);
  EXPECT_LT(cosineSimilarity(track, far), cosineSimilarity(track, det));
}

TEST(TrackingFeatures, NonFiniteAndZeroAreDefined) {
  FeatureInput bad = person({1, 2, 3});
  bad.spread = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const Feature f = makeFeature(bad, {1, 2, 3}, kWeights);
  EXPECT_TRUE(f.allFinite());
  EXPECT_EQ(cosineSimilarity(Feature::Zero(), f), 0.0);
}

TEST(TrackingKalman, PredictAndUpdateHandComputed) {
  KalmanConfig cfg;
  cfg.r_pos = 0.04;  // the reference's value, which the hand computation below uses
  KalmanFilter kf(cfg, {0, 0, 0});
  KalmanObservation z;
  z.position = {1, 0, 0};
  kf.update(z);  // K = 0.25 / (0.25 + 0.04)
  EXPECT_NEAR(kf.position().x(), 0.25 / 0.29, 1e-12);
  EXPECT_NEAR(kf.covariance()(0, 0), 0.25 - 0.25 * 0.25 / 0.29, 1e-12);
  EXPECT_NEAR(kf.velocity().x(), 0.0, 1e-12);  // P0 is diagonal: no coupling yet

  KalmanFilter f2(cfg, {0, 0, 0});
  z = KalmanObservation{};
  z.velocity = {2, 0, 0};
  z.acceleration = {0.5, 0, 0};
  z.has_velocity = z.has_acceleration = true;
  z.position = {0, 0, 0};
  f2.update(z);
  const double v = 2 * 0.25 / 0.55, a = 0.5 * 0.25 / 0.85;
  EXPECT_NEAR(f2.velocity().x(), v, 1e-12);
  EXPECT_NEAR(f2.acceleration().x(), a, 1e-12);
  const double p_vv = f2.covariance()(1, 1);
  f2.predict(0.5);  // p = v·0.5 + a·0.125, v = v + a·0.5; Q scaled by 0.5 / 0.1
  EXPECT_NEAR(f2.position().x(), v * 0.5 + a * 0.125, 1e-12);
  EXPECT_NEAR(f2.velocity().x(), v + a * 0.5, 1e-12);
  const double p_aa = 0.25 - 0.25 * 0.25 / 0.85;
  EXPECT_NEAR(f2.covariance()(1, 1), p_vv + 0.25 * p_aa + 0.05 * 5, 1e-12);
}

TEST(TrackingKalman, NonPositiveAndHugeStepsAreGuarded) {
  KalmanConfig cfg;
  KalmanFilter kf(cfg, {1, 2, 3});
  KalmanObservation z;
  z.position = {1, 2, 3};
  z.velocity = {1, 0, 0};
  z.has_velocity = true;
  kf.update(z);
  const Eigen::Vector3d p = kf.position();
  const Eigen::Matrix3d P = kf.covariance();
  kf.predict(-0.5);
  kf.predict(0.0);
  kf.predict(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(kf.position().isApprox(p));
  EXPECT_TRUE(kf.covariance().isApprox(P));
  const double vx = kf.velocity().x();
  kf.predict(1e6);  // clamped to max_dt = 1 s
  EXPECT_NEAR(kf.position().x(), p.x() + vx * 1.0, 1e-9);
  EXPECT_TRUE(kf.covariance().allFinite());
}

// Exact positions of a target at v = (1, -0.5, 0) m/s, 10 Hz: V_t from the history is exact
// from the 2nd frame and A_t = 0 from the 3rd, so the filter converges geometrically to the
// truth; after 50 frames the residual is far below 1 mm/s.
TEST(TrackingKalman, ConvergesToConstantVelocity) {
  const Eigen::Vector3d v(1.0, -0.5, 0.0), p0(2, 3, 0.85);
  Track track(1, at(p0), 0.0, KalmanConfig{}, 10);
  for (int i = 1; i <= 50; ++i) {
    track.predict(0.1, false);
    track.update(at(p0 + v * 0.1 * i), 0.1 * i);
  }
  EXPECT_NEAR((track.velocity() - v).norm(), 0.0, 1e-3);
  EXPECT_NEAR(track.acceleration().norm(), 0.0, 1e-3);
  EXPECT_NEAR((track.position() - (p0 + v * 5.0)).norm(), 0.0, 1e-3);
}

// Noisy centres (σ = 5 cm per axis). V_t over a 10-frame (1 s) baseline has σ = √2·0.05 /
// 1 s ≈ 0.07 m/s per axis. Once the history is full every per-axis estimate must lie within
// 0.15 m/s of the truth: ~2σ of a single raw V_t, which the filter only improves on by
// averaging (its error is ~0.04 m/s rms over 200 seeds, so 0.15 is ~3.5σ of the estimate).
TEST(TrackingKalman, ConvergesWithNoise) {
  Rng rng(7);
  const Eigen::Vector3d v(0.8, 0.6, 0.0), p0(0, 0, 0.85);
  auto noisy = [&](const Eigen::Vector3d& p) {
    const double dz = rng.normal(0, 0.05), dy = rng.normal(0, 0.05);  // sequenced, z first
    return at(p + Eigen::Vector3d(rng.normal(0, 0.05), dy, dz));
  };
  Track track(1, noisy(p0), 0.0, KalmanConfig{}, 10);
  for (int i = 1; i <= 80; ++i) {
    track.predict(0.1, false);
    track.update(noisy(p0 + v * 0.1 * i), 0.1 * i);
    if (i < 20) continue;
    EXPECT_LT(std::abs(track.velocity().x() - v.x()), 0.15) << "frame " << i;
    EXPECT_LT(std::abs(track.velocity().y() - v.y()), 0.15) << "frame " << i;
  }
}

// Stamps jitter between 50 and 150 ms. The velocity baselines use the real stamps, so with
// exact positions the estimate still converges to the truth. A filter assuming a fixed
// 0.1 s step would see V_t off by up to ±50% and never settle.
TEST(TrackingKalman, VariableStepFromStamps) {
  Rng rng(3);
  const Eigen::Vector3d v(-1.2, 0.4, 0.0), p0(5, -2, 0.85);
  double t = 0.0;
  Track track(1, at(p0), t, KalmanConfig{}, 10);
  for (int i = 1; i <= 60; ++i) {
    const double dt = rng.uniform(0.05, 0.15);
    t += dt;
    track.predict(dt, false);
    track.update(at(p0 + v * t), t);
  }
  EXPECT_NEAR((track.velocity() - v).norm(), 0.0, 1e-3);
  EXPECT_NEAR((track.position() - (p0 + v * t)).norm(), 0.0, 1e-3);
}

TEST(TrackingNeighborGrid, HandCases) {
  const Cloud cloud{{0, 0, 0}, {0.149f, 1, 1}, {-1, -1, -1}};
  const NeighborGrid grid(cloud, 0.15);
  EXPECT_EQ(grid.size(), 3u);
  EXPECT_TRUE(grid.hasNeighbor({0.14f, 0, 0}, 0.15));
  EXPECT_FALSE(grid.hasNeighbor({0.16f, 0, 0}, 0.15));
  EXPECT_TRUE(grid.hasNeighbor({0.151f, 1, 1}, 0.15));           // neighbour across a cell face
  EXPECT_TRUE(grid.hasNeighbor({-0.9f, -1.05f, -0.95f}, 0.15));  // 0.122 m away
  EXPECT_FALSE(grid.hasNeighbor({-0.9f, -0.9f, -0.9f}, 0.15));   // 0.173 m away
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(grid.hasNeighbor({nan, 0, 0}, 0.15));
  EXPECT_FALSE(NeighborGrid(Cloud{}, 0.15).hasNeighbor({0, 0, 0}, 0.15));
  EXPECT_FALSE(NeighborGrid(cloud, 0.0).hasNeighbor({0, 0, 0}, 0.15));
  EXPECT_EQ(NeighborGrid(Cloud{{nan, 0, 0}, {1, 1, 1}}, 0.1).size(), 1u);
}

TEST(TrackingNeighborGrid, MatchesBruteForce) {
  Rng rng(11);
  Cloud cloud(2000), queries(500);
  for (Point& p : cloud) p = test::randomPoint(rng, -3, 3, 0, 2);
  for (Point& p : queries) p = test::randomPoint(rng, -3.2, 3.2, -0.2, 2.2);
  const NeighborGrid grid(cloud, 0.15);
  int hits = 0;
  for (const Point& q : queries) {
    bool brute = false;
    for (const Point& p : cloud) brute = brute || (p - q).squaredNorm() <= 0.15f * 0.15f;
    EXPECT_EQ(grid.hasNeighbor(q, 0.15), brute);
    hits += brute;
  }
  EXPECT_GT(hits, 50);  // both outcomes exercised
  EXPECT_LT(hits, 450);
}

TEST(TrackingDisplacement, FractionHandComputed) {
  const NeighborGrid past(Cloud{{0, 0, 0}, {1, 0, 0}}, 0.15);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // (0.1,0,0) and (1,0.1,0) have neighbours; (0.5,0,0) and (2,0,0) are displaced; NaN skipped.
  const Cloud now{{0.1f, 0, 0}, {1, 0.1f, 0}, {0.5f, 0, 0}, {2, 0, 0}, {nan, 0, 0}};
  EXPECT_DOUBLE_EQ(*displacedFraction(now, past, 0.15), 0.5);
  EXPECT_FALSE(displacedFraction(Cloud{}, past, 0.15).has_value());
}

// The frames a fraction of a window needs at a rate, by hand.
TEST(TrackingAssociation, GatesHandComputed) {
  const AssociationConfig cfg;
  EXPECT_DOUBLE_EQ(centerGate(cfg, 0.0, 0.1, 0), 0.5);
  EXPECT_DOUBLE_EQ(centerGate(cfg, 2.0, 0.1, 0), 0.5 + 0.5 * 2.0 * 0.1);
  EXPECT_DOUBLE_EQ(centerGate(cfg, 0.0, 0.1, 0.3), 0.8);   // 0.3 s unseen: 3 frames at 10 Hz
  EXPECT_DOUBLE_EQ(centerGate(cfg, 0.0, 0.05, 0.3), 0.8);  // ... 6 at 20 Hz, the same gate
  EXPECT_DOUBLE_EQ(centerGate(cfg, 0.0, 0.1, 10.0), 1.5);  // capped
  const TrackCandidate t{person({0, 0, 0.85}), 0.0, 0};
  EXPECT_TRUE(insideGates(cfg, t, person({0.49, 0, 0.85}), 0.1));
  EXPECT_FALSE(insideGates(cfg, t, person({0.51, 0, 0.85}), 0.1));
  EXPECT_TRUE(insideGates(cfg, t, person({0.3, 0.3, 1.5}), 0.1));  // planar: z ignored
  FeatureInput big = person({0.1, 0, 0.85});
  big.size.x() = 1.05;  // 0.55 m wider than the track
  EXPECT_FALSE(insideGates(cfg, t, big, 0.1));
}

// Track A at x = 0, B at x = 0.35. Detection 1 at x = 0.10 is 0.10 from A and 0.25 from B;
// detection 2 at x = 0.15 is 0.15 from A and 0.20 from B. Greedy best-per-detection gives
// both to A. The cost f grows with the offset, so f(.10) + f(.20) < f(.25) + f(.15): the
// optimum is A-1, B-2.
TEST(TrackingAssociation, OneToOneWhereGreedyFails) {
  const AssociationConfig cfg;
  const std::vector<TrackCandidate> tracks{{person({0, 0, 0.85}), 0.0, 0},
                                           {person({0.35, 0, 0.85}), 0.0, 0}};
  const std::vector<FeatureInput> dets{person({0.1, 0, 0.85}), person({0.15, 0, 0.85})};
  const Eigen::MatrixXd cost = associationCost(cfg, tracks, dets, 0.1);
  EXPECT_LT(cost(0, 0), cost(1, 0));  // greedy: both detections prefer A
  EXPECT_LT(cost(0, 1), cost(1, 1));
  const auto pairs = associate(cfg, tracks, dets, 0.1);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], std::make_pair(0, 0));
  EXPECT_EQ(pairs[1], std::make_pair(1, 1));
  // One track, two detections inside its gate: exactly one pair, the nearer one.
  const auto single = associate(cfg, {tracks[0]}, dets, 0.1);
  ASSERT_EQ(single.size(), 1u);
  EXPECT_EQ(single[0], std::make_pair(0, 0));
  // A detection outside every gate is never paired.
  EXPECT_TRUE(associate(cfg, tracks, {person({3, 0, 0.85})}, 0.1).empty());
}

TEST(TrackingRangeImage, TellsHiddenFromEmptySpace) {
  // Earlier scan from the origin: a wall at x = 5, and a person at x = 2 hiding part of it.
  Cloud earlier;
  for (int i = -20; i <= 20; ++i) earlier.emplace_back(5.0f, 0.1f * i, 1.0f);
  earlier.emplace_back(2.0f, 1.0f, 1.0f);
  RangeImage image;
  image.assign(earlier, Eigen::Vector3d::Zero(), 2.0);
  // The place in front of the wall, on the ray to (5, 0, 1), was seen empty: a point there
  // now moved in.
  EXPECT_EQ(image.seen(Point(3.0f, 0.0f, 0.6f), 0.15), RangeImage::Seen::kVisible);
  // Behind the person the wall was hidden: a wall point there now says nothing.
  EXPECT_EQ(image.seen(Point(5.0f, 2.5f, 2.5f), 0.15), RangeImage::Seen::kOccluded);
  // A direction with no earlier return is unknown.
  EXPECT_EQ(image.seen(Point(-3.0f, 0.0f, 1.0f), 0.15), RangeImage::Seen::kUnknown);
}

TEST(TrackingDisplacement, UncoveredStaticPointsAreNotDisplaced) {
  const NeighborGrid past(Cloud{{2.0f, 1.0f, 1.0f}}, 0.3);
  RangeImage image;
  image.assign(Cloud{{2.0f, 1.0f, 1.0f}, {5.0f, 0.0f, 1.0f}}, Eigen::Vector3d::Zero(), 2.0);
  // Wall points revealed behind the person's earlier place: excluded, not displaced.
  const Cloud revealed{{5.0f, 2.5f, 2.5f}};
  EXPECT_FALSE(displacedFraction(revealed, past, 0.15, &image).has_value());
  // A point where the earlier ray passed freely: displaced.
  const Cloud moved_in{{3.0f, 0.0f, 0.6f}};  // on the earlier ray to (5, 0, 1)
  const auto fraction = displacedFraction(moved_in, past, 0.15, &image);
  ASSERT_TRUE(fraction.has_value());
  EXPECT_DOUBLE_EQ(*fraction, 1.0);
  // Without the visibility check both count as displaced (the reference's behaviour).
  EXPECT_DOUBLE_EQ(*displacedFraction(revealed, past, 0.15), 1.0);
}
