// Association metrics on hand-computed cases: fragmentations, mostly tracked / partially
// tracked / mostly lost, and HOTA (DetA, AssA) as TrackEval computes them.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "eval_fixtures.hpp"
#include "lvdot/eval/hota.hpp"
#include "lvdot/eval/metrics.hpp"
#include "lvdot/eval/report.hpp"

namespace lvdot {
namespace {

using namespace lvdot::test;

// Truth object `truth_id` in every frame; in frame k the prediction id ids[k] sits exactly
// on it, or nothing when ids[k] < 0.
std::pair<std::vector<TruthFrame>, std::vector<ObstacleFrame>> oneObject(
    const std::vector<int>& ids, int truth_id = 1) {
  std::vector<TruthFrame> truth;
  std::vector<ObstacleFrame> out;
  for (int k = 0; k < static_cast<int>(ids.size()); ++k) {
    truth.push_back(truthAt(k, {truth_id}));
    std::vector<Obstacle> obstacles;
    if (ids[k] >= 0) obstacles.push_back(prediction(ids[k], box(3.0 * truth_id)));
    out.push_back(outputFrame(k, obstacles));
  }
  return {truth, out};
}

TEST(EvalAssociation, TrackDroppingOutTwiceHasTwoFragmentations) {
  // Frames: miss, hit, miss, hit, hit, miss, miss, hit(other id), hidden, hit, miss.
  // The leading miss comes before any match and the trailing one never resumes: neither
  // counts. Frame 2 and frames 5-6 are the two interruptions; the id change in frame 7
  // is a switch, not a fragmentation, and the hidden frame 8 breaks nothing.
  auto [truth, out] = oneObject({-1, 4, -1, 4, 4, -1, -1, 5, -1, 5, -1});
  truth[8].objects[0].observable = false;
  out[6].stamp = 50.0;  // no output near frame 6: a miss all the same
  const EvalResult r = evaluate(truth, out);
  EXPECT_EQ(r.tracks.fragmentations, 2);
  EXPECT_EQ(r.id_switches, 1);
  EXPECT_EQ(r.frames_without_output, 1);
  // 5 of 10 observable frames matched: partially tracked.
  EXPECT_EQ(r.tracks.truth_tracks, 1);
  EXPECT_EQ(r.tracks.partially_tracked, 1);
}

TEST(EvalAssociation, MostlyTrackedAndLostBoundaries) {
  // Ten frames; truth id k is matched in its first matched[k] frames. Exactly 80 % is
  // mostly tracked and exactly 20 % partially tracked. Id 6 is seen in 4 frames, all
  // matched, and hidden in the other 6: 100 % of its observable frames. Id 7 is never
  // observable and is no truth track at all.
  const int matched[] = {0, 8, 7, 2, 1, 0, 4};
  std::vector<TruthFrame> truth;
  std::vector<ObstacleFrame> out;
  for (int f = 0; f < 10; ++f) {
    truth.push_back(truthAt(f, {1, 2, 3, 4, 5, 6, 7}));
    truth.back().objects[5].observable = f < 4;
    truth.back().objects[6].observable = false;
    std::vector<Obstacle> obstacles;
    for (int id = 1; id <= 6; ++id)
      if (f < matched[id]) obstacles.push_back(prediction(10 + id, box(3.0 * id)));
    out.push_back(outputFrame(f, obstacles));
  }
  const TrackQuality q = evaluate(truth, out).tracks;
  EXPECT_EQ(q.truth_tracks, 6);
  EXPECT_EQ(q.mostly_tracked, 2);     // ids 1 (80 %) and 6 (4 of 4)
  EXPECT_EQ(q.partially_tracked, 2);  // ids 2 (70 %) and 3 (20 %)
  EXPECT_EQ(q.mostly_lost, 2);        // ids 4 (10 %) and 5 (0 %)
  EXPECT_EQ(q.fragmentations, 0);
}

TEST(EvalAssociation, TrackQualityInJsonAndTable) {
  const auto [truth, out] = oneObject({4, -1, 4, 9});
  const EvalResult r = evaluate(truth, out);
  const nlohmann::json j = toJson(r);
  EXPECT_EQ(j.at("fragmentations").get<long>(), 1);
  EXPECT_EQ(j.at("mostly_tracked").get<long>(), 0);
  EXPECT_EQ(j.at("partially_tracked").get<long>(), 1);  // 3 of 4 frames
  EXPECT_EQ(j.at("mostly_lost").get<long>(), 0);
  EXPECT_EQ(j.at("truth_tracks").get<long>(), 1);
  const std::string table = formatTable(r);
  EXPECT_NE(table.find("fragmentations 1"), std::string::npos) << table;
  EXPECT_NE(table.find("1 truth tracks: 0 mostly tracked, 1 partially tracked, 0 mostly lost"),
            std::string::npos)
      << table;
}

TEST(EvalAssociation, CombineAddsTrackCounts) {
  const auto [ta, oa] = oneObject({4, -1, 4, 4, 4}, 1);
  const auto [tb, ob] = oneObject({-1, -1, 8, -1, -1}, 2);
  const EvalResult c = combine({evaluate(ta, oa), evaluate(tb, ob)});
  EXPECT_EQ(c.tracks.fragmentations, 1);
  EXPECT_EQ(c.tracks.mostly_tracked, 1);
  EXPECT_EQ(c.tracks.partially_tracked, 1);  // 1 of 5 frames is exactly 20 %
  EXPECT_EQ(c.tracks.mostly_lost, 0);
  EXPECT_EQ(c.tracks.truth_tracks, 2);
}

TEST(EvalAssociation, PerfectTracksScoreOne) {
  std::vector<TruthFrame> truth;
  std::vector<ObstacleFrame> out;
  for (int k = 0; k < 5; ++k) {
    truth.push_back({double(k), {object(1, box(0.2 * k)), object(2, box(5.0))}});
    out.push_back(outputFrame(k, {prediction(21, box(5.0)), prediction(11, box(0.2 * k))}));
  }
  const EvalResult r = evaluate(truth, out);
  EXPECT_DOUBLE_EQ(r.hota.hota, 1.0);
  EXPECT_DOUBLE_EQ(r.hota.deta, 1.0);
  EXPECT_DOUBLE_EQ(r.hota.assa, 1.0);
  ASSERT_EQ(r.hota.alphas.size(), 19u);
  for (const HotaAlpha& a : r.hota.alphas) {
    EXPECT_EQ(a.tp, 10) << a.alpha;
    EXPECT_EQ(a.fn + a.fp, 0) << a.alpha;
  }
  EXPECT_EQ(r.tracks.mostly_tracked, 2);
}

TEST(EvalAssociation, IdentityChangeHalvesAssA) {
  // One object over 4 frames, tracked as 10 then as 20, every box exact (IoU 1 at every
  // alpha). Each pair has TPA = 2, FNA = 4 - 2 = 2 (the object's other frames), FPA = 0
  // (the prediction's other frames): A = 2 / 4 = 1/2 for all 4 TPs, so AssA = 1/2,
  // DetA = 1 and HOTA = sqrt(1/2).
  const auto [truth, out] = oneObject({10, 10, 20, 20});
  const EvalResult r = evaluate(truth, out);
  EXPECT_DOUBLE_EQ(r.hota.deta, 1.0);
  EXPECT_DOUBLE_EQ(r.hota.assa, 0.5);
  EXPECT_NEAR(r.hota.hota, std::sqrt(0.5), 1e-12);
  EXPECT_EQ(r.id_switches, 1);
}

TEST(EvalAssociation, SwappedPairOfTracksGivesAThird) {
  // Objects 1 and 2 tracked as 10 and 20 for two frames, then as 20 and 10. Pair (1, 10):
  // TPA 2, FNA 2, FPA 2 (10's frames on object 2): A = 2 / 6 = 1/3; the same for the
  // other three pairs, so AssA = 1/3 while DetA = 1.
  std::vector<TruthFrame> truth;
  std::vector<ObstacleFrame> out;
  for (int k = 0; k < 4; ++k) {
    truth.push_back(truthAt(k, {1, 2}));
    const int a = k < 2 ? 10 : 20, b = k < 2 ? 20 : 10;
    out.push_back(outputFrame(k, {prediction(a, box(3.0)), prediction(b, box(6.0))}));
  }
  const EvalResult r = evaluate(truth, out);
  EXPECT_DOUBLE_EQ(r.hota.deta, 1.0);
  EXPECT_NEAR(r.hota.assa, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.hota.hota, std::sqrt(1.0 / 3.0), 1e-12);
}

TEST(EvalAssociation, NewIdEveryFrameSeparatesDetAFromAssA) {
  // Perfect boxes under a new id in each of 10 frames: every pair has TPA 1, FNA 9,
  // FPA 0, so A = 1/10 and AssA = 0.1, yet DetA = 1. MOTA sees 9 switches out of 10.
  std::vector<int> ids;
  for (int k = 0; k < 10; ++k) ids.push_back(100 + k);
  const auto [truth, out] = oneObject(ids);
  const EvalResult r = evaluate(truth, out);
  EXPECT_DOUBLE_EQ(r.hota.deta, 1.0);
  EXPECT_NEAR(r.hota.assa, 0.1, 1e-12);
  EXPECT_NEAR(r.hota.hota, std::sqrt(0.1), 1e-12);
  EXPECT_NEAR(r.mota, 0.1, 1e-12);
  EXPECT_EQ(r.tracks.fragmentations, 0);
  EXPECT_EQ(r.tracks.mostly_tracked, 1);
}

TEST(EvalAssociation, HotaAveragesOverAlphas) {
  // One frame, the box 0.5 m off: IoU 1/3 passes alpha 0.05 ... 0.30 (6 of 19 values,
  // HOTA_alpha = 1) and fails the other 13 (TP 0, FN 1, FP 1: DetA = AssA = 0).
  const std::vector<TruthFrame> truth{{0.0, {object(1, box(0.0))}}};
  const std::vector<ObstacleFrame> out{outputFrame(0.0, {prediction(1, box(0.5))})};
  const EvalResult r = evaluate(truth, out);
  EXPECT_NEAR(r.hota.hota, 6.0 / 19.0, 1e-12);
  EXPECT_NEAR(r.hota.deta, 6.0 / 19.0, 1e-12);
  EXPECT_NEAR(r.hota.assa, 6.0 / 19.0, 1e-12);
  const HotaAlpha* last = findAlpha(r.hota, 0.30);
  const HotaAlpha* first_miss = findAlpha(r.hota, 0.35);
  ASSERT_TRUE(last && first_miss);
  EXPECT_EQ(last->tp, 1);
  EXPECT_EQ(first_miss->tp, 0);
  EXPECT_EQ(first_miss->fp, 1);
  EXPECT_EQ(first_miss->fn, 1);
}

TEST(EvalAssociation, MatchingPrefersTheGloballyAlignedTrack) {
  // A worked TrackEval example. Object 1 is tracked exactly by 10 in frames 0-3. In
  // frame 4, 10 is 0.2 m off (IoU 0.8 / 1.2 = 2/3) and a one-frame id 20 sits exactly on it.
  // Potential matches (IoU normalised per frame by row sum 5/3 and column sums):
  //   (1, 10): 4 * 1 + (2/3) / (5/3 + 2/3 - 2/3) = 4.4, alignment 4.4 / (5 + 5 - 4.4) = 11/14
  //   (1, 20): 1 / (5/3 + 1 - 1) = 0.6,            alignment 0.6 / (5 + 1 - 0.6) = 1/9
  // Scores in frame 4: 2/3 * 11/14 = 0.52 for 10 against 1/9 for 20, so 10 is matched
  // although 20 overlaps more (a per-frame IoU matching would take 20).
  //   alpha <= 0.65 (13 values): TP 5, FN 0, FP 1; A(1, 10) = 5 / 5: DetA 5/6, AssA 1.
  //   alpha >= 0.70 (6 values):  TP 4, FN 1, FP 2; A(1, 10) = 4 / 6: DetA 4/7, AssA 2/3.
  auto [truth, out] = oneObject({10, 10, 10, 10, 10});
  out[4].obstacles = {prediction(10, box(3.2)), prediction(20, box(3.0))};
  const EvalResult r = evaluate(truth, out);
  const double low = std::sqrt(5.0 / 6.0), high = std::sqrt(4.0 / 7.0 * 2.0 / 3.0);
  EXPECT_NEAR(r.hota.assa, (13.0 + 6.0 * 2.0 / 3.0) / 19.0, 1e-12);
  EXPECT_NEAR(r.hota.deta, (13.0 * 5.0 / 6.0 + 6.0 * 4.0 / 7.0) / 19.0, 1e-12);
  EXPECT_NEAR(r.hota.hota, (13.0 * low + 6.0 * high) / 19.0, 1e-12);
  const HotaAlpha* half = findAlpha(r.hota, 0.5);
  ASSERT_NE(half, nullptr);
  EXPECT_DOUBLE_EQ(half->assa(), 1.0);
  EXPECT_EQ(half->fp, 1);
}

TEST(EvalAssociation, HiddenObjectsAreSetAside) {
  // Object 2 is hidden: an exact box on it is removed with it; one at IoU 1/3 (below
  // 0.5) stays, a false positive at every alpha: DetA 1/2 and AssA 1 throughout.
  const std::vector<TruthFrame> truth{{0.0, {object(1, box(0.0)), object(2, box(5.0), false)}}};
  const EvalResult exact =
      evaluate(truth, {outputFrame(0.0, {prediction(1, box(0.0)), prediction(2, box(5.0))})});
  EXPECT_DOUBLE_EQ(exact.hota.hota, 1.0);
  const EvalResult off =
      evaluate(truth, {outputFrame(0.0, {prediction(1, box(0.0)), prediction(2, box(5.5))})});
  EXPECT_DOUBLE_EQ(off.hota.deta, 0.5);
  EXPECT_DOUBLE_EQ(off.hota.assa, 1.0);
  EXPECT_NEAR(off.hota.hota, std::sqrt(0.5), 1e-12);
  EXPECT_EQ(off.tracks.truth_tracks, 1);
}

TEST(EvalAssociation, EmptyAndMissingOutput) {
  const EvalResult none = evaluate({}, {});
  EXPECT_TRUE(std::isnan(none.hota.hota));
  EXPECT_TRUE(toJson(none).at("hota").is_null());
  EXPECT_EQ(none.tracks.truth_tracks, 0);
  const auto [truth, out] = oneObject({-1, -1, -1});
  const EvalResult missed = evaluate(truth, out);
  EXPECT_DOUBLE_EQ(missed.hota.hota, 0.0);
  EXPECT_DOUBLE_EQ(missed.hota.deta, 0.0);
  EXPECT_EQ(missed.tracks.mostly_lost, 1);
  EXPECT_EQ(missed.tracks.fragmentations, 0);
}

// `scene` with its truth and prediction ids moved by `offset` and its stamps by `shift`.
std::pair<std::vector<TruthFrame>, std::vector<ObstacleFrame>> moved(
    std::pair<std::vector<TruthFrame>, std::vector<ObstacleFrame>> scene, int offset,
    double shift) {
  for (TruthFrame& f : scene.first) {
    f.stamp += shift;
    for (TruthObject& o : f.objects) o.id += offset;
  }
  for (ObstacleFrame& f : scene.second) {
    f.stamp += shift;
    for (Obstacle& o : f.obstacles) o.id += offset;
  }
  return scene;
}

TEST(EvalAssociation, CombineEqualsOneRunOverBoth) {
  auto a = randomScene(21), b = moved(randomScene(22), 1000, 100.0);
  // Some switches and gaps so that every count is exercised.
  for (int k = 10; k < 20; ++k)
    for (Obstacle& o : a.second[k].obstacles) o.id = o.id == 2 ? 5 : o.id == 5 ? 2 : o.id;
  for (int k = 5; k < 9; ++k) b.second[k].obstacles.clear();
  std::vector<TruthFrame> truth = a.first;
  truth.insert(truth.end(), b.first.begin(), b.first.end());
  std::vector<ObstacleFrame> out = a.second;
  out.insert(out.end(), b.second.begin(), b.second.end());
  const EvalResult ra = evaluate(a.first, a.second), rb = evaluate(b.first, b.second);
  const EvalResult whole = evaluate(truth, out), combined = combine({ra, rb});
  EXPECT_GT(whole.tracks.fragmentations, 0);
  EXPECT_EQ(combined.tracks.fragmentations, whole.tracks.fragmentations);
  EXPECT_EQ(combined.tracks.mostly_tracked, whole.tracks.mostly_tracked);
  EXPECT_EQ(combined.tracks.partially_tracked, whole.tracks.partially_tracked);
  EXPECT_EQ(combined.tracks.mostly_lost, whole.tracks.mostly_lost);
  EXPECT_EQ(combined.tracks.truth_tracks, 12);
  EXPECT_EQ(whole.tracks.truth_tracks, 12);
  EXPECT_EQ(combined.id_switches, whole.id_switches);
  ASSERT_EQ(combined.hota.alphas.size(), whole.hota.alphas.size());
  for (std::size_t i = 0; i < whole.hota.alphas.size(); ++i) {
    const HotaAlpha &c = combined.hota.alphas[i], &w = whole.hota.alphas[i];
    EXPECT_EQ(c.tp, w.tp) << w.alpha;
    EXPECT_EQ(c.fn, w.fn) << w.alpha;
    EXPECT_EQ(c.fp, w.fp) << w.alpha;
    EXPECT_NEAR(c.association_sum, w.association_sum, 1e-9) << w.alpha;
  }
  EXPECT_NEAR(combined.hota.hota, whole.hota.hota, 1e-12);
  EXPECT_NEAR(combined.hota.deta, whole.hota.deta, 1e-12);
  EXPECT_NEAR(combined.hota.assa, whole.hota.assa, 1e-12);
  // Not the mean of the two runs' scores: the sums are what add up.
  EXPECT_GT(std::abs(combined.hota.hota - 0.5 * (ra.hota.hota + rb.hota.hota)), 1e-6);
}

TEST(EvalAssociation, HotaInJsonAndTable) {
  const auto [truth, out] = oneObject({4, -1, 4, 9});
  const EvalResult r = evaluate(truth, out);
  const nlohmann::json j = toJson(r);
  EXPECT_DOUBLE_EQ(j.at("hota").get<double>(), r.hota.hota);
  EXPECT_DOUBLE_EQ(j.at("deta").get<double>(), 0.75);
  // A(1, 4) = 2 / (4 + 2 - 2) for 2 TPs, A(1, 9) = 1 / (4 + 1 - 1) for 1.
  EXPECT_NEAR(j.at("assa").get<double>(), (2 * 0.5 + 0.25) / 3.0, 1e-12);
  EXPECT_NEAR(r.hota.hota, std::sqrt(0.75 * 1.25 / 3.0), 1e-12);
  ASSERT_EQ(j.at("hota_alphas").size(), 19u);
  EXPECT_EQ(j.at("hota_alphas")[9].at("alpha").get<double>(), 0.5);
  EXPECT_EQ(j.at("hota_alphas")[9].at("tp").get<long>(), 3);
  const std::string table = formatTable(r);
  EXPECT_NE(table.find("HOTA 0.559  DetA 0.750  AssA 0.417  (AssA@0.5 0.417)"), std::string::npos)
      << table;
}

}  // namespace
}  // namespace lvdot
