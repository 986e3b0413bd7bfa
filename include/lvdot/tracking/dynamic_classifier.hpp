#pragma once
// Dynamic identification (paper §III-D): per frame a track is a dynamic *candidate* when it
// moves (filter speed above a threshold) and most of its points are *displaced* (no point
// of the scene cloud of `reference_age_s` earlier lies near them). Votes over the recent
// frames turn candidacy into a stable label; 2D person matches give a person label that
// lasts while they keep coming and `person_hold_s` after. Every window is in seconds and
// applied to the frames' stamps, so the labels follow time, not the sensor's rate.
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>

#include "lvdot/core/cloud.hpp"
#include "lvdot/tracking/centroid_grid.hpp"
#include "lvdot/tracking/neighbor_grid.hpp"
#include "lvdot/tracking/range_image.hpp"

namespace lvdot {

struct DynamicConfig {
  double velocity_threshold = 0.2;  // m/s, filter speed a candidate must exceed
  bool planar_velocity = true;      // speed from vx, vy only (box heights jitter)
  // A point is displaced when no point of the earlier scene lies within this distance. Above
  // the ~0.1 m voxel spacing of the filtered cloud (static surfaces resampled each sweep).
  double displacement_threshold = 0.15;  // m
  // Fraction of a detection's points that must be displaced. The reference votes 0.8 on
  // per-point velocities; against the whole earlier scene a person walking across the view
  // overlaps its own earlier body: at 1 m/s over 0.5 s only ~60-70% of its points are
  // displaced, so 0.8 would miss ordinary walkers. A majority is asked.
  double displaced_ratio = 0.5;
  // ... of what the speed lets move: a body `body_width` wide that moved d = speed ×
  // reference_age_s leaves its earlier place with about min(1, d / body_width) of its
  // points. A walker at 0.55 m/s moves 0.28 m in 0.5 s, half a body: half their points
  // still lie where their body was, and a fixed majority kept such slow walkers static
  // for seconds. The fraction asked is displaced_ratio times that (LiDAR-only F1@0.5 on
  // seeds 1-3 0.821 -> 0.833, fused 0.859 -> 0.861). Static things whose box jitters
  // into a speed have almost no displaced points and stay out. <= 0: displaced_ratio
  // whatever the speed.
  double body_width = 0.5;  // m, whole_box's person diameter
  // Compare with the newest scene cloud at least this old (5 frames at 10 Hz): a walker at
  // 1 m/s has moved 0.5 m, a body width, whatever the rate.
  double reference_age_s = 0.5;
  // ... merged with the scans of this long before it, itself included (3 scans at 10 Hz):
  // a denser reference, with as many points at 20 Hz (half the points a scan) as at 10 Hz.
  double reference_span_s = 0.3;
  // ... and voxel-filtered at this size: a point per voxel, so that the reference's density
  // is set here, not by how many scans went in (6 at 20 Hz, 3 at 10 Hz) or how dense the
  // sensor is. A walker overlaps their own earlier body; against a dense reference every
  // point of the overlap finds a neighbour, against the filtered one fewer do (measured on
  // seeds 1-3: LiDAR F1@0.5 0.778 -> 0.796 at 10 Hz, 0.743 -> 0.766 at 20 Hz; held out
  // 0.799 -> 0.808). A static surface's point lies within voxel / sqrt(2) of a centroid:
  // at most 0.2 keeps that under the 0.15 m threshold. <= 0: the scans' points as they are.
  double reference_voxel = 0.2;  // m
  // A point counts only where that earlier scan could see: where its ray stopped short
  // (the place was hidden behind someone) the point says nothing. < 0 disables.
  double visibility_bin_deg = 2.0;  // degrees per bin of the earlier scan's range image
  // Detections before the speed means anything (one V_t observation): a count of
  // observations, not a time.
  int min_hits = 2;
  // Votes are fractions of the frames a window holds at the sensor's rate (window / frame
  // period, FramePeriod), not counts: 3 candidates are 3 of 5 frames at 10 Hz but 3 of 15
  // at 30 Hz, where a 0.1 s flicker would pass. Nor fractions of the frames the track was
  // seen in, which would let a track born two frames ago rise on 2 of 2.
  // Rise: dynamic once candidates make up rise_fraction of the frames of the last
  // rise_window_s (3 of 5 at 10 Hz: 0.3 s of candidacy), or force_fraction of the last
  // force_window_s (the reference's force-dynamic 10 of 30 frames, which catches candidacy
  // that flickers). The reference asks 15 consecutive candidate frames: 0.5 s at its
  // 30 Hz, 1.5 s at the LiDAR's 10 Hz, too slow for a person walking into the robot's path.
  double rise_window_s = 0.5;
  double rise_fraction = 0.6;
  double force_window_s = 3.0;
  double force_fraction = 1.0 / 3.0;
  // Hold: a dynamic track turns static only once its last candidate frame is this old (the
  // reference's consistency of 15 frames at 10 Hz) and neither vote holds, so a walker who
  // slows down for a moment keeps the label, and the label falls once, not every other
  // frame while the force vote still holds.
  double hold_s = 1.5;
  // Once dynamic, speed alone keeps a track a candidate. The displacement check exists to
  // reject the apparent motion of static things at entry; but a person crossing the view
  // slower than about (width / 2 + threshold) per reference_age_s (~0.8 m/s for 0.5 m)
  // overlaps its own earlier body, has few displaced points, and would lose the label
  // after hold_s.
  bool hold_on_speed = true;
  // Without evidence — none of a detection's points had a verdict, all of them lying where
  // the earlier scan could not see — a frame is no candidate. Such a detection is often
  // structure uncovered by passers-by (a wall strip seen through a moving gap between
  // people), whose apparent motion is fast; speed alone would make it dynamic.
  bool need_displacement_evidence = true;
  bool person_is_dynamic = true;  // a track the 2D check labels a person is dynamic
  // The 2D check labels a person when 2D person matches make up person_fraction of the
  // frames of the last person_window_s (2 of 5 at 10 Hz). One match is not enough: a
  // spurious 2D box, or a person's box while they pass in front of a pillar, would label
  // the pillar. A fraction, not a count: the fused pipeline reuses one 2D box for every
  // tick within boxes_lifetime, so at 20 Hz a count of 2 would be one spurious box.
  double person_window_s = 0.5;
  double person_fraction = 0.4;
  // The label lasts this long after the last match that met the vote, then motion decides
  // again: YOLO loses a person for runs of frames (someone passes in front, they turn,
  // they reach the image edge, the robot turns away) and a planner should not see them
  // switch to static meanwhile; 2 s bridges such runs (a walker passing in front hides
  // someone for ~0.5-1 s) and outlasts hold_s, but a poster matched twice is static again
  // within seconds.
  double person_hold_s = 2.0;
};

// The frames needed for `fraction` of a window of `window_s` seconds at `period` seconds a
// frame: at least 1. A quarter frame of slack keeps jittered periods on the intended count
// (0.6 of 5 frames at 10 Hz is 3 whether the median step is 98 or 102 ms). 0 period:
// unknown rate, never enough (a huge count).
int framesNeeded(double fraction, double window_s, double period);

// Per-track voting state: the track's recent observed frames (stamp and what each said),
// oldest first, bounded by the longest window and by kMaxVotes.
struct DynamicState {
  struct Vote {
    double stamp;
    bool candidate;
    bool person_match;  // the frame's detection matched a 2D person box
  };
  static constexpr std::size_t kMaxVotes = 256;  // 3 s at 85 Hz
  std::deque<Vote> votes;
  double last_candidate = -std::numeric_limits<double>::infinity();
  double person_until = -std::numeric_limits<double>::infinity();  // label held to this stamp
  bool moving = false;                                             // the motion vote's label
  bool person = false;   // labelled a person by the 2D check, until person_until
  bool dynamic = false;  // moving, or a person (person_is_dynamic)
};

// The fraction of a body's points a move at `speed` displaces (body_width above); 1 when
// body_width is off.
double expectedDisplaced(double speed, const DynamicConfig& config);

// Is the track a candidate this frame? `displaced` is the displaced fraction of its points,
// or nullopt when the displacement check is unavailable (then speed alone decides).
bool isCandidate(double speed, std::optional<double> displaced, int hits,
                 const DynamicConfig& config);

// Advances the labels by one observed frame at `stamp` (a clock that never runs
// backwards), with `period` the sensor's frame period (FramePeriod; 0 if unknown).
void vote(DynamicState& state, double stamp, double period, bool candidate, bool person_match,
          const DynamicConfig& config);

// Fraction of the finite points with no neighbour within `threshold` in `past`; nullopt
// when there is no finite point.
// With `visibility`, points whose place the earlier scan could not see are left out.
std::optional<double> displacedFraction(const Cloud& points, const NeighborGrid& past,
                                        double threshold, const RangeImage* visibility = nullptr);
std::optional<double> displacedFraction(const Cloud& points, const CentroidGrid& past,
                                        double threshold, const RangeImage* visibility = nullptr);

// The earlier scene a frame is compared with: its points (reference_voxel <= 0) or its
// voxel centroids, whichever is set, and what its newest scan saw.
struct PastScene {
  const NeighborGrid* grid = nullptr;
  const CentroidGrid* centroids = nullptr;
  const RangeImage* visibility = nullptr;  // null when disabled
  bool empty() const { return grid == nullptr && centroids == nullptr; }
  std::size_t size() const;  // the reference's points
  // displacedFraction against whichever reference is set; nullopt when none is.
  std::optional<double> displaced(const Cloud& points, double threshold) const;
};

// The last scene clouds, as neighbour grids, keyed by stamp. Bounded: it keeps those of
// the last reference_age_s + reference_span_s (and at most kMaxScenes).
class SceneHistory {
 public:
  static constexpr std::size_t kMaxScenes = 96;  // 0.8 s at 120 Hz
  explicit SceneHistory(const DynamicConfig& config) : config_(config) {}
  // `stamp` from a clock that never runs backwards; `origin`: the sensor position the
  // cloud was seen from (world frame).
  void push(double stamp, double period, const Cloud& cloud,
            const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());
  // The union of the scene clouds of reference_span_s ending at the newest one at least
  // reference_age_s older than `stamp`, or null when there is none yet. One sparse scan
  // of a far wall leaves gaps wider than the threshold; a few scans of a non-repeating
  // LiDAR fill them.
  PastScene past(double stamp, double period);
  void clear() {
    entries_.clear();
    reference_serial_ = -1;
  }

 private:
  struct Entry {
    long serial;  // push count: identifies the entry even when stamps repeat
    double stamp;
    Cloud cloud;
    Eigen::Vector3d origin;
  };
  DynamicConfig config_;
  std::deque<Entry> entries_;
  NeighborGrid reference_;  // reference_voxel <= 0
  CentroidGrid centroids_;  // reference_voxel > 0
  RangeImage visibility_;
  Cloud merged_;
  long serial_ = 0;
  long reference_serial_ = -1;  // newest entry in reference_, -1 when empty
};

}  // namespace lvdot
