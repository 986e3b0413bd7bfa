#include <algorithm>
#include <cmath>

#include "lvdot/tracking/tracker.hpp"

// The tracker's bookkeeping of identities: duplicate tracks merged, lost tracks kept and
// revived.
namespace lvdot {

// Non-maximum suppression by planar distance, per class: the best-scoring box of a cluster
// stays (on a tie the earlier), the order of the rest is kept. `source` follows `meas`.
std::vector<Measurement> Tracker::suppressDuplicates(std::vector<Measurement> meas,
                                                     std::vector<const Detection*>& source) const {
  if (!(config_.nms_distance > 0.0) || meas.size() < 2) return meas;
  std::vector<std::size_t> by_score(meas.size());
  for (std::size_t i = 0; i < meas.size(); ++i) by_score[i] = i;
  std::stable_sort(by_score.begin(), by_score.end(),
                   [&](std::size_t a, std::size_t b) { return meas[a].score > meas[b].score; });
  std::vector<char> keep(meas.size(), 0);
  std::vector<std::size_t> kept;
  for (const std::size_t i : by_score) {
    bool duplicate = false;
    for (const std::size_t k : kept) {
      const double d = (meas[i].box.center - meas[k].box.center).head<2>().norm();
      if (meas[i].cls == meas[k].cls && d < config_.nms_distance) {
        duplicate = true;
        break;
      }
    }
    if (duplicate) continue;
    keep[i] = 1;
    kept.push_back(i);
  }
  std::vector<Measurement> out;
  std::vector<const Detection*> out_source;
  for (std::size_t i = 0; i < meas.size(); ++i) {
    if (!keep[i]) continue;
    out.push_back(std::move(meas[i]));
    out_source.push_back(source[i]);
  }
  source = std::move(out_source);
  return out;
}

// Removes the flagged tracks, keeping `matched` (one flag per track) in step.
void Tracker::dropTracks(const std::vector<char>& drop, std::vector<char>& matched) {
  std::size_t alive = 0;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (drop[i]) continue;
    if (alive != i) {
      tracks_[alive] = std::move(tracks_[i]);
      matched[alive] = matched[i];
    }
    ++alive;
  }
  tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(alive), tracks_.end());
  matched.resize(alive);
}

// A box matched to a young track but lying within merge_distance of an unmatched track
// with more detections, and inside the association's gates for it, goes to that one (the
// closest such), and the young track is left unmatched for mergeDuplicates to drop: of two
// tracks on one person the established identity survives, whichever won the assignment.
void Tracker::handOver(std::vector<std::pair<int, int>>& pairs,
                       const std::vector<Measurement>& meas, double dt, double stamp) const {
  if (!(config_.merge_distance > 0.0)) return;
  std::vector<char> taken(tracks_.size(), 0);
  for (const auto& p : pairs) taken[static_cast<std::size_t>(p.first)] = 1;
  for (auto& [ti, dj] : pairs) {
    const Measurement& m = meas[static_cast<std::size_t>(dj)];
    const Eigen::Vector3d& c = m.box.center;
    int best = -1;
    double best_d = config_.merge_distance;
    for (std::size_t k = 0; k < tracks_.size(); ++k) {
      if (taken[k] || tracks_[k].hits() <= tracks_[static_cast<std::size_t>(ti)].hits() ||
          !compatibleClasses(tracks_[k].cls(), m.cls))
        continue;
      const double d = (tracks_[k].position() - c).head<2>().norm();
      if (!(d < best_d)) continue;
      // The association's own gates too: a coasting pusher's track that drifts over the
      // cart ahead must not take the cart's box.
      const Eigen::MatrixXd cost =
          associationCost(association_, {candidateOf(tracks_[k], stamp)}, {featureOf(m)}, dt);
      if (cost(0, 0) < kForbidden) best = static_cast<int>(k), best_d = d;
    }
    if (best < 0) continue;
    taken[static_cast<std::size_t>(ti)] = 0;
    taken[static_cast<std::size_t>(best)] = 1;
    ti = best;
  }
  std::sort(pairs.begin(), pairs.end());
}

// Of two tracks on one object the one matched this frame stays (both matched: the one with
// more detections, then the older): the survivor keeps its id, the other is dropped. A
// track unseen for more than merge_max_unseen_s is spared: a hidden person, not a duplicate.
void Tracker::mergeDuplicates(std::vector<char>& matched, double stamp) {
  if (!(config_.merge_distance > 0.0)) return;
  std::vector<char> drop(tracks_.size(), 0);
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks_.size() && !drop[i]; ++j) {
      if (drop[j]) continue;
      const double d = (tracks_[i].position() - tracks_[j].position()).head<2>().norm();
      if (!(d < config_.merge_distance)) continue;
      const bool keep_i =
          matched[i] != matched[j] ? matched[i] != 0 : tracks_[i].hits() >= tracks_[j].hits();
      const std::size_t gone = keep_i ? j : i;  // i is the older: birth order
      if (config_.merge_max_unseen_s > 0.0 &&
          stamp - tracks_[gone].lastHit() > config_.merge_max_unseen_s)
        continue;  // hidden, not seen twice
      drop[gone] = 1;
    }
  }
  dropTracks(drop, matched);
}

// Lost tracks against the detections that would start tracks (indices into meas): the
// association's gates and costs, the unseen time growing the gate. Pairs (lost, meas).
std::vector<std::pair<int, int>> Tracker::reidentify(const std::vector<Measurement>& meas,
                                                     const std::vector<int>& unmatched,
                                                     double stamp) const {
  if (lost_.empty() || unmatched.empty()) return {};
  std::vector<TrackCandidate> candidates;
  for (const Track& t : lost_) candidates.push_back(candidateOf(t, stamp));
  std::vector<FeatureInput> inputs;
  for (const int j : unmatched) {
    const Measurement& m = meas[static_cast<std::size_t>(j)];
    inputs.push_back(featureOf(m));
  }
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [li, uj] : associate(association_, candidates, inputs, 0.0))
    pairs.emplace_back(li, unmatched[static_cast<std::size_t>(uj)]);
  return pairs;
}

}  // namespace lvdot
