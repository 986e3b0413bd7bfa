#include "lvdot/tracking/dynamic_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lvdot/tracking/frame_period.hpp"

namespace lvdot {

namespace {

using Vote = DynamicState::Vote;

// Frames with `field` set among those of the last `window_s` seconds before `stamp`; `slack`
// (stampSlack) keeps a frame exactly window_s old out at every rate: 5 frames at 10 Hz.
int countIn(const std::deque<Vote>& votes, double stamp, double window_s, double slack,
            bool Vote::*field) {
  int count = 0;
  for (auto it = votes.rbegin(); it != votes.rend() && stamp - it->stamp < window_s - slack; ++it)
    count += (*it).*field ? 1 : 0;
  return count;
}

}  // namespace

int framesNeeded(double fraction, double window_s, double period) {
  if (!(period > 0.0)) return std::numeric_limits<int>::max();
  const double frames = fraction * window_s / period;
  if (!(frames < 1e6)) return std::numeric_limits<int>::max();
  return std::max(1, static_cast<int>(std::ceil(frames - 0.25)));
}

double expectedDisplaced(double speed, const DynamicConfig& config) {
  if (!(config.body_width > 0.0)) return 1.0;
  return std::min(1.0, speed * config.reference_age_s / config.body_width);
}

bool isCandidate(double speed, std::optional<double> displaced, int hits,
                 const DynamicConfig& config) {
  if (hits < config.min_hits || !std::isfinite(speed)) return false;
  if (speed <= config.velocity_threshold) return false;
  return !displaced || *displaced >= config.displaced_ratio * expectedDisplaced(speed, config);
}

void vote(DynamicState& state, double stamp, double period, bool candidate, bool person_match,
          const DynamicConfig& config) {
  const double slack = stampSlack(period);
  const double longest =
      std::max({config.rise_window_s, config.force_window_s, config.person_window_s});
  auto& votes = state.votes;
  votes.push_back(Vote{stamp, candidate, person_match});
  while (!votes.empty() &&
         (votes.size() > DynamicState::kMaxVotes || stamp - votes.front().stamp >= longest))
    votes.pop_front();

  // Person: while the matches meet the vote, and person_hold_s after the last that did.
  if (person_match && countIn(votes, stamp, config.person_window_s, slack, &Vote::person_match) >=
                          framesNeeded(config.person_fraction, config.person_window_s, period))
    state.person_until = stamp + config.person_hold_s;
  state.person = stamp < state.person_until + slack;

  // Motion: dynamic while either vote holds, and hold_s after the last candidate frame.
  // Falling on the hold alone while the force vote still holds raised the label again on
  // the next frame (dynamic every other frame until the candidates left the force window).
  if (candidate) state.last_candidate = stamp;
  const bool held = state.moving && stamp - state.last_candidate < config.hold_s - slack;
  state.moving = held ||
                 countIn(votes, stamp, config.rise_window_s, slack, &Vote::candidate) >=
                     framesNeeded(config.rise_fraction, config.rise_window_s, period) ||
                 countIn(votes, stamp, config.force_window_s, slack, &Vote::candidate) >=
                     framesNeeded(config.force_fraction, config.force_window_s, period);
  state.dynamic = state.moving || (state.person && config.person_is_dynamic);
}

namespace {

template <class Reference>
std::optional<double> displacedAgainst(const Cloud& points, const Reference& past, double threshold,
                                       const RangeImage* visibility) {
  int total = 0, displaced = 0;
  for (const Point& p : points) {
    if (!std::isfinite(p.x() + p.y() + p.z())) continue;
    if (past.hasNeighbor(p, threshold)) {
      ++total;
      continue;
    }
    if (visibility && visibility->seen(p, threshold) != RangeImage::Seen::kVisible) continue;
    ++total;
    ++displaced;
  }
  if (total == 0) return std::nullopt;
  return static_cast<double>(displaced) / total;
}

}  // namespace

std::optional<double> displacedFraction(const Cloud& points, const NeighborGrid& past,
                                        double threshold, const RangeImage* visibility) {
  return displacedAgainst(points, past, threshold, visibility);
}

std::optional<double> displacedFraction(const Cloud& points, const CentroidGrid& past,
                                        double threshold, const RangeImage* visibility) {
  return displacedAgainst(points, past, threshold, visibility);
}

std::size_t PastScene::size() const {
  return centroids ? centroids->size() : (grid ? grid->size() : 0);
}

std::optional<double> PastScene::displaced(const Cloud& points, double threshold) const {
  if (centroids) return displacedFraction(points, *centroids, threshold, visibility);
  if (grid) return displacedFraction(points, *grid, threshold, visibility);
  return std::nullopt;
}

// Keeps the clouds of the last reference_age_s + reference_span_s (and one frame more):
// older ones can be part of no later reference. The oldest storage is recycled.
void SceneHistory::push(double stamp, double period, const Cloud& cloud,
                        const Eigen::Vector3d& origin) {
  const double keep = config_.reference_age_s + config_.reference_span_s + std::max(period, 0.0);
  Entry entry{serial_++, stamp, {}, origin};
  while (!entries_.empty() &&
         (entries_.size() >= kMaxScenes || stamp - entries_.front().stamp > keep)) {
    entry.cloud = std::move(entries_.front().cloud);
    entries_.pop_front();
  }
  entry.cloud.assign(cloud.begin(), cloud.end());
  entries_.push_back(std::move(entry));
}

// The merged reference is rebuilt only when its newest entry changes. Cell = 2 × threshold:
// a query then looks at 8 cells instead of 27 (neighbor_grid.hpp). stampSlack on both
// windows: at 10 Hz the scene 5 frames back and the 2 before it.
PastScene SceneHistory::past(double stamp, double period) {
  const double slack = stampSlack(period);
  auto newest = entries_.rend();
  for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
    if (stamp - it->stamp >= config_.reference_age_s - slack) {
      newest = it;
      break;
    }
  if (newest == entries_.rend()) return {};
  if (newest->serial != reference_serial_) {
    merged_.clear();
    for (auto it = newest; it != entries_.rend(); ++it) {
      if (it != newest && !(newest->stamp - it->stamp < config_.reference_span_s - slack)) break;
      merged_.insert(merged_.end(), it->cloud.begin(), it->cloud.end());
    }
    if (config_.reference_voxel > 0.0)
      centroids_.assign(merged_, config_.reference_voxel);
    else
      reference_.assign(merged_, 2.0 * config_.displacement_threshold);
    // Visibility from the newest reference scan alone: its origin is exact.
    if (config_.visibility_bin_deg > 0.0)
      visibility_.assign(newest->cloud, newest->origin, config_.visibility_bin_deg);
    reference_serial_ = newest->serial;
  }
  const RangeImage* visibility = config_.visibility_bin_deg > 0.0 ? &visibility_ : nullptr;
  if (config_.reference_voxel > 0.0) return {nullptr, &centroids_, visibility};
  return {&reference_, nullptr, visibility};
}

}  // namespace lvdot
