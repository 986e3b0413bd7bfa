#include "lvdot/eval/matching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lvdot/core/assignment.hpp"
#include "lvdot/core/box.hpp"

namespace lvdot {

namespace {
// Stamps near 1.7e9 s are resolved to about 2.4e-7 s; a gap written as 0.06 s may come
// out a few ulps larger.
constexpr double kStampTolerance = 1e-6;

bool within(double gap, double max_gap) {
  return gap <= max_gap + kStampTolerance;
}
}  // namespace

int nearestFrame(const std::vector<ObstacleFrame>& frames, double stamp, double max_gap) {
  int best = -1;
  double best_gap = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
    const double gap = std::abs(frames[i].stamp - stamp);
    if (within(gap, max_gap) && gap < best_gap) {
      best = i;
      best_gap = gap;
    }
  }
  return best;
}

namespace {
std::vector<double> stampsOf(const std::vector<ObstacleFrame>& frames) {
  std::vector<double> stamps;
  stamps.reserve(frames.size());
  for (const ObstacleFrame& f : frames) stamps.push_back(f.stamp);
  return stamps;
}
}  // namespace

StampIndex::StampIndex(const std::vector<ObstacleFrame>& frames) : StampIndex(stampsOf(frames)) {}

StampIndex::StampIndex(const std::vector<double>& stamps) {
  sorted_.reserve(stamps.size());
  for (int i = 0; i < static_cast<int>(stamps.size()); ++i)
    if (std::isfinite(stamps[i])) sorted_.emplace_back(stamps[i], i);
  std::sort(sorted_.begin(), sorted_.end());
}

int StampIndex::nearest(double stamp, double max_gap) const {
  if (!std::isfinite(stamp)) return -1;
  // Candidates: the frames with the largest stamp below and the smallest stamp at or above.
  const auto hi = std::lower_bound(sorted_.begin(), sorted_.end(),
                                   std::make_pair(stamp, std::numeric_limits<int>::min()));
  int best = -1;
  double best_gap = std::numeric_limits<double>::infinity();
  auto consider = [&](double s, int index) {
    const double gap = std::abs(s - stamp);
    if (!within(gap, max_gap)) return;
    if (gap < best_gap || (gap == best_gap && index < best)) {
      best = index;
      best_gap = gap;
    }
  };
  if (hi != sorted_.end()) {
    // Equal stamps: the first of them in sorted order has the lowest index.
    consider(hi->first, hi->second);
  }
  if (hi != sorted_.begin()) {
    // Below: the lowest index among the frames sharing the largest smaller stamp.
    auto lo = std::prev(hi);
    const double s = lo->first;
    while (lo != sorted_.begin() && std::prev(lo)->first == s) --lo;
    consider(lo->first, lo->second);
  }
  return best;
}

namespace {

// Weight of a correspondence kept from the previous frame (TrackEval's): larger than any
// sum of IoUs of one frame's other pairs.
constexpr double kKeptWeight = 1000.0;

FrameMatch matchWeighted(const std::vector<Obstacle>& predictions,
                         const std::vector<TruthObject>& truth, double tau,
                         const std::map<int, int>* previous) {
  FrameMatch m;
  const int np = static_cast<int>(predictions.size()), nt = static_cast<int>(truth.size());
  const double inf = std::numeric_limits<double>::infinity();
  const auto kept = [&](int p, int t) {
    if (previous == nullptr) return false;
    const auto it = previous->find(truth[t].id);
    return it != previous->end() && it->second == predictions[p].id;
  };
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(np, nt, inf);
  for (int p = 0; p < np; ++p) {
    for (int t = 0; t < nt; ++t) {
      const double v = iou(predictions[p].box, truth[t].box);
      if (!(v > 0.0 && v >= tau)) continue;  // NaN IoU fails both tests
      cost(p, t) = kept(p, t) ? -(kKeptWeight + v) : -v;
    }
  }
  if (np > 0 && nt > 0) m.pairs = solveAssignment(cost, inf);
  for (const auto& [p, t] : m.pairs) {
    if (!truth[t].observable) {
      ++m.ignored;
      continue;
    }
    ++m.tp;
    m.distance_sum += (predictions[p].box.center - truth[t].box.center).norm();
  }
  long observable = 0;
  for (const TruthObject& t : truth) observable += t.observable ? 1 : 0;
  m.fp = np - static_cast<long>(m.pairs.size());
  m.fn = observable - m.tp;
  return m;
}

}  // namespace

FrameMatch matchFrame(const std::vector<Obstacle>& predictions,
                      const std::vector<TruthObject>& truth, double tau) {
  return matchWeighted(predictions, truth, tau, nullptr);
}

FrameMatch matchFrameKeeping(const std::vector<Obstacle>& predictions,
                             const std::vector<TruthObject>& truth, double tau,
                             const std::map<int, int>& previous) {
  return matchWeighted(predictions, truth, tau, &previous);
}

}  // namespace lvdot
