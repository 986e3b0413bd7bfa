#pragma once
// Dynamic identification (paper §III-D): per frame a track is a dynamic *candidate* when the
// 2D check saw a person in it, or when it moves (filter speed above a threshold) and most of
// its points are *displaced* (no point of the scene cloud of `frame_skip` frames earlier
// lies near them). Votes over recent frames turn candidacy into a stable label.
#include <cstdint>
#include <deque>
#include <optional>

#include "lvdot/core/cloud.hpp"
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
  // overlaps its own earlier body: at 1 m/s over 5 frames (0.5 s at 10 Hz) only ~60-70% of
  // its points are displaced, so 0.8 would miss ordinary walkers. A majority is asked.
  double displaced_ratio = 0.5;
  int frame_skip = 5;       // compare with the scene cloud of this many frames earlier
  int reference_scans = 3;  // ... merged with this many scans before it (a denser reference)
  // A point counts only where that earlier scan could see: where its ray stopped short
  // (the place was hidden behind someone) the point says nothing. < 0 disables.
  double visibility_bin_deg = 2.0;  // degrees per bin of the earlier scan's range image
  int min_hits = 2;  // detections before the speed means anything (one V_t observation)
  // Rise: dynamic once >= rise_votes of the track's last rise_window observed frames were
  // candidates (3 of 5: 0.3 s at 10 Hz), or >= force_frames of its last force_window (the
  // reference's force-dynamic 10 of 30, which catches candidacy that flickers).
  // The reference asks 15 consecutive candidate frames: 0.5 s at its 30 Hz, 1.5 s at the
  // LiDAR's 10 Hz, too slow for a person walking into the robot's path.
  int rise_votes = 3;
  int rise_window = 5;
  int force_frames = 10;
  int force_window = 30;  // at most 64
  // Hold: a dynamic track turns static only after this many observed frames in a row
  // without candidacy (the reference's consistency 15), so a walker who slows down for a
  // moment keeps the label.
  int consistency = 15;
  // Once dynamic, speed alone keeps a track a candidate. The displacement check exists to
  // reject the apparent motion of static things at entry; but a person crossing the view
  // slower than about (width / 2 + threshold) per frame_skip frames (~0.8 m/s for 0.5 m at
  // 10 Hz) overlaps its own earlier body, has few displaced points, and would lose the
  // label after `consistency` frames.
  bool hold_on_speed = true;
  // Without evidence — none of a detection's points had a verdict, all of them lying where
  // the earlier scan could not see — a frame is no candidate. Such a detection is often
  // structure uncovered by passers-by (a wall strip seen through a moving gap between
  // people), whose apparent motion is fast; speed alone would make it dynamic.
  bool need_displacement_evidence = true;
  bool person_is_dynamic = true;  // a track the 2D check confirmed as a person is dynamic
  // The 2D check confirms a person after person_votes of the track's last person_window
  // observed frames matched a person box. One match is not enough: a spurious 2D box, or
  // a person's box while they pass in front of a pillar, would label the pillar for good.
  int person_votes = 2;
  int person_window = 5;  // at most 64
};

// Per-track voting state. The history is a bit mask of the last 64 observed frames (bit 0 =
// newest), bounded by construction.
struct DynamicState {
  std::uint64_t candidates = 0;
  std::uint64_t person_matches = 0;  // frames whose detection matched a 2D person box
  int frames_since_candidate = 1 << 20;
  bool dynamic = false;
  bool person = false;  // confirmed by the 2D check (person_votes in person_window), for good
};

// Is the track a candidate this frame? `displaced` is the displaced fraction of its points,
// or nullopt when the displacement check is unavailable (then speed alone decides).
bool isCandidate(double speed, std::optional<double> displaced, int hits,
                 const DynamicConfig& config);

// Advances the label by one observed frame.
void vote(DynamicState& state, bool candidate, bool person, const DynamicConfig& config);

// Fraction of the finite points with no neighbour within `threshold` in `past`; nullopt
// when there is no finite point.
// With `visibility`, points whose place the earlier scan could not see are left out.
std::optional<double> displacedFraction(const Cloud& points, const NeighborGrid& past,
                                        double threshold, const RangeImage* visibility = nullptr);

// The earlier scene a frame is compared with.
struct PastScene {
  const NeighborGrid* grid = nullptr;
  const RangeImage* visibility = nullptr;  // null when disabled
};

// The last few scene clouds, as neighbour grids, keyed by frame number. Bounded: it keeps
// frame_skip + 1 entries.
class SceneHistory {
 public:
  explicit SceneHistory(const DynamicConfig& config) : config_(config) {}
  // `origin`: the sensor position the cloud was seen from (world frame).
  void push(long frame, const Cloud& cloud,
            const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());
  // The union of the `reference_scans` newest scene clouds at least frame_skip frames older
  // than `frame`, or null when there is none yet. One sparse scan of a far wall leaves
  // gaps wider than the threshold; a few scans of a non-repeating LiDAR fill them.
  PastScene past(long frame);
  void clear() {
    entries_.clear();
    reference_frame_ = -1;
  }

 private:
  struct Entry {
    long frame;
    Cloud cloud;
    Eigen::Vector3d origin;
  };
  DynamicConfig config_;
  std::deque<Entry> entries_;
  NeighborGrid reference_;
  RangeImage visibility_;
  Cloud merged_;
  long reference_frame_ = -1;  // newest frame in reference_, -1 when empty
};

}  // namespace lvdot
