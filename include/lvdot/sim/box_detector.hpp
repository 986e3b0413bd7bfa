#pragma once
// A simulated learned 3D detector (det3d.jsonl, docs/formats.md §3): what a LiDAR network gives
// a tracker, drawn from the truth. Centres scatter more with range, sizes jitter, people
// are missed in bursts (occlusion, a bad viewpoint lasts several frames), clutter comes
// and goes with low scores, and a person is now and then reported twice. Tracking is tuned
// and tested on this, not on clean clusters.
#include <cstdint>
#include <map>
#include <vector>

#include "lvdot/core/rng.hpp"
#include "lvdot/core/types.hpp"

namespace lvdot::sim {

struct BoxDetectorOptions {
  // Centre noise per horizontal axis, σ = center_sigma + center_sigma_per_m × range; the
  // height scatters half as much.
  double center_sigma = 0.04;        // m
  double center_sigma_per_m = 0.01;  // m per m of range
  double size_sigma = 0.08;          // relative, per axis and frame
  // Misses in bursts (a two-state chain per person): in the good state a person is missed
  // with miss_good, in the bad one with miss_bad; the chain enters the bad state with
  // p_enter_bad per frame and leaves it with p_leave_bad (mean burst 1 / p_leave_bad
  // frames). The defaults miss about 11 % of observable people.
  double miss_good = 0.03;
  double miss_bad = 0.8;
  double p_enter_bad = 0.04;
  double p_leave_bad = 0.3;
  bool detect_unobservable = false;  // truth marked not observable is never detected
  // Scores: a clear detection near score_near, falling with range; a detection made in
  // the bad state scores score_bad_drop lower (the low-score true positives).
  double score_near = 0.92;
  double score_per_m = 0.025;
  double score_sigma = 0.06;
  double score_bad_drop = 0.35;
  // Clutter: clutter_sites fixed places (poles, coats, plants) within clutter_radius of the
  // sensor, each reported with clutter_rate per frame at clutter_score ± 0.1; plus random
  // one-frame false positives, Poisson with random_fp_per_frame.
  int clutter_sites = 4;
  double clutter_radius = 8.0;  // m
  double clutter_rate = 0.25;
  double clutter_score = 0.3;
  double random_fp_per_frame = 0.3;
  double random_fp_score = 0.2;
  double duplicate_rate = 0.03;  // a second box 0.2–0.4 m off a detected person
  double max_range = 20.0;       // m, nothing detected farther
};

// Detections for one truth frame at a time, in order; the per-person miss chains and the
// clutter sites live between frames. Boxes are in the world frame with class "person".
class BoxDetector {
 public:
  BoxDetector(const BoxDetectorOptions& options, std::uint64_t seed);

  // `sensor`: where the robot's sensor is (world), for ranges and clutter sites.
  DetectionFrame detect(const TruthFrame& truth, const Eigen::Vector3d& sensor);

 private:
  void placeClutter(const Eigen::Vector3d& sensor);
  void addClutter(const Eigen::Vector3d& sensor, DetectionFrame& out);
  bool missed(int id);

  BoxDetectorOptions options_;
  Rng rng_;
  std::map<int, bool> bad_;  // per truth id: in the bad (missing) state
  struct ClutterSite {
    Eigen::Vector3d center, size;
  };
  std::vector<ClutterSite> sites_;
};

// The truth's observable people as detections, noise removed: the reference input of the
// same tracker (score 0.99, class "person").
DetectionFrame truthBoxes(const TruthFrame& truth);

}  // namespace lvdot::sim
