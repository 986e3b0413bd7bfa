#pragma once
// The tracking stages' part of the one list of configuration keys (config_fields.hpp):
// tracker, association, Kalman filter, dynamic identification, predicted paths.
#include "config_range.hpp"
#include "lvdot/config.hpp"

namespace lvdot::config_detail {

template <class V>
void visitTracker(TrackerConfig& c, V& v) {
  v.field("max_coast_seconds", c.max_coast_seconds,
          "s a track coasts on prediction after its last match before it dies", kNonNegative);
  v.field("size_window", c.size_window, "output size = median of this many recent sizes",
          Range{1, 1000});
  v.field("output_coasting", c.output_coasting, "report tracks while they coast");
  v.field("coast_min_hits", c.coast_min_hits, "detections before a track is reported coasting",
          Range{0, 1000});
  v.field("coast_output_s", c.coast_output_s,
          "s after its last match a coasting track is still reported", kNonNegative);
  v.field(
      "coast_output_in_view_s", c.coast_output_in_view_s,
      "s a coasting track is reported while no reported track hides it from the sensor (0: off)",
      kNonNegative);
  v.field("coast_constant_velocity", c.coast_constant_velocity,
          "drop the acceleration while coasting");
  v.field("max_tracks", c.max_tracks, "hard bound on live tracks", Range{1, 100000});
  v.field("low_score", c.low_score, "boxes scoring below this are dropped", kUnit);
  v.field("high_score", c.high_score,
          "boxes below this are matched second, to known tracks only, and start none", kUnit);
  v.field("low_score_coast_s", c.low_score_coast_s,
          "s, a track unseen this long may still take a low-score box", kNonNegative);
  v.field("low_score_gate", c.low_score_gate,
          "m, planar gate of low-score boxes around the prediction (0: box_gate)", kNonNegative);
  v.field("confirm_hits", c.confirm_hits, "detections before a track is reported", Range{1, 1000});
  v.field("confirm_score", c.confirm_score,
          "a track whose mean score is at least this is reported at once (0: off)", kUnit);
  v.field("min_mean_score", c.min_mean_score,
          "a track is reported while its detections' mean score is at least this", kUnit);
  v.field("birth_clearance", c.birth_clearance,
          "m, no track is born this close to a live track's prediction", kNonNegative);
  v.field("merge_distance", c.merge_distance,
          "m, of two tracks this close the one with fewer detections is dropped (0: off)",
          kNonNegative);
  v.field("merge_max_unseen_s", c.merge_max_unseen_s,
          "s, a track unseen longer is not merged away (0: any)", kNonNegative);
  v.field("nms_distance", c.nms_distance,
          "m, a box this close to a higher-scoring box of its class is dropped (0: off)",
          kNonNegative);
  v.field("reid_seconds", c.reid_seconds,
          "s a dead track is kept, unreported, for a detection to revive it (0: off)",
          kNonNegative);
  v.field("path_window_s", c.path_window_s,
          "s of a track's positions whose slope starts its predicted path", kPositive);
}

template <class V>
void visitAssociation(AssociationConfig& c, V& v) {
  v.field("gate_center", c.gate_center, "m, predicted centre to detection centre", kPositive);
  v.field("gate_speed_gain", c.gate_speed_gain, "the centre gate grows by this x speed x dt",
          kNonNegative);
  v.field("gate_per_second", c.gate_per_second,
          "m added to the centre gate per second the track went unseen", kNonNegative);
  v.field("gate_center_max", c.gate_center_max, "m, cap of the centre gate", kPositive);
  v.field("gate_size", c.gate_size, "m, per-axis size difference", kPositive);
  v.field("gate_planar", c.gate_planar, "centre distance in x, y only");
  v.field("feature_weights", c.feature_weights,
          "pos(3), dim(3), len, std(3) weights of the cosine similarity", kNonNegative);
  v.field("min_similarity", c.min_similarity, "pairs below this are never matched",
          Range{-1.0, 1.0});
  v.field("box_gate", c.box_gate, "m, planar centre gate of boxes without points", kPositive);
  v.field("box_gate_per_second", c.box_gate_per_second,
          "m the box gate grows per second the track is unseen", kNonNegative);
  v.field("box_gate_max", c.box_gate_max, "m, cap of the box gate", kPositive);
  v.field("box_min_iou", c.box_min_iou, "3D IoU a box pair needs (0: no IoU gate)", kUnit);
  v.field("box_gate_from_last_seen", c.box_gate_from_last_seen,
          "an unseen track's box distance from the segment last seen -> predicted");
  v.field("box_size_weight", c.box_size_weight,
          "cost per unit of relative size change of a box pair", kNonNegative);
  v.field("box_max_height_change", c.box_max_height_change,
          "largest relative change of height a box pair may show (1: no gate)", kUnit);
  v.field("box_unseen_weight", c.box_unseen_weight,
          "weight of 2 ln(gate / box_gate) added to a box pair's cost: a track unseen for a "
          "while explains a box less well",
          kNonNegative);
  v.field("unmatched_cost", c.unmatched_cost,
          "cost of a track and a detection both left unmatched, against which pairs are weighed "
          "(0: as many pairs as the gates allow)",
          kNonNegative);
}

template <class V>
void visitKalman(KalmanConfig& c, V& v) {
  v.field("p0", c.p0, "initial variance of p, v and a", kPositive);
  v.field("q_pos", c.q_pos, "process noise variance of p per q_dt_ref", kNonNegative);
  v.field("q_vel", c.q_vel, "process noise variance of v per q_dt_ref", kNonNegative);
  v.field("q_acc", c.q_acc, "process noise variance of a per q_dt_ref", kNonNegative);
  v.field("r_pos", c.r_pos, "observation noise variance of P_t, m^2", kPositive);
  v.field("r_vel", c.r_vel, "observation noise variance of V_t, (m/s)^2", kPositive);
  v.field("r_acc", c.r_acc, "observation noise variance of A_t, (m/s^2)^2", kPositive);
  v.field("range_noise_per_m", c.range_noise_per_m,
          "observation sigma grows by this fraction per metre of range (0: off)", kNonNegative);
  v.field("range_noise_ref_m", c.range_noise_ref_m,
          "m, the range at which r_pos, r_vel and r_acc apply as given", kNonNegative);
  v.field("q_dt_ref", c.q_dt_ref, "s, step length Q is given for", kPositive);
  v.field("velocity_window_s", c.velocity_window_s, "s of detection history for V_t and A_t",
          kNonNegative);
  v.field("max_dt", c.max_dt, "s, longer steps are clamped", kPositive);
}

template <class V>
void visitDynamic(DynamicConfig& c, V& v) {
  v.field("velocity_threshold", c.velocity_threshold, "m/s a dynamic candidate must exceed",
          kNonNegative);
  v.field("planar_velocity", c.planar_velocity, "speed from vx, vy only");
  v.field("displacement_threshold", c.displacement_threshold,
          "m, a point farther than this from the earlier scene is displaced", kPositive);
  v.field("displaced_ratio", c.displaced_ratio, "fraction of displaced points a candidate needs",
          kUnit);
  v.field("body_width", c.body_width,
          "m; below body_width / reference_age_s the displaced fraction asked falls with speed "
          "(<= 0: displaced_ratio at every speed)");
  v.field("reference_age_s", c.reference_age_s,
          "s, compare with the newest scene at least this old", kNonNegative);
  v.field("reference_span_s", c.reference_span_s,
          "s of scans ending at that one merged into the reference", kNonNegative);
  v.field("reference_voxel", c.reference_voxel,
          "m, voxel the merged reference is filtered at (<= 0: not filtered)");
  v.field("visibility_bin_deg", c.visibility_bin_deg,
          "deg, bins of the earlier scan's range image (< 0: no visibility check)");
  v.field("min_hits", c.min_hits, "detections before the speed counts", Range{1, 1000});
  v.field("rise_window_s", c.rise_window_s, "s, window of the rise vote", kNonNegative);
  v.field("rise_fraction", c.rise_fraction,
          "dynamic once candidates fill this fraction of rise_window_s's frames", kUnit);
  v.field("force_window_s", c.force_window_s, "s, window of the force vote", kNonNegative);
  v.field("force_fraction", c.force_fraction, "... or this fraction of force_window_s's frames",
          kUnit);
  v.field("hold_s", c.hold_s, "s after its last candidate frame a dynamic track turns static",
          kNonNegative);
  v.field("hold_on_speed", c.hold_on_speed, "once dynamic, speed alone keeps it a candidate");
  v.field("need_displacement_evidence", c.need_displacement_evidence,
          "no candidate when no point of a detection has a displacement verdict");
  v.field("person_is_dynamic", c.person_is_dynamic, "a 2D-confirmed person is dynamic");
  v.field("person_window_s", c.person_window_s, "s, window of the 2D person vote", kNonNegative);
  v.field("person_fraction", c.person_fraction,
          "a person while 2D person matches fill this fraction of person_window_s's frames", kUnit);
  v.field("person_hold_s", c.person_hold_s,
          "s a person stays one after the last match that met the vote", kNonNegative);
}

template <class V>
void visitPrediction(PredictionConfig& c, V& v) {
  v.field("horizon_s", c.horizon_s, "s of predicted path ahead of each frame; 0 = none",
          kNonNegative);
  v.field("step_s", c.step_s, "s between predicted points", kPositive);
  v.field("accel_time_s", c.accel_time_s,
          "s, time constant of the acceleration's decay along the path; 0 = constant velocity",
          kNonNegative);
  v.field("velocity_time_s", c.velocity_time_s,
          "s, time constant of the velocity's decay along the path; 0 = none", kNonNegative);
  v.field("max_accel", c.max_accel, "m/s^2, planar acceleration bound of the path", kNonNegative);
  v.field("max_speed", c.max_speed, "m/s, planar speed bound of the path", kNonNegative);
}

}  // namespace lvdot::config_detail
