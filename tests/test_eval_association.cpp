// Association metrics on hand-computed cases: fragmentations, mostly tracked / partially
// tracked / mostly lost.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "eval_fixtures.hpp"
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

}  // namespace
}  // namespace lvdot
