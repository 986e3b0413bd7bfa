#include <algorithm>
#include <cmath>

#include "lvdot/tracking/tracker.hpp"

// The tracker's bookkeeping of identities: duplicate tracks merged, lost tracks kept and
// revived.
namespace lvdot {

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

// Of two tracks on one object the one matched this frame stays (both matched: the one with
// more detections, then the older): the survivor keeps its id, the other is dropped.
void Tracker::mergeDuplicates(std::vector<char>& matched) {
  if (!(config_.merge_distance > 0.0)) return;
  std::vector<char> drop(tracks_.size(), 0);
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks_.size() && !drop[i]; ++j) {
      if (drop[j]) continue;
      const double d = (tracks_[i].position() - tracks_[j].position()).head<2>().norm();
      if (!(d < config_.merge_distance)) continue;
      const bool keep_i =
          matched[i] != matched[j] ? matched[i] != 0 : tracks_[i].hits() >= tracks_[j].hits();
      drop[keep_i ? j : i] = 1;  // i is the older: birth order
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
