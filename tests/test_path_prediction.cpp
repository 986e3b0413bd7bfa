// Predicted paths (tracking/path_prediction) and their error against the truth
// (eval/prediction_error). Expectations are worked by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "lvdot/eval/prediction_error.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/tracking/path_prediction.hpp"

using namespace lvdot;

namespace {

Obstacle walker(const Eigen::Vector3d& v, const Eigen::Vector3d& a = Eigen::Vector3d::Zero()) {
  Obstacle o;
  o.id = 7;
  o.box = Box3{{1.0, 2.0, 0.85}, {0.5, 0.5, 1.7}};
  o.velocity = v;
  o.acceleration = a;
  o.dynamic = true;
  o.motion_cov = Eigen::Matrix3d::Identity() * 0.01;
  return o;
}

PredictionConfig constantVelocity() {
  PredictionConfig c;
  c.accel_time_s = 0.0;
  return c;
}

}  // namespace

TEST(PathPrediction, EightPointsAtQuarterSecondsToTwoSeconds) {
  const auto path = predictPath(walker({1.0, 0.0, 0.0}), PredictionConfig{}, KalmanConfig{});
  ASSERT_EQ(path.size(), 8u);
  for (std::size_t k = 0; k < path.size(); ++k) EXPECT_DOUBLE_EQ(path[k].t, 0.25 * (k + 1));
  // The height stays the box's.
  for (const PathPoint& p : path) EXPECT_DOUBLE_EQ(p.center.z(), 0.85);
}

TEST(PathPrediction, ConstantVelocityWalksStraight) {
  const auto path = predictPath(walker({1.0, -0.5, 0.3}), constantVelocity(), KalmanConfig{});
  ASSERT_EQ(path.size(), 8u);
  // 2 s at (1, -0.5): from (1, 2) to (3, 1); vz is not followed.
  EXPECT_NEAR(path.back().center.x(), 3.0, 1e-12);
  EXPECT_NEAR(path.back().center.y(), 1.0, 1e-12);
}

TEST(PathPrediction, DecayingAccelerationAddsItsIntegralOnly) {
  PredictionConfig c;
  c.accel_time_s = 0.5;
  c.max_accel = 10.0;
  c.max_speed = 10.0;
  const auto path = predictPath(walker({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}), c, KalmanConfig{});
  // Singer model: p(t) = a τ (t - τ (1 - e^{-t/τ})); at t = 2, τ = 0.5:
  // 0.5 (2 - 0.5 (1 - e^{-4})) = 0.75458, against 2.0 for constant acceleration.
  const double expected = 0.5 * (2.0 - 0.5 * (1.0 - std::exp(-4.0)));
  EXPECT_NEAR(path.back().center.x() - 1.0, expected, 1e-9);
}

TEST(PathPrediction, SpeedAndAccelerationAreBounded) {
  PredictionConfig c = constantVelocity();
  c.max_speed = 2.0;
  const auto path = predictPath(walker({6.0, 8.0, 0.0}), c, KalmanConfig{});
  // |v| = 10 is scaled to 2 along (0.6, 0.8): 4 m in 2 s.
  EXPECT_NEAR(path.back().center.x() - 1.0, 2.4, 1e-9);
  EXPECT_NEAR(path.back().center.y() - 2.0, 3.2, 1e-9);
}

TEST(PathPrediction, StaticObstaclesStayAndUncertaintyGrows) {
  Obstacle o = walker({1.0, 0.0, 0.0});
  o.dynamic = false;
  const auto path = predictPath(o, PredictionConfig{}, KalmanConfig{});
  ASSERT_FALSE(path.empty());
  for (const PathPoint& p : path) EXPECT_EQ(p.center.head<2>(), o.box.center.head<2>());
  for (std::size_t k = 1; k < path.size(); ++k) EXPECT_GT(path[k].cov(0, 0), path[k - 1].cov(0, 0));
  EXPECT_GT(path.front().cov(0, 0), 0.01);
  EXPECT_DOUBLE_EQ(path.front().cov(0, 1), 0.0);
}

TEST(PathPrediction, CovarianceFollowsTheTransition) {
  // No process noise, P = I: after one 0.25 s step of constant velocity, Var(p) = 1 + dt².
  KalmanConfig k;
  k.q_pos = k.q_vel = k.q_acc = 0.0;
  Obstacle o = walker({0.0, 0.0, 0.0});
  o.motion_cov = Eigen::Matrix3d::Identity();
  const auto path = predictPath(o, constantVelocity(), k);
  EXPECT_NEAR(path.front().cov(0, 0), 1.0 + 0.0625, 1e-12);
  EXPECT_NEAR(path.front().cov(1, 1), 1.0 + 0.0625, 1e-12);
}

TEST(PathPrediction, HorizonZeroTurnsItOff) {
  PredictionConfig c;
  c.horizon_s = 0.0;
  ObstacleFrame f;
  f.obstacles.push_back(walker({1.0, 0.0, 0.0}));
  addPredictions(f, c, KalmanConfig{});
  EXPECT_TRUE(f.obstacles[0].prediction.empty());
  EXPECT_EQ(toJsonLine(f).find("prediction"), std::string::npos);
}

TEST(PathPrediction, TracksJsonlRoundTripsThePath) {
  ObstacleFrame f;
  f.stamp = 3.5;
  f.obstacles.push_back(walker({1.0, 0.5, 0.0}));
  addPredictions(f, PredictionConfig{}, KalmanConfig{});
  const std::string path = ::testing::TempDir() + "/paths.jsonl";
  {
    TracksWriter w(path);
    w.write(f);
  }
  const auto back = readTracks(path);
  ASSERT_EQ(back.size(), 1u);
  const auto& p = back[0].obstacles.at(0).prediction;
  ASSERT_EQ(p.size(), 8u);
  for (std::size_t k = 0; k < p.size(); ++k) {
    // Written to 0.1 mm and 1e-8 m².
    EXPECT_NEAR((p[k].center - f.obstacles[0].prediction[k].center).norm(), 0.0, 1e-4);
    EXPECT_NEAR(p[k].cov(0, 0), f.obstacles[0].prediction[k].cov(0, 0), 1e-8);
  }
}

TEST(PathPrediction, MalformedPathIsSkippedAndNamed) {
  const std::string path = ::testing::TempDir() + "/bad_paths.jsonl";
  {
    std::ofstream out(path);
    out << R"({"stamp":1,"obstacles":[{"id":1,"center":[0,0,0],"size":[1,1,1],"dynamic":true,)"
        << R"("prediction":[{"t":1,"center":[0,0,0],"cov":[[1,0]]}]}]})"
        << "\n";
  }
  ReadReport report;
  EXPECT_TRUE(readTracks(path, &report).empty());
  EXPECT_EQ(report.skipped, 1);
  ASSERT_FALSE(report.messages.empty());
  EXPECT_NE(report.messages[0].find("prediction[0]"), std::string::npos) << report.messages[0];
}

namespace {

// An object walking at 1 m/s along x, sampled at 10 Hz.
std::vector<TruthFrame> walkingTruth(double seconds) {
  std::vector<TruthFrame> truth;
  for (int k = 0; k * 0.1 <= seconds + 1e-9; ++k) {
    TruthFrame f;
    f.stamp = 0.1 * k;
    TruthObject o;
    o.id = 3;
    o.box = Box3{{0.1 * k, 0.0, 0.85}, {0.5, 0.5, 1.7}};
    f.objects.push_back(o);
    truth.push_back(f);
  }
  return truth;
}

}  // namespace

TEST(PredictionError, PerfectPathsScoreZeroAndAStandingGuessScoresTheDistance) {
  const auto truth = walkingTruth(4.0);
  std::vector<ObstacleFrame> output;
  for (const TruthFrame& t : truth) {
    ObstacleFrame f;
    f.stamp = t.stamp;
    Obstacle o;
    o.box = t.objects[0].box;
    o.dynamic = true;
    o.velocity = Eigen::Vector3d(0.0, 0.0, 0.0);  // CV baseline: stands still
    for (double h : {1.0, 2.0})
      o.prediction.push_back(
          PathPoint{h, o.box.center + Eigen::Vector3d(h, 0, 0), Eigen::Matrix2d::Zero()});
    f.obstacles.push_back(o);
    output.push_back(f);
  }
  const auto errors = predictionError(truth, output);
  ASSERT_EQ(errors.size(), 2u);
  // Frames up to 3 s (1 s) and 2 s (2 s) have the object a horizon later: 31 and 21.
  EXPECT_EQ(errors[0].samples, 31);
  EXPECT_EQ(errors[1].samples, 21);
  EXPECT_NEAR(errors[0].fde_mean, 0.0, 1e-9);
  EXPECT_NEAR(errors[1].fde_median, 0.0, 1e-9);
  EXPECT_NEAR(errors[0].cv_mean, 1.0, 1e-9);
  EXPECT_NEAR(errors[1].cv_median, 2.0, 1e-9);
}

TEST(PredictionError, UnmatchedAndStaticObstaclesAreNotScored) {
  const auto truth = walkingTruth(3.0);
  std::vector<ObstacleFrame> output;
  for (const TruthFrame& t : truth) {
    ObstacleFrame f;
    f.stamp = t.stamp;
    Obstacle far;  // 5 m off: no overlap
    far.box = Box3{t.objects[0].box.center + Eigen::Vector3d(0, 5, 0), {0.5, 0.5, 1.7}};
    far.dynamic = true;
    far.prediction.push_back(PathPoint{1.0, far.box.center, Eigen::Matrix2d::Zero()});
    Obstacle standing = far;  // on the object, but static
    standing.box.center = t.objects[0].box.center;
    standing.dynamic = false;
    f.obstacles = {far, standing};
    output.push_back(f);
  }
  EXPECT_EQ(predictionError(truth, output)[0].samples, 0);
  PredictionErrorOptions all;
  all.all_obstacles = true;
  EXPECT_EQ(predictionError(truth, output, all)[0].samples, 21);
}
