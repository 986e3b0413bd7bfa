#pragma once
// Gated, one-to-one association of tracks with detections (paper §III-D). The reference
// let every detection pick its best track greedily, so two detections could take one
// track; here the summed cost 1 - similarity is minimised by the Hungarian method.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "lvdot/tracking/features.hpp"

namespace lvdot {

struct AssociationConfig {
  double gate_center = 0.5;      // m, max distance predicted centre <-> detection centre
  double gate_speed_gain = 0.5;  // the centre gate grows by this × speed × Δt
  // m added to the centre gate per second the track went unseen before this frame (a
  // missed frame at 10 Hz: 0.1 m; a count of frames would grow twice as fast at 20 Hz)
  double gate_per_second = 1.0;
  double gate_center_max = 1.5;  // m, the centre gate never exceeds this
  double gate_size = 0.5;        // m, max per-axis difference of smoothed and detected sizes
  bool gate_planar = true;       // centre distance in x, y only (box heights jitter)
  // f = [pos(3), dim(3), len, std(3)]. Positions are relative to the prediction (see
  // features.hpp). pos and dim as the reference; len 0.002 makes a 50-point cluster weigh
  // 0.1, like 0.2 m of box width, so point counts (which change with range and occlusion)
  // mostly break ties; std like dim, as it describes the same shape more finely.
  FeatureWeights feature_weights = {3.0, 3.0, 0.1, 0.5, 0.5, 0.05, 0.002, 0.5, 0.5, 0.05};
  double min_similarity = 0.0;  // pairs below this are never matched
  // Boxes without points (another detector's, det3d.jsonl) have none of the cluster
  // features. Such a pair is gated by the planar centre distance d <= box_gate, a gate that
  // grows with the time since the track was last matched (its prediction is less sure),
  // capped at box_gate_max, and by 3D IoU >= box_min_iou (0: no IoU gate); it costs
  // (d / gate)² + box_size_weight × the largest relative change of a box side. Measured on
  // `lvdot sim`'s det3d.jsonl (see docs/benchmarks.md).
  double box_gate = 1.0;             // m
  double box_gate_per_second = 1.0;  // m per second unseen
  double box_gate_max = 2.0;         // m
  double box_min_iou = 0.0;
  double box_size_weight = 0.5;
  // Largest relative change of a box's height a pair may show (1: no gate). A cart (0.9 m
  // tall) is not a person (1.5-1.9 m): a change of 0.4 or more. The height, as boxes come
  // without yaw: an axis-aligned footprint changes as the object turns, its height does not.
  double box_max_height_change = 1.0;
  // Measure a box's distance to an unseen track from the nearest point of the segment
  // between where it was last seen and where its prediction has it: the person walked on as
  // predicted, stopped, or anything between. A young track's velocity, from a few noisy
  // boxes, can be wrong by metres a second, and people stop at doors and each other.
  bool box_gate_from_last_seen = false;
  // Weight of 2 ln(gate / box_gate) added to a box pair's cost (0: none).
  double box_unseen_weight = 0.0;
  // Cost of leaving a track and a detection both unmatched, against which each pair's cost
  // is weighed (solveAssignmentOptional): a box at the edge of the gate costs 1 + its size
  // term. 0: as many pairs as the gates allow, however poor (two tracks would trade their
  // people to give a newly seen one a track).
  double unmatched_cost = 0.0;
};

// What the association needs to know of a track.
struct TrackCandidate {
  FeatureInput expected;        // predicted centre, smoothed size, last len and std
  double speed = 0.0;           // m/s
  double unseen_seconds = 0.0;  // since the track's last match
  Eigen::Vector3d last_seen = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

constexpr double kForbidden = 1e9;

// Two class labels may name one object unless both are given and differ: a person is no
// car, and a box without a class matches anything.
inline bool compatibleClasses(const std::string& a, const std::string& b) {
  return a.empty() || b.empty() || a == b;
}

// Centre gate of a track: grows with its speed·Δt and the seconds it went unseen before
// this frame's step Δt, capped.
double centerGate(const AssociationConfig& config, double speed, double dt, double unseen_before);
// Gate and cost of a box without points (see AssociationConfig::box_gate); kForbidden
// outside the gates.
double boxCost(const AssociationConfig& config, const TrackCandidate& track,
               const FeatureInput& detection);
// Whether a detection lies inside a track's gates.
bool insideGates(const AssociationConfig& config, const TrackCandidate& track,
                 const FeatureInput& detection, double dt);
// Cost matrix (tracks × detections) of 1 - cosine similarity (boxCost for a detection
// without points); pairs outside the gates, or of different classes, get `kForbidden`.
Eigen::MatrixXd associationCost(const AssociationConfig& config,
                                const std::vector<TrackCandidate>& tracks,
                                const std::vector<FeatureInput>& detections, double dt);
// One-to-one pairs (track index, detection index), sorted by track.
std::vector<std::pair<int, int>> associate(const AssociationConfig& config,
                                           const std::vector<TrackCandidate>& tracks,
                                           const std::vector<FeatureInput>& detections, double dt);

}  // namespace lvdot
