// Metrics of docs/formats.md §6 on hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "eval_fixtures.hpp"
#include "lvdot/core/rng.hpp"
#include "lvdot/eval/matching.hpp"
#include "lvdot/eval/metrics.hpp"
#include "lvdot/eval/report.hpp"

namespace lvdot {
namespace {

using namespace lvdot::test;

TEST(EvalMetrics, PerfectPredictions) {
  std::vector<TruthFrame> truth;
  std::vector<ObstacleFrame> out;
  for (int k = 0; k < 3; ++k) {
    const double t = 1700000000.0 + 0.1 * k;
    truth.push_back({t, {object(1, box(0.0 + k)), object(2, box(5.0))}});
    out.push_back(outputFrame(t, {prediction(11, box(0.0 + k)), prediction(12, box(5.0))}));
  }
  const EvalResult r = evaluate(truth, out);
  ASSERT_EQ(r.main.size(), 3u);
  ASSERT_EQ(r.curve.size(), 19u);
  for (const auto* list : {&r.main, &r.curve}) {
    for (const ThresholdResult& t : *list) {
      EXPECT_EQ(t.tp, 6);
      EXPECT_EQ(t.fp, 0);
      EXPECT_EQ(t.fn, 0);
      EXPECT_DOUBLE_EQ(t.precision, 1.0);
      EXPECT_DOUBLE_EQ(t.recall, 1.0);
      EXPECT_DOUBLE_EQ(t.f1, 1.0);
      EXPECT_DOUBLE_EQ(t.position_error, 0.0);
    }
  }
  EXPECT_DOUBLE_EQ(r.mota, 1.0);
  EXPECT_EQ(r.id_switches, 0);
  EXPECT_EQ(r.gt_objects, 6);
  EXPECT_EQ(r.frames, 3);
  EXPECT_EQ(r.frames_without_output, 0);
}

TEST(EvalMetrics, ShiftedBoxCountsAtLowThresholdOnly) {
  // Unit cubes 0.5 m apart in x: intersection 0.5, union 1.5, IoU 1/3.
  const std::vector<TruthFrame> truth{{10.0, {object(1, box(0.0))}}};
  const std::vector<ObstacleFrame> out{outputFrame(10.0, {prediction(1, box(0.5))})};
  ASSERT_NEAR(iou(box(0.0), box(0.5)), 1.0 / 3.0, 1e-12);
  const EvalResult r = evaluate(truth, out);
  const ThresholdResult& low = at(r, 0.3);
  EXPECT_EQ(low.tp, 1);
  EXPECT_EQ(low.fp, 0);
  EXPECT_EQ(low.fn, 0);
  EXPECT_DOUBLE_EQ(low.position_error, 0.5);
  for (double tau : {0.5, 0.7}) {
    const ThresholdResult& high = at(r, tau);
    EXPECT_EQ(high.tp, 0);
    EXPECT_EQ(high.fp, 1);
    EXPECT_EQ(high.fn, 1);
    EXPECT_EQ(high.precision, 0.0);
    EXPECT_EQ(high.recall, 0.0);
    EXPECT_EQ(high.f1, 0.0);
    EXPECT_TRUE(std::isnan(high.position_error));
  }
  // Curve: matched up to tau = 0.30 (1/3 >= 0.30), not from 0.35.
  EXPECT_EQ(at(r, 0.30).tp, 1);
  EXPECT_EQ(at(r, 0.35).tp, 0);
}

TEST(EvalMetrics, StaticPredictionIgnored) {
  const std::vector<TruthFrame> truth{{1.0, {object(1, box(0.0))}}};
  const std::vector<ObstacleFrame> out{outputFrame(
      1.0, {prediction(1, box(0.0), /*dynamic=*/false), prediction(2, box(9.0), false)})};
  const EvalResult result = evaluate(truth, out);
  const ThresholdResult& r = at(result, 0.3);
  EXPECT_EQ(r.tp, 0);
  EXPECT_EQ(r.fp, 0);  // static obstacles are not predictions at all
  EXPECT_EQ(r.fn, 1);
}

TEST(EvalMetrics, AllObstaclesScoresStaticOnes) {
  // The static box on object 1 is a TP and the far static box an FP once every obstacle
  // is scored; the dynamic far box is an FP either way.
  const std::vector<TruthFrame> truth{{1.0, {object(1, box(0.0))}}};
  const std::vector<ObstacleFrame> out{
      outputFrame(1.0, {prediction(1, box(0.0), /*dynamic=*/false), prediction(2, box(9.0), false),
                        prediction(3, box(20.0))})};
  EXPECT_EQ(at(evaluate(truth, out), 0.3).fp, 1);
  EvalOptions all;
  all.all_obstacles = true;
  const EvalResult r = evaluate(truth, out, all);
  const ThresholdResult& t = at(r, 0.3);
  EXPECT_EQ(t.tp, 1);
  EXPECT_EQ(t.fp, 2);
  EXPECT_EQ(t.fn, 0);
  EXPECT_DOUBLE_EQ(r.mota, 1.0 - 2.0);
}

TEST(EvalMetrics, PredictionOnHiddenObjectCountsNeitherWay) {
  const std::vector<TruthFrame> truth{
      {1.0, {object(1, box(0.0), /*observable=*/false), object(2, box(5.0))}}};
  const std::vector<ObstacleFrame> out{
      outputFrame(1.0, {prediction(1, box(0.0)), prediction(2, box(5.0))})};
  const EvalResult r = evaluate(truth, out);
  const ThresholdResult& t = at(r, 0.5);
  EXPECT_EQ(t.tp, 1);
  EXPECT_EQ(t.fp, 0);
  EXPECT_EQ(t.fn, 0);
  EXPECT_EQ(r.gt_objects, 1);
  EXPECT_DOUBLE_EQ(r.mota, 1.0);
}

TEST(EvalMetrics, UnmatchedHiddenObjectIsNoMiss) {
  const std::vector<TruthFrame> truth{
      {1.0, {object(1, box(0.0)), object(2, box(5.0), /*observable=*/false)}}};
  const std::vector<ObstacleFrame> out{outputFrame(1.0, {prediction(1, box(0.0))})};
  const EvalResult result = evaluate(truth, out);
  const ThresholdResult& t = at(result, 0.3);
  EXPECT_EQ(t.tp, 1);
  EXPECT_EQ(t.fn, 0);
  EXPECT_DOUBLE_EQ(t.recall, 1.0);
}

TEST(EvalMetrics, NoOutputWithinGapMeansMisses) {
  const double t0 = 1700000000.1;
  const std::vector<TruthFrame> truth{
      {t0, {object(1, box(0.0)), object(2, box(5.0)), object(3, box(9.0), false)}},
      {t0 + 0.2, {object(1, box(0.0))}}};
  // 0.07 s after the first truth frame and 0.13 s before the second: neither is served.
  const std::vector<ObstacleFrame> out{
      outputFrame(t0 + 0.07, {prediction(1, box(0.0)), prediction(2, box(5.0))})};
  const EvalResult r = evaluate(truth, out);
  EXPECT_EQ(r.frames, 2);
  EXPECT_EQ(r.frames_without_output, 2);
  const ThresholdResult& t = at(r, 0.3);
  EXPECT_EQ(t.tp, 0);
  EXPECT_EQ(t.fp, 0);
  EXPECT_EQ(t.fn, 3);  // the hidden object is no miss
  EXPECT_DOUBLE_EQ(r.mota, 0.0);

  EvalOptions wide;
  wide.max_stamp_gap = 0.08;
  const EvalResult w = evaluate(truth, out, wide);
  EXPECT_EQ(w.frames_without_output, 1);
  EXPECT_EQ(at(w, 0.3).tp, 2);
  EXPECT_EQ(at(w, 0.3).fn, 1);
}

TEST(EvalMetrics, NearestOutputWithinGapIsUsed) {
  const double t0 = 1700000000.1;
  const std::vector<TruthFrame> truth{{t0, {object(1, box(0.0))}}};
  // The nearer line (0.02 s before) holds the right box; the farther one (0.03 s after) not.
  const std::vector<ObstacleFrame> out{outputFrame(t0 + 0.03, {prediction(1, box(7.0))}),
                                       outputFrame(t0 - 0.02, {prediction(1, box(0.0))})};
  const EvalResult nearest = evaluate(truth, out);
  EXPECT_EQ(at(nearest, 0.5).tp, 1);
  // Exactly 0.06 s apart in large ROS stamps still counts despite rounding.
  const std::vector<ObstacleFrame> edge{outputFrame(1700000000.16, {prediction(1, box(0.0))})};
  const EvalResult r = evaluate({{1700000000.10, {object(1, box(0.0))}}}, edge);
  EXPECT_EQ(r.frames_without_output, 0);
  EXPECT_EQ(at(r, 0.5).tp, 1);
}

TEST(EvalMetrics, HungarianBeatsGreedy) {
  // 1D overlaps (unit y and z): IoU(P0,T0) = 0.7/1.3 = 0.538, IoU(P0,T1) = 0.8/1.2 = 0.667,
  // IoU(P1,T1) = 0.5/1.5 = 0.333, IoU(P1,T0) = 0. Greedy takes P0-T1 first and leaves P1
  // without a partner; the optimal assignment pairs P0-T0 and P1-T1.
  const std::vector<TruthObject> truth{object(1, box(0.5)), object(2, box(1.0))};
  const std::vector<Obstacle> preds{prediction(1, box(0.8)), prediction(2, box(1.5))};
  ASSERT_NEAR(iou(preds[0].box, truth[1].box), 0.8 / 1.2, 1e-12);
  ASSERT_NEAR(iou(preds[0].box, truth[0].box), 0.7 / 1.3, 1e-12);
  ASSERT_NEAR(iou(preds[1].box, truth[1].box), 0.5 / 1.5, 1e-12);
  const FrameMatch m = matchFrame(preds, truth, 0.3);
  ASSERT_EQ(m.pairs.size(), 2u);
  EXPECT_EQ(m.pairs[0], std::make_pair(0, 0));
  EXPECT_EQ(m.pairs[1], std::make_pair(1, 1));
  EXPECT_EQ(m.tp, 2);
  EXPECT_EQ(m.fp, 0);
  EXPECT_EQ(m.fn, 0);
  EXPECT_NEAR(m.distance_sum, 0.3 + 0.5, 1e-12);
  // At 0.5 only P0 can match; of its two partners the higher IoU (T1) is taken.
  const FrameMatch high = matchFrame(preds, truth, 0.5);
  ASSERT_EQ(high.pairs.size(), 1u);
  EXPECT_EQ(high.pairs[0], std::make_pair(0, 1));
}

TEST(EvalMetrics, MatchFrameHandlesEmptyAndDegenerate) {
  const std::vector<TruthObject> truth{object(1, box(0.0)), object(2, box(0.0, 0.0, 0.0))};
  const FrameMatch none = matchFrame({}, truth, 0.3);
  EXPECT_EQ(none.fn, 2);
  EXPECT_EQ(none.fp, 0);
  Obstacle nan_box = prediction(1, box(std::nan("")));
  const FrameMatch m = matchFrame({nan_box, prediction(2, box(0.0, 0.0, 0.0))}, truth, 0.0);
  EXPECT_EQ(m.tp, 0);  // NaN and zero-volume boxes never match, even at tau = 0
  EXPECT_EQ(m.fp, 2);
  EXPECT_EQ(m.fn, 2);
}

// One truth frame per call with the given (truth id, prediction id) pairs on disjoint boxes.
TEST(EvalMetrics, EmptyInputsGiveDefinedResults) {
  const EvalResult r = evaluate({}, {});
  EXPECT_EQ(r.frames, 0);
  EXPECT_EQ(at(r, 0.3).f1, 0.0);
  EXPECT_TRUE(std::isnan(r.mota));
  const nlohmann::json j = toJson(r);
  EXPECT_TRUE(j.at("mota").is_null());
  EXPECT_TRUE(j.at("thresholds")[0].at("position_error").is_null());
  EXPECT_NO_THROW(j.dump());
  EXPECT_FALSE(formatTable(r).empty());
}

TEST(EvalMetrics, CurveIsNonIncreasing) {
  const auto [truth, out] = randomScene(7);
  const EvalResult r = evaluate(truth, out);
  ASSERT_EQ(r.curve.size(), 19u);
  EXPECT_DOUBLE_EQ(r.curve.front().iou, 0.05);
  EXPECT_DOUBLE_EQ(r.curve.back().iou, 0.95);
  EXPECT_GT(r.curve.front().f1, 0.8);  // the scene is mostly right...
  EXPECT_LT(r.curve.back().f1, 0.2);   // ...but never that exact
  for (std::size_t i = 1; i < r.curve.size(); ++i) {
    EXPECT_LE(r.curve[i].tp, r.curve[i - 1].tp) << i;
    EXPECT_LE(r.curve[i].precision, r.curve[i - 1].precision) << i;
    EXPECT_LE(r.curve[i].recall, r.curve[i - 1].recall) << i;
    EXPECT_LE(r.curve[i].f1, r.curve[i - 1].f1) << i;
  }
  // The main thresholds agree with the same points of the curve.
  for (const ThresholdResult& m : r.main) {
    const ThresholdResult* c = nullptr;
    for (const ThresholdResult& x : r.curve)
      if (std::abs(x.iou - m.iou) < 1e-9) c = &x;
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->tp, m.tp);
    EXPECT_EQ(c->fp, m.fp);
  }
}

TEST(EvalMatching, StampIndexAgreesWithLinearSearch) {
  Rng rng(3);
  std::vector<ObstacleFrame> frames;
  for (int i = 0; i < 200; ++i)
    frames.push_back(outputFrame(std::round(rng.uniform(0, 20)) * 0.05, {}));
  frames.push_back(outputFrame(std::nan(""), {}));
  const StampIndex index(frames);
  for (int q = 0; q < 500; ++q) {
    const double stamp = rng.uniform(-0.5, 1.5) + (q % 5 == 0 ? 0.025 : 0.0);
    for (double gap : {0.0, 0.01, 0.06}) {
      EXPECT_EQ(index.nearest(stamp, gap), nearestFrame(frames, stamp, gap)) << stamp;
    }
  }
  EXPECT_EQ(index.nearest(std::nan(""), 1.0), -1);
  // Ties go to the earlier frame in the list.
  const std::vector<ObstacleFrame> tie{outputFrame(1.1, {}), outputFrame(0.9, {}),
                                       outputFrame(1.1, {})};
  EXPECT_EQ(StampIndex(tie).nearest(1.1, 0.06), 0);
  EXPECT_EQ(nearestFrame(tie, 1.1, 0.06), 0);
}

}  // namespace
}  // namespace lvdot
