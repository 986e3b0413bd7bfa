#include "lvdot/tracking/tracker.hpp"

#include "lvdot/tracking/line_of_sight.hpp"

#include <algorithm>
#include <cmath>

namespace lvdot {

Tracker::Tracker(const TrackerConfig& config, const AssociationConfig& association,
                 const KalmanConfig& kalman, const DynamicConfig& dynamic)
    : config_(config),
      association_(association),
      kalman_(kalman),
      dynamic_(dynamic),
      scenes_(dynamic) {}

void Tracker::reset() {
  tracks_.clear();
  lost_.clear();
  scenes_.clear();
  period_.clear();
  next_id_ = 1;
  last_stamp_ = 0.0;
  has_stamp_ = false;
}

// Seconds since the previous frame. The internal clock never runs backwards: a stamp that
// is not finite or older than the last one gives Δt = 0 (no motion, no velocity baseline).
double Tracker::stepSeconds(double stamp) {
  if (!std::isfinite(stamp)) return 0.0;
  if (!has_stamp_) {
    has_stamp_ = true;
    last_stamp_ = stamp;
    return 0.0;
  }
  const double dt = std::max(stamp - last_stamp_, 0.0);
  last_stamp_ = std::max(last_stamp_, stamp);
  period_.add(dt);
  return dt;
}

// One Hungarian assignment of the given detections to the given tracks (indices into
// meas and tracks_); pairs are returned as (track index, detection index).
std::vector<std::pair<int, int>> Tracker::match(const std::vector<Measurement>& meas,
                                                const std::vector<int>& detections,
                                                const std::vector<int>& tracks, double dt,
                                                double stamp, bool second_stage) const {
  std::vector<TrackCandidate> candidates;
  candidates.reserve(tracks.size());
  for (const int i : tracks) {
    const Track& t = tracks_[static_cast<std::size_t>(i)];
    // The second stage's gate is not grown with the time unseen (low_score_gate).
    candidates.push_back(second_stage ? TrackCandidate{t.expected(), t.velocity().norm()}
                                      : candidateOf(t, stamp));
  }
  std::vector<FeatureInput> inputs;
  inputs.reserve(detections.size());
  for (const int j : detections) {
    const Measurement& m = meas[static_cast<std::size_t>(j)];
    inputs.push_back(featureOf(m));
  }
  std::vector<std::pair<int, int>> pairs;
  AssociationConfig association = association_;
  if (second_stage && config_.low_score_gate > 0.0) association.box_gate = config_.low_score_gate;
  for (const auto& [ti, dj] : associate(association, candidates, inputs, dt))
    pairs.emplace_back(tracks[static_cast<std::size_t>(ti)],
                       detections[static_cast<std::size_t>(dj)]);
  return pairs;
}

// Confident detections against every track first; then the unsure ones against the
// tracks still unmatched that were seen more than once and last frame too (or within
// low_score_coast_s), in the ungrown gate: a coasting track, its gate grown, would be
// dragged onto clutter.
std::vector<std::pair<int, int>> Tracker::matchInStages(const std::vector<Measurement>& meas,
                                                        double dt, double stamp) const {
  std::vector<int> high, low, all_tracks;
  for (std::size_t j = 0; j < meas.size(); ++j)
    (meas[j].score >= config_.high_score ? high : low).push_back(static_cast<int>(j));
  for (std::size_t i = 0; i < tracks_.size(); ++i) all_tracks.push_back(static_cast<int>(i));
  std::vector<std::pair<int, int>> pairs = match(meas, high, all_tracks, dt, stamp);
  if (low.empty()) return pairs;
  std::vector<char> taken(tracks_.size(), 0);
  for (const auto& p : pairs) taken[static_cast<std::size_t>(p.first)] = 1;
  std::vector<int> rest;
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    if (!taken[i] && tracks_[i].hits() >= 2 &&
        (tracks_[i].missed() == 0 ||
         stamp - tracks_[i].lastHit() <= config_.low_score_coast_s + stampSlack(period_.seconds())))
      rest.push_back(static_cast<int>(i));
  for (const auto& p : match(meas, low, rest, dt, stamp, true)) pairs.push_back(p);
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

bool Tracker::clearForBirth(const Measurement& m) const {
  if (m.score < config_.high_score) return false;
  if (!(config_.birth_clearance > 0.0)) return true;
  for (const Track& t : tracks_)
    if ((t.position() - m.box.center).head<2>().norm() < config_.birth_clearance) return false;
  return true;
}

// Entry needs speed and displaced points; once dynamic, speed alone (hold_on_speed). With no
// cloud this frame, or a detection without points (boxes-only input), speed alone decides.
// With clouds but none reference_age_s old yet (start-up) there is no candidate: better to
// wait for the check than to trust the early, noisy speed; so with points none of which the
// check could judge (need_displacement_evidence).
void Tracker::classify(Track& track, const Detection& detection, const Measurement& m,
                       const PastScene& past, bool have_scene, double stamp) {
  const Eigen::Vector3d v = track.velocity();
  const double speed = dynamic_.planar_velocity ? v.head<2>().norm() : v.norm();
  const bool speed_alone = !have_scene || (dynamic_.hold_on_speed && track.dynamic().dynamic);
  bool candidate = false;
  if (speed_alone) {
    candidate = isCandidate(speed, std::nullopt, track.hits(), dynamic_);
  } else if (!past.empty()) {
    const auto displaced = past.displaced(detection.points, dynamic_.displacement_threshold);
    const bool no_verdict =
        !displaced && !detection.points.empty() && dynamic_.need_displacement_evidence;
    candidate = !no_verdict && isCandidate(speed, displaced, track.hits(), dynamic_);
  }
  vote(track.dynamic(), stamp, period_.seconds(), candidate, m.person, dynamic_);
}

ObstacleFrame Tracker::update(const DetectionFrame& frame, const Cloud* scene_cloud) {
  const double dt = stepSeconds(frame.stamp);
  const double stamp = last_stamp_;  // monotonic clock used for velocity baselines
  for (Track& t : tracks_) t.predict(dt, config_.coast_constant_velocity && t.missed() > 0);
  for (Track& t : lost_) t.predict(dt, true);

  std::vector<Measurement> meas;
  std::vector<const Detection*> source;
  for (const Detection& d : frame.detections) {
    Measurement m = measure(d);
    m.range = (d.box.center - frame.origin).head<2>().norm();
    if (!trackable(m) || m.score < config_.low_score) continue;
    meas.push_back(m);
    source.push_back(&d);
  }
  meas = suppressDuplicates(std::move(meas), source);

  const bool have_scene = scene_cloud != nullptr;
  const PastScene past = have_scene ? scenes_.past(stamp, period_.seconds()) : PastScene{};
  std::vector<char> track_matched(tracks_.size(), 0), det_matched(meas.size(), 0);
  std::vector<std::pair<int, int>> pairs = matchInStages(meas, dt, stamp);
  handOver(pairs, meas, dt, stamp);
  for (const auto& [ti, dj] : pairs) {
    tracks_[ti].update(meas[dj], stamp);
    classify(tracks_[ti], *source[dj], meas[dj], past, have_scene, stamp);
    track_matched[ti] = det_matched[dj] = 1;
  }

  // Coast or drop the unmatched tracks, compacting in place (order kept: birth order).
  std::vector<char> matched;
  matched.reserve(tracks_.size() + meas.size());
  std::size_t alive = 0;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (!track_matched[i]) tracks_[i].markMissed();
    if (stamp - tracks_[i].lastHit() > config_.max_coast_seconds) {
      if (config_.reid_seconds > 0.0 && tracks_[i].hits() >= config_.confirm_hits)
        lost_.push_back(std::move(tracks_[i]));
      continue;
    }
    if (alive != i) tracks_[alive] = std::move(tracks_[i]);
    matched.push_back(track_matched[i]);
    ++alive;
  }
  tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(alive), tracks_.end());
  mergeDuplicates(matched, stamp);

  std::vector<int> unborn;
  for (std::size_t j = 0; j < meas.size(); ++j)
    if (!det_matched[j] && clearForBirth(meas[j])) unborn.push_back(static_cast<int>(j));
  std::vector<char> revived(lost_.size(), 0);
  for (const auto& [li, dj] : reidentify(meas, unborn, stamp)) {
    lost_[li].update(meas[dj], stamp);
    classify(lost_[li], *source[dj], meas[dj], past, have_scene, stamp);
    tracks_.push_back(std::move(lost_[li]));
    matched.push_back(1);
    revived[li] = 1;
    det_matched[dj] = 1;
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < lost_.size(); ++i) {
    if (revived[i] || stamp - lost_[i].lastHit() > config_.max_coast_seconds + config_.reid_seconds)
      continue;
    if (kept != i) lost_[kept] = std::move(lost_[i]);
    ++kept;
  }
  lost_.erase(lost_.begin() + static_cast<std::ptrdiff_t>(kept), lost_.end());

  for (const int j : unborn) {
    // Checked again: a box next to one born a moment ago in this loop is its duplicate.
    if (det_matched[j] || static_cast<int>(tracks_.size()) >= config_.max_tracks ||
        !clearForBirth(meas[j]))
      continue;
    tracks_.emplace_back(next_id_++, meas[j], stamp, kalman_, config_.size_window,
                         config_.path_window_s);
    classify(tracks_.back(), *source[j], meas[j], past, have_scene, stamp);
    matched.push_back(1);
  }

  if (have_scene) scenes_.push(stamp, period_.seconds(), *scene_cloud, frame.origin);
  return output(frame, stamp, matched);
}

// Whether coasting track `t` is still reported `seconds` after its last match. stampSlack
// keeps a track unseen for exactly that long shown at every rate (2 frames at 10 Hz for
// 0.2 s, 4 at 20 Hz).
bool Tracker::shownCoasting(const Track& t, double stamp, double seconds) const {
  return config_.output_coasting && t.hits() >= config_.coast_min_hits &&
         stamp - t.lastHit() < seconds + stampSlack(period_.seconds());
}

// Reported at all: detected confirm_hits times, with a high enough mean score.
bool Tracker::confirmed(const Track& t) const {
  const bool sure = config_.confirm_score > 0.0 && t.meanScore() >= config_.confirm_score;
  return (t.hits() >= config_.confirm_hits || sure) && t.meanScore() >= config_.min_mean_score;
}

// `stamp`: the monotonic clock. A track coasting longer than coast_output_s is reported
// while no track reported by the short rule hides it from the frame's origin (0.2 m: a
// neighbour at the person's own range, or just off the line of sight, does not).
ObstacleFrame Tracker::output(const DetectionFrame& frame, double stamp,
                              const std::vector<char>& matched) const {
  ObstacleFrame out;
  out.stamp = frame.stamp;
  const bool in_view_rule =
      frame.origin.allFinite() && config_.coast_output_in_view_s > config_.coast_output_s;
  std::vector<char> shown(tracks_.size(), 0);
  std::vector<Box3> occluders;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const Track& t = tracks_[i];
    shown[i] = (matched[i] || shownCoasting(t, stamp, config_.coast_output_s)) && confirmed(t);
    if (shown[i] && in_view_rule) occluders.push_back(t.box());
  }
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const Track& t = tracks_[i];
    if (!shown[i] && in_view_rule && confirmed(t) &&
        shownCoasting(t, stamp, config_.coast_output_in_view_s))
      shown[i] = !hiddenBehind(frame.origin, t.box(), occluders, 0.2);
    if (!shown[i]) continue;
    Obstacle o;
    o.id = t.id();
    o.box = t.box();
    o.velocity = t.velocity();
    o.acceleration = t.acceleration();
    o.motion_cov = t.covariance();
    o.path_velocity = t.pathVelocity();
    o.dynamic = t.dynamic().dynamic;
    o.person = t.dynamic().person;
    o.age = t.age();
    out.obstacles.push_back(o);
  }
  return out;
}

}  // namespace lvdot
