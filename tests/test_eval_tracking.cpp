// Identity switches, MOTA and the report tables of docs/formats.md §6 on hand-computed cases.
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

TEST(EvalTracking, IdChangeCountsOnceNotEveryFrame) {
  std::vector<TruthFrame> truth;
  std::vector<ObstacleFrame> out;
  const int pred_ids[] = {1, 1, 2, 2, 2};
  for (int k = 0; k < 5; ++k) {
    truth.push_back(truthAt(k, {1}));
    out.push_back(outputFrame(k, {prediction(pred_ids[k], box(3.0))}));
  }
  const EvalResult r = evaluate(truth, out);
  EXPECT_EQ(r.id_switches, 1);
  EXPECT_DOUBLE_EQ(r.mota, 1.0 - 1.0 / 5.0);
}

TEST(EvalTracking, SwappedIdsCountOncePerTruthObject) {
  // Objects A (id 1) and B (id 2) tracked as 10 and 20, then as 20 and 10: each truth
  // object is matched to a different id than before, so two switches.
  const std::vector<TruthFrame> truth{truthAt(0, {1, 2}), truthAt(1, {1, 2}), truthAt(2, {1, 2})};
  const std::vector<ObstacleFrame> out{
      outputFrame(0, {prediction(10, box(3.0)), prediction(20, box(6.0))}),
      outputFrame(1, {prediction(20, box(3.0)), prediction(10, box(6.0))}),
      outputFrame(2, {prediction(20, box(3.0)), prediction(10, box(6.0))})};
  EXPECT_EQ(evaluate(truth, out).id_switches, 2);
}

TEST(EvalTracking, MissesAndHiddenFramesDoNotResetIdentity) {
  // Frame 1: missed. Frame 2: hidden and covered by another id (counts neither way).
  // Frame 3: back with the original id: no switch.
  std::vector<TruthFrame> truth{truthAt(0, {1}), truthAt(1, {1}), truthAt(2, {1}), truthAt(3, {1})};
  truth[2].objects[0].observable = false;
  const std::vector<ObstacleFrame> out{
      outputFrame(0, {prediction(5, box(3.0))}), outputFrame(1, {}),
      outputFrame(2, {prediction(6, box(3.0))}), outputFrame(3, {prediction(5, box(3.0))})};
  const EvalResult r = evaluate(truth, out);
  EXPECT_EQ(r.id_switches, 0);
  EXPECT_EQ(r.gt_objects, 3);
  EXPECT_EQ(at(r, 0.3).tp, 2);
  EXPECT_EQ(at(r, 0.3).fn, 1);
  EXPECT_EQ(at(r, 0.3).fp, 0);
}

TEST(EvalTracking, MotaWorkedExample) {
  // Frame 0: A, B tracked as 1, 2.                      TP 2
  // Frame 1: B now tracked as 3 (switch), one false box.  TP 2, FP 1, IDSW 1
  // Frame 2: B missed; hidden C untracked (no miss).      TP 1, FN 1
  // GT = 6, MOTA = 1 - (1 + 1 + 1) / 6 = 0.5; P = R = 5/6.
  std::vector<TruthFrame> truth{truthAt(0, {1, 2}), truthAt(1, {1, 2}), truthAt(2, {1, 2, 3})};
  truth[2].objects[2].observable = false;
  const std::vector<ObstacleFrame> out{
      outputFrame(0, {prediction(1, box(3.0)), prediction(2, box(6.0))}),
      outputFrame(1, {prediction(1, box(3.0)), prediction(3, box(6.0)), prediction(9, box(30.0))}),
      outputFrame(2, {prediction(1, box(3.0))})};
  const EvalResult r = evaluate(truth, out);
  EXPECT_EQ(r.gt_objects, 6);
  EXPECT_EQ(r.id_switches, 1);
  EXPECT_DOUBLE_EQ(r.mota, 0.5);
  const ThresholdResult& t = at(r, 0.3);
  EXPECT_EQ(t.tp, 5);
  EXPECT_EQ(t.fp, 1);
  EXPECT_EQ(t.fn, 1);
  EXPECT_DOUBLE_EQ(t.precision, 5.0 / 6.0);
  EXPECT_DOUBLE_EQ(t.recall, 5.0 / 6.0);
  EXPECT_DOUBLE_EQ(t.f1, 5.0 / 6.0);
}

// CLEAR-MOT keeps a correspondence while it stays within the threshold: a second box that
// overlaps the person better for a while is a false positive, not a switch there and back.
TEST(EvalTracking, KeptCorrespondenceIsNoSwitch) {
  std::vector<TruthFrame> truth;
  std::vector<ObstacleFrame> out{outputFrame(0, {prediction(5, box(3.0))})};
  for (int k = 0; k < 4; ++k) truth.push_back(truthAt(k, {1}));
  // Frames 1, 2: track 5 off by 0.3 m (IoU 0.54), track 6 right on the person (IoU 1).
  for (int k = 1; k < 3; ++k)
    out.push_back(outputFrame(k, {prediction(5, box(3.3)), prediction(6, box(3.0))}));
  out.push_back(outputFrame(3, {prediction(5, box(3.0))}));
  const EvalResult r = evaluate(truth, out);
  EXPECT_EQ(r.id_switches, 0);
  EXPECT_EQ(r.gt_objects, 4);
  EXPECT_DOUBLE_EQ(r.mota, 1.0 - 2.0 / 4.0);  // the two frames' second box are FPs
  // The detection tables keep the best-IoU pairs: track 6's boxes, error 0 there.
  EXPECT_EQ(at(r, 0.3).tp, 4);
  EXPECT_DOUBLE_EQ(at(r, 0.3).position_error, 0.0);
}

TEST(EvalTracking, CorrespondenceBelowThresholdIsTakenOver) {
  // Track 5 drifts to 0.8 m off (IoU 0.11 < 0.3): from then on track 6 has the person, and
  // that is one switch; it stays with 6 once 5 comes back near.
  std::vector<TruthFrame> truth;
  for (int k = 0; k < 4; ++k) truth.push_back(truthAt(k, {1}));
  const std::vector<ObstacleFrame> out{
      outputFrame(0, {prediction(5, box(3.0))}),
      outputFrame(1, {prediction(5, box(3.8)), prediction(6, box(3.0))}),
      outputFrame(2, {prediction(5, box(3.2)), prediction(6, box(3.1))}),
      outputFrame(3, {prediction(5, box(3.0)), prediction(6, box(3.2))})};
  const EvalResult r = evaluate(truth, out);
  EXPECT_EQ(r.id_switches, 1);
  EXPECT_DOUBLE_EQ(r.mota, 1.0 - 4.0 / 4.0);  // 1 switch and 3 FPs over 4 objects
}

TEST(EvalTracking, MatchFrameKeepingPrefersThePreviousPair) {
  const std::vector<TruthObject> truth{object(1, box(3.0))};
  const std::vector<Obstacle> preds{prediction(5, box(3.3)), prediction(6, box(3.0))};
  const FrameMatch fresh = matchFrameKeeping(preds, truth, 0.3, {});
  ASSERT_EQ(fresh.pairs.size(), 1u);
  EXPECT_EQ(fresh.pairs[0].first, 1);  // best IoU without a history
  const FrameMatch kept = matchFrameKeeping(preds, truth, 0.3, {{1, 5}});
  ASSERT_EQ(kept.pairs.size(), 1u);
  EXPECT_EQ(kept.pairs[0].first, 0);
  EXPECT_EQ(kept.fp, 1);
  // Below the threshold the history does not hold it.
  const FrameMatch below = matchFrameKeeping(preds, truth, 0.6, {{1, 5}});
  ASSERT_EQ(below.pairs.size(), 1u);
  EXPECT_EQ(below.pairs[0].first, 1);
}

TEST(EvalReport, JsonHasStableFields) {
  const auto [truth, out] = randomScene(11);
  const EvalResult r = evaluate(truth, out);
  const nlohmann::json j = toJson(r);
  ASSERT_EQ(j.at("thresholds").size(), 3u);
  ASSERT_EQ(j.at("curve").size(), 19u);
  const auto& t = j.at("thresholds")[0];
  EXPECT_DOUBLE_EQ(t.at("iou").get<double>(), 0.3);
  for (const char* key : {"precision", "recall", "f1", "position_error", "tp", "fp", "fn"})
    EXPECT_TRUE(t.contains(key)) << key;
  EXPECT_EQ(t.at("tp").get<long>(), r.main[0].tp);
  EXPECT_DOUBLE_EQ(j.at("mota").get<double>(), r.mota);
  EXPECT_EQ(j.at("id_switches").get<long>(), r.id_switches);
  for (const char* key : {"gt_objects", "frames", "frames_without_output", "mot_iou"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NE(j.dump().find("\"iou\":0.15,"), std::string::npos);  // exact decimal thresholds
}

TEST(EvalReport, TablesShowEveryThresholdAndRow) {
  const std::vector<TruthFrame> truth{{10.0, {object(1, box(0.0))}}};
  const std::vector<ObstacleFrame> out{outputFrame(10.0, {prediction(1, box(0.5))})};
  const EvalResult shifted = evaluate(truth, out);
  const std::string table = formatTable(shifted);
  EXPECT_NE(table.find(" 0.30  1.000  1.000  1.000        0.500"), std::string::npos) << table;
  EXPECT_NE(table.find(" 0.70  0.000  0.000  0.000            -"), std::string::npos) << table;
  EXPECT_NE(table.find("MOTA"), std::string::npos);
  EXPECT_NE(table.find("ID switches 0"), std::string::npos);

  const EvalResult perfect = evaluate(truth, {outputFrame(10.0, {prediction(1, box(0.0))})});
  const std::string cmp = formatComparison({{"lidar-only", shifted}, {"LV-DOT", perfect}});
  EXPECT_NE(cmp.find("F1@0.3"), std::string::npos) << cmp;
  EXPECT_NE(cmp.find("F1@0.7"), std::string::npos) << cmp;
  EXPECT_NE(cmp.find("lidar-only"), std::string::npos);
  EXPECT_NE(cmp.find("LV-DOT"), std::string::npos);
  EXPECT_EQ(std::count(cmp.begin(), cmp.end(), '\n'), 3);
  EXPECT_TRUE(formatComparison({}).empty());
}

}  // namespace
}  // namespace lvdot
