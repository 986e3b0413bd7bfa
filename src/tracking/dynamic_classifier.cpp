#include "lvdot/tracking/dynamic_classifier.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace lvdot {

namespace {

int votesIn(std::uint64_t bits, int window) {
  if (window <= 0) return 0;
  const std::uint64_t mask = window >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << window) - 1;
  return std::popcount(bits & mask);
}

}  // namespace

bool isCandidate(double speed, std::optional<double> displaced, int hits,
                 const DynamicConfig& config) {
  if (hits < config.min_hits || !std::isfinite(speed)) return false;
  if (speed <= config.velocity_threshold) return false;
  return !displaced || *displaced >= config.displaced_ratio;
}

void vote(DynamicState& state, bool candidate, bool person, const DynamicConfig& config) {
  state.person_matches = (state.person_matches << 1) | (person ? 1u : 0u);
  state.person =
      state.person || votesIn(state.person_matches, config.person_window) >= config.person_votes;
  candidate = candidate || state.person;
  state.candidates = (state.candidates << 1) | (candidate ? 1u : 0u);
  state.frames_since_candidate =
      candidate ? 0 : std::min(state.frames_since_candidate + 1, 1 << 20);
  if (state.person && config.person_is_dynamic) {
    state.dynamic = true;
  } else if (state.dynamic) {
    state.dynamic = state.frames_since_candidate < config.consistency;
  } else {
    state.dynamic = votesIn(state.candidates, config.rise_window) >= config.rise_votes ||
                    votesIn(state.candidates, config.force_window) >= config.force_frames;
  }
}

std::optional<double> displacedFraction(const Cloud& points, const NeighborGrid& past,
                                        double threshold, const RangeImage* visibility) {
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

// Keeps the clouds of the last frame_skip + reference_scans frames (bounded); the merged
// reference is rebuilt only when its newest frame changes. Cell = 2 × threshold: a query
// then looks at 8 cells instead of 27 (neighbor_grid.hpp).
void SceneHistory::push(long frame, const Cloud& cloud, const Eigen::Vector3d& origin) {
  const std::size_t capacity = static_cast<std::size_t>(std::max(config_.frame_skip, 1)) +
                               static_cast<std::size_t>(std::max(config_.reference_scans, 1));
  Entry entry{frame, {}, origin};
  if (entries_.size() >= capacity) {
    entry.cloud = std::move(entries_.front().cloud);  // recycle the oldest storage
    entries_.pop_front();
  }
  entry.cloud.assign(cloud.begin(), cloud.end());
  entries_.push_back(std::move(entry));
}

PastScene SceneHistory::past(long frame) {
  const long skip = std::max(config_.frame_skip, 1);
  auto newest = entries_.rend();
  for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
    if (frame - it->frame >= skip) {
      newest = it;
      break;
    }
  if (newest == entries_.rend()) return {};
  if (newest->frame != reference_frame_) {
    merged_.clear();
    int used = 0;
    for (auto it = newest; it != entries_.rend() && used < std::max(config_.reference_scans, 1);
         ++it, ++used)
      merged_.insert(merged_.end(), it->cloud.begin(), it->cloud.end());
    reference_.assign(merged_, 2.0 * config_.displacement_threshold);
    // Visibility from the newest reference scan alone: its origin is exact.
    if (config_.visibility_bin_deg > 0.0)
      visibility_.assign(newest->cloud, newest->origin, config_.visibility_bin_deg);
    reference_frame_ = newest->frame;
  }
  return {&reference_, config_.visibility_bin_deg > 0.0 ? &visibility_ : nullptr};
}

}  // namespace lvdot
