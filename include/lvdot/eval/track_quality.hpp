#pragma once
// Per-truth-track figures of CLEAR-MOT (as py-motmetrics counts them): fragmentations and
// mostly tracked / partially tracked / mostly lost, from the matches at mot_iou.
//
// Only a truth object's observable frames count: a hidden object is neither a miss nor an
// interruption, the same rule as for TP / FN. A switch to another prediction id still
// counts as tracked (that is an identity switch, not a fragmentation).
#include <map>
#include <vector>

#include "lvdot/core/types.hpp"
#include "lvdot/eval/matching.hpp"

namespace lvdot {

struct TrackQuality {
  long fragmentations = 0;     // tracked -> not tracked -> tracked again, per interruption
  long mostly_tracked = 0;     // truth tracks matched in >= 80 % of their observable frames
  long partially_tracked = 0;  // the others
  long mostly_lost = 0;        // truth tracks matched in < 20 % of their observable frames
  long truth_tracks = 0;       // truth ids with at least one observable frame
};

// Runs are separate sequences, so their truth tracks add up.
TrackQuality operator+(const TrackQuality& a, const TrackQuality& b);

// Follows every truth id over the frames in time order.
class TrackQualityCounter {
 public:
  // One truth frame and its matching at mot_iou (pairs index into `truth`).
  void addFrame(const FrameMatch& match, const std::vector<TruthObject>& truth);
  TrackQuality result() const;

 private:
  struct History {
    long observed = 0;        // observable frames
    long tracked = 0;         // observable frames with a match
    long fragmentations = 0;  // interruptions closed by a later match
    bool ever_tracked = false;
    bool interrupted = false;  // missed since the last match: a fragmentation if it resumes
  };
  std::map<int, History> tracks_;  // by truth id
};

}  // namespace lvdot
