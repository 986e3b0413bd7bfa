#pragma once
// The per-frame steps of the metrics (docs/formats.md §6): which output line belongs to a truth
// frame, and the one-to-one IoU matching of its obstacles to the truth objects.
#include <map>
#include <utility>
#include <vector>

#include "lvdot/core/types.hpp"

namespace lvdot {

// Index of the output frame whose stamp is nearest to `stamp` and at most `max_gap`
// seconds away (a 1 µs tolerance absorbs rounding of large ROS stamps), or -1. On a tie
// the earlier frame in `frames` wins. Linear in frames; see StampIndex for many queries.
int nearestFrame(const std::vector<ObstacleFrame>& frames, double stamp, double max_gap);

// Sorted stamps of the output frames for repeated nearest-stamp queries (same result as
// nearestFrame).
class StampIndex {
 public:
  explicit StampIndex(const std::vector<ObstacleFrame>& frames);
  explicit StampIndex(const std::vector<double>& stamps);  // stamps[i] is frame i's
  int nearest(double stamp, double max_gap) const;

 private:
  std::vector<std::pair<double, int>> sorted_;  // (stamp, frame index), stable by index
};

// Outcome of matching one frame at one IoU threshold.
struct FrameMatch {
  std::vector<std::pair<int, int>> pairs;  // (prediction, truth object) with IoU >= tau
  long tp = 0;                             // pairs whose truth object is observable
  long fp = 0;                             // predictions left unmatched
  long fn = 0;                             // observable truth objects left unmatched
  long ignored = 0;                        // pairs on a non-observable object: count neither way
  double distance_sum = 0.0;               // summed centre distance of the true positives
};

// Matches the given predictions (already filtered to the scored ones) to the truth objects
// one-to-one: most pairs with IoU >= tau, then the largest summed IoU (Hungarian
// assignment). Pairs with IoU 0 never match, even for tau <= 0.
FrameMatch matchFrame(const std::vector<Obstacle>& predictions,
                      const std::vector<TruthObject>& truth, double tau);

// CLEAR-MOT's matching (Bernardin and Stiefelhagen 2008; TrackEval's clear.py): a
// correspondence of the previous frame is kept while its IoU still reaches tau, and only
// the rest is matched as matchFrame does. `previous` maps a truth object's id to the
// prediction id it was a true positive of in the previous truth frame. As TrackEval, a
// kept pair weighs 1000 + IoU in the assignment, so another prediction with a larger IoU
// does not take the object over (which would count an identity switch every time two boxes
// overlap one person by turns).
FrameMatch matchFrameKeeping(const std::vector<Obstacle>& predictions,
                             const std::vector<TruthObject>& truth, double tau,
                             const std::map<int, int>& previous);

}  // namespace lvdot
