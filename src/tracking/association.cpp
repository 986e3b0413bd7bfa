#include "lvdot/tracking/association.hpp"

#include <algorithm>
#include <cmath>

#include "lvdot/core/assignment.hpp"
#include "lvdot/core/box.hpp"

namespace lvdot {

double centerGate(const AssociationConfig& config, double speed, double dt, double unseen_before) {
  const double s = std::isfinite(speed) ? std::abs(speed) : 0.0;
  const double t = std::isfinite(dt) ? std::max(dt, 0.0) : 0.0;
  const double u = std::isfinite(unseen_before) ? std::max(unseen_before, 0.0) : 0.0;
  const double gate =
      config.gate_center + config.gate_speed_gain * s * t + config.gate_per_second * u;
  return std::min(gate, config.gate_center_max);
}

bool insideGates(const AssociationConfig& config, const TrackCandidate& track,
                 const FeatureInput& detection, double dt) {
  Eigen::Vector3d d = detection.center - track.expected.center;
  if (config.gate_planar) d.z() = 0.0;
  // The time unseen before this frame: matched on the previous frame, none.
  const double gate = centerGate(config, track.speed, dt, track.unseen_seconds - dt);
  if (!(d.norm() <= gate)) return false;  // also rejects NaN
  const double size_diff = (detection.size - track.expected.size).cwiseAbs().maxCoeff();
  return size_diff <= config.gate_size;
}

namespace {

// Planar distance of p to the segment a–b.
double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

}  // namespace

double boxCost(const AssociationConfig& config, const TrackCandidate& track,
               const FeatureInput& detection) {
  const Eigen::Vector2d d = (detection.center - track.expected.center).head<2>();
  const double unseen =
      std::isfinite(track.unseen_seconds) ? std::max(track.unseen_seconds, 0.0) : 0.0;
  const double gate =
      std::min(config.box_gate + config.box_gate_per_second * unseen, config.box_gate_max);
  const bool from_last_seen =
      config.box_gate_from_last_seen && unseen > 0.0 && track.last_seen.allFinite();
  const double distance =
      from_last_seen ? segmentDistance(detection.center.head<2>(), track.last_seen.head<2>(),
                                       track.expected.center.head<2>())
                     : d.norm();
  if (!(distance <= gate)) return kForbidden;  // also rejects NaN
  const Box3 a{track.expected.center, track.expected.size}, b{detection.center, detection.size};
  if (config.box_min_iou > 0.0 && !(iou(a, b) >= config.box_min_iou)) return kForbidden;
  double change = 0.0, height_change = 0.0;  // relative: largest side's, and the height's
  for (int i = 0; i < 3; ++i) {
    const double big = std::max(track.expected.size[i], detection.size[i]);
    const double rel = big > 0.0 ? std::abs(track.expected.size[i] - detection.size[i]) / big : 0.0;
    change = std::max(change, rel);
    if (i == 2) height_change = rel;
  }
  if (!(height_change <= config.box_max_height_change)) return kForbidden;
  // A Gaussian's negative log-likelihood also grows with its spread: the log term makes a
  // track unseen for a while (wide gate) explain a box less well than one seen just now.
  const double spread = config.box_unseen_weight * 2.0 * std::log(gate / config.box_gate);
  return (distance / gate) * (distance / gate) + config.box_size_weight * change + spread;
}

Eigen::MatrixXd associationCost(const AssociationConfig& config,
                                const std::vector<TrackCandidate>& tracks,
                                const std::vector<FeatureInput>& detections, double dt) {
  Eigen::MatrixXd cost =
      Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(tracks.size()),
                                static_cast<Eigen::Index>(detections.size()), kForbidden);
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const Eigen::Vector3d& anchor = tracks[i].expected.center;
    const Feature ft = makeFeature(tracks[i].expected, anchor, config.feature_weights);
    for (std::size_t j = 0; j < detections.size(); ++j) {
      if (!compatibleClasses(tracks[i].expected.cls, detections[j].cls)) continue;
      if (!(detections[j].num_points > 0.0)) {
        cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
            boxCost(config, tracks[i], detections[j]);
        continue;
      }
      if (!insideGates(config, tracks[i], detections[j], dt)) continue;
      const Feature fd = makeFeature(detections[j], anchor, config.feature_weights);
      const double sim = cosineSimilarity(ft, fd);
      if (sim < config.min_similarity) continue;
      cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = 1.0 - sim;
    }
  }
  return cost;
}

std::vector<std::pair<int, int>> associate(const AssociationConfig& config,
                                           const std::vector<TrackCandidate>& tracks,
                                           const std::vector<FeatureInput>& detections, double dt) {
  const Eigen::MatrixXd cost = associationCost(config, tracks, detections, dt);
  if (config.unmatched_cost > 0.0)
    return solveAssignmentOptional(cost, kForbidden, config.unmatched_cost);
  return solveAssignment(cost, kForbidden);
}

}  // namespace lvdot
