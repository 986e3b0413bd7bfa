#pragma once
// Multi-object tracker and dynamic identification (paper §III-D): 3D detections and the
// frame's scene cloud in, tracked obstacles labelled static or dynamic out (docs/formats.md §4).
//
// Per update: predict every track to the frame's stamp; associate one-to-one (gated
// weighted-cosine cost, Hungarian); fuse matched detections in the constant-acceleration
// filter; coast unmatched tracks, drop them max_coast_seconds after their last match; start tracks
// from unmatched detections; vote static/dynamic; remember the scene cloud for later frames. Scored
// boxes (det3d) are matched in two stages by score (TrackerConfig::high_score).
#include <vector>

#include "lvdot/core/types.hpp"
#include "lvdot/tracking/association.hpp"
#include "lvdot/tracking/dynamic_classifier.hpp"
#include "lvdot/tracking/frame_period.hpp"
#include "lvdot/tracking/kalman_filter.hpp"
#include "lvdot/tracking/track.hpp"

namespace lvdot {

struct TrackerConfig {
  // Seconds a track coasts on prediction after its last match before it dies (8 frames at
  // 10 Hz; the half frame keeps float stamps off the boundary).
  double max_coast_seconds = 0.85;
  // Output size = per-axis median of the last this many detected sizes (<= 64): a count of
  // samples for a robust statistic, not a time window (doubling it at 20 Hz: +0.003 F1).
  int size_window = 10;
  // Coasting tracks are reported (a planner must not forget a person hidden for a moment),
  // but only once they have been detected coast_min_hits times, so that one-frame clutter
  // does not linger in the output while it coasts.
  bool output_coasting = true;
  int coast_min_hits = 3;
  // ... and for at most this long after its last match (2 frames at 10 Hz). A box
  // extrapolated longer is mostly off the person (measured on the simulated presets at
  // 10 Hz: beyond 0.2 s the reported coasting boxes are false positives at IoU 0.5 more
  // often than not); the track itself lives on for max_coast_seconds, so a person seen
  // again keeps their identity.
  double coast_output_s = 0.2;
  // ... or this long (when longer) while no other reported track stands between the sensor
  // (the frame's origin) and the track: in plain view an unseen person is most likely one
  // the detector missed, behind another obstacle one who is hidden (measured on det3d
  // seeds 1, 2: of the boxes coasting 0.3-1 s, 57 % of those in plain view lay on their
  // person, 9 % of those behind another track). Frames whose origin is unknown (NaN: det3d boxes
  // without --bag) keep coast_output_s. 0: off.
  double coast_output_in_view_s = 0.0;
  // Drop the acceleration while coasting: a noisy acceleration extrapolated for 0.8 s
  // drifts far (1 m/s² gives 0.32 m).
  bool coast_constant_velocity = true;
  int max_tracks = 512;  // hard bound on live tracks; surplus births are refused
  // Detection scores (another detector's boxes; lvdot's own detections score 1). Below
  // low_score a box is dropped. A box below high_score is matched in a second stage, after
  // the others, to tracks already seen twice, and never starts a track: a person the
  // detector is unsure of for a moment keeps their track, clutter gets none (ByteTrack).
  double low_score = 0.1;
  double high_score = 0.5;
  // ... and to a track unseen for up to this long (s) too: in a burst of misses a learned
  // detector's rare boxes on the person score low, and a coasting track that takes them
  // keeps its place. 0: tracks seen last frame only.
  double low_score_coast_s = 0.0;
  // m, the planar gate of that second stage, around the prediction and not grown with the
  // time unseen: an unsure box must lie where the track is expected, so that clutter or a
  // neighbour's box cannot drag it off (ByteTrack's stricter second match). 0: the
  // association's box_gate.
  double low_score_gate = 0.0;
  int confirm_hits = 1;  // detections before a track is reported at all
  // ... unless the mean score of its detections is at least this: a person the detector is
  // sure of is reported from the first box (clutter scores low). 0: off.
  double confirm_score = 0.0;
  // A track is reported only while the mean score of its detections so far is at least
  // this: the online form of keeping the tracks whose mean score is high (it looks at no
  // future detection). 0: off.
  double min_mean_score = 0.0;
  // No track is born with its centre this close (planar, m) to a live track's prediction:
  // a duplicate box, or a lost track's detection its own gate just missed, is not a new
  // person.
  double birth_clearance = 0.0;
  // Two live tracks whose centres come this close (planar, m) follow one object: a
  // duplicate box kept the second one alive, and the two would take turns on the person.
  // The one not matched this frame, else the one with fewer detections, is dropped; and
  // before that, a box matched to a track that lies this close to an unmatched track with
  // more detections is handed to that one: the established identity stays. Two people's
  // centres stay apart by their bodies' width (0.4 m and more). 0: off.
  double merge_distance = 0.0;
  // A track unseen for longer than this (s) is not merged away: a person hidden behind
  // another is where their coasting track meets the other's, and is no duplicate. 0: any.
  double merge_max_unseen_s = 0.0;
  // Boxes of one class whose centres lie this close (planar, m) to a higher-scoring box of
  // the frame are its duplicates and dropped before matching (non-maximum suppression by
  // distance): a second box on one person would otherwise feed a second track, or pull a
  // coasting neighbour's track onto that person. 0: off.
  double nms_distance = 0.0;
  // A track that has died (max_coast_seconds unseen) is kept, unreported, this many seconds
  // longer: a detection no live track takes and that would start a track is first matched
  // against these lost tracks (the box gate, grown with the time unseen), and a match
  // revives the lost track with its id. A person hidden behind another for 3 s is the same
  // person. 0: off.
  double reid_seconds = 0.0;
  // s of a track's own positions whose slope starts its predicted path (Track::pathVelocity;
  // measured on crowd seeds 1, 2: 0.3 s gave the smallest mean error 1 s and 2 s ahead, 0.5 and 0.8
  // s more).
  double path_window_s = 0.3;
};

// What the association needs to know of a track at `stamp`.
inline TrackCandidate candidateOf(const Track& t, double stamp) {
  return TrackCandidate{t.expected(), t.velocity().norm(), stamp - t.lastHit(), t.lastSeen()};
}

class Tracker {
 public:
  explicit Tracker(const TrackerConfig& config = {}, const AssociationConfig& association = {},
                   const KalmanConfig& kalman = {}, const DynamicConfig& dynamic = {});

  // One frame. `scene_cloud` is the frame's whole filtered world-frame cloud; null means no
  // cloud this frame (the displacement check is then skipped and speed alone decides).
  ObstacleFrame update(const DetectionFrame& frame, const Cloud* scene_cloud);

  const std::vector<Track>& tracks() const { return tracks_; }
  void reset();

 private:
  double stepSeconds(double stamp);
  std::vector<std::pair<int, int>> match(const std::vector<Measurement>& meas,
                                         const std::vector<int>& detections,
                                         const std::vector<int>& tracks, double dt, double stamp,
                                         bool second_stage = false) const;
  std::vector<std::pair<int, int>> matchInStages(const std::vector<Measurement>& meas, double dt,
                                                 double stamp) const;
  bool clearForBirth(const Measurement& m) const;
  std::vector<Measurement> suppressDuplicates(std::vector<Measurement> meas,
                                              std::vector<const Detection*>& source) const;
  void handOver(std::vector<std::pair<int, int>>& pairs, const std::vector<Measurement>& meas,
                double dt, double stamp) const;
  void mergeDuplicates(std::vector<char>& matched, double stamp);
  void dropTracks(const std::vector<char>& drop, std::vector<char>& matched);
  std::vector<std::pair<int, int>> reidentify(const std::vector<Measurement>& meas,
                                              const std::vector<int>& unmatched,
                                              double stamp) const;
  void classify(Track& track, const Detection& detection, const Measurement& m,
                const PastScene& past, bool have_scene, double stamp);
  ObstacleFrame output(const DetectionFrame& frame, double stamp,
                       const std::vector<char>& matched) const;
  bool shownCoasting(const Track& t, double stamp, double seconds) const;
  bool confirmed(const Track& t) const;

  TrackerConfig config_;
  AssociationConfig association_;
  KalmanConfig kalman_;
  DynamicConfig dynamic_;
  std::vector<Track> tracks_;
  std::vector<Track> lost_;  // died recently; revived by a detection (reid_seconds)
  SceneHistory scenes_;
  FramePeriod period_;
  int next_id_ = 1;
  double last_stamp_ = 0.0;
  bool has_stamp_ = false;
};

}  // namespace lvdot
