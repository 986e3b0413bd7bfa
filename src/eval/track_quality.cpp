#include "lvdot/eval/track_quality.hpp"

namespace lvdot {

TrackQuality operator+(const TrackQuality& a, const TrackQuality& b) {
  return {a.fragmentations + b.fragmentations, a.mostly_tracked + b.mostly_tracked,
          a.partially_tracked + b.partially_tracked, a.mostly_lost + b.mostly_lost,
          a.truth_tracks + b.truth_tracks};
}

void TrackQualityCounter::addFrame(const FrameMatch& match, const std::vector<TruthObject>& truth) {
  std::vector<bool> matched(truth.size(), false);
  for (const auto& pair : match.pairs) matched[pair.second] = true;
  for (std::size_t t = 0; t < truth.size(); ++t) {
    if (!truth[t].observable) continue;  // hidden: changes nothing
    History& h = tracks_[truth[t].id];
    ++h.observed;
    if (!matched[t]) {
      // A miss before the first match is no interruption (py-motmetrics counts only
      // between the first and last match), nor is one at the end that never resumes.
      h.interrupted = h.ever_tracked;
      continue;
    }
    ++h.tracked;
    if (h.interrupted) ++h.fragmentations;
    h.ever_tracked = true;
    h.interrupted = false;
  }
}

TrackQuality TrackQualityCounter::result() const {
  TrackQuality q;
  for (const auto& [id, h] : tracks_) {
    ++q.truth_tracks;
    q.fragmentations += h.fragmentations;
    // Integer comparisons: 80 % and 20 % exactly, no rounding at the boundaries.
    if (5 * h.tracked >= 4 * h.observed)
      ++q.mostly_tracked;
    else if (5 * h.tracked < h.observed)
      ++q.mostly_lost;
    else
      ++q.partially_tracked;
  }
  return q;
}

}  // namespace lvdot
