#include "lvdot/detection/group_split.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lvdot {

namespace {

struct BandPoint {
  Eigen::Vector2d xy;
  double z;
};

// Index of the centre nearest to q; ties go to the lower index.
int nearest(const std::vector<Eigen::Vector2d>& centres, const Eigen::Vector2d& q) {
  int best = 0;
  double best_d = (q - centres[0]).squaredNorm();
  for (int i = 1; i < static_cast<int>(centres.size()); ++i) {
    const double d = (q - centres[i]).squaredNorm();
    if (d < best_d) {
      best = i;
      best_d = d;
    }
  }
  return best;
}

// The band's main horizontal direction (people walking abreast stand along it).
Eigen::Vector2d principalAxis(const std::vector<BandPoint>& band) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const BandPoint& p : band) mean += p.xy;
  mean /= static_cast<double>(band.size());
  double xx = 0.0, xy = 0.0, yy = 0.0;
  for (const BandPoint& p : band) {
    const Eigen::Vector2d d = p.xy - mean;
    xx += d.x() * d.x();
    xy += d.x() * d.y();
    yy += d.y() * d.y();
  }
  const double angle = 0.5 * std::atan2(2.0 * xy, xx - yy);
  return {std::cos(angle), std::sin(angle)};
}

// RMS distance of the points from their main horizontal line: a body's visible half is an
// arc, a wall seen through a gap in a crowd a straight strip.
double thickness(const std::vector<BandPoint>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const BandPoint& p : points) mean += p.xy;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const BandPoint& p : points) cov += (p.xy - mean) * (p.xy - mean).transpose();
  cov /= static_cast<double>(points.size());
  // The smaller eigenvalue of the 2x2 covariance.
  const double half_trace = 0.5 * cov.trace();
  const double det = cov(0, 0) * cov(1, 1) - cov(0, 1) * cov(1, 0);
  const double minor = half_trace - std::sqrt(std::max(half_trace * half_trace - det, 0.0));
  return std::sqrt(std::max(minor, 0.0));
}

// k-means of the band's x-y, started at the means of k equal runs of the points sorted
// along the principal axis: no random numbers, the same centres for the same points.
std::vector<Eigen::Vector2d> fitCentres(const std::vector<BandPoint>& band,
                                        const std::vector<int>& order, int k) {
  std::vector<Eigen::Vector2d> centres(k, Eigen::Vector2d::Zero());
  std::vector<int> counts(k, 0);
  const int n = static_cast<int>(order.size());
  for (int r = 0; r < n; ++r) {
    const int c = static_cast<int>(static_cast<long>(r) * k / n);
    centres[c] += band[order[r]].xy;
    ++counts[c];
  }
  for (int c = 0; c < k; ++c) centres[c] /= static_cast<double>(std::max(counts[c], 1));
  std::vector<int> label(band.size(), -1);
  for (int iteration = 0; iteration < 20; ++iteration) {
    bool changed = false;
    for (std::size_t i = 0; i < band.size(); ++i) {
      const int l = nearest(centres, band[i].xy);
      changed |= l != label[i];
      label[i] = l;
    }
    if (!changed) break;
    std::vector<Eigen::Vector2d> sums(k, Eigen::Vector2d::Zero());
    std::fill(counts.begin(), counts.end(), 0);
    for (std::size_t i = 0; i < band.size(); ++i) {
      sums[label[i]] += band[i].xy;
      ++counts[label[i]];
    }
    for (int c = 0; c < k; ++c)
      if (counts[c] > 0) centres[c] = sums[c] / static_cast<double>(counts[c]);
  }
  return centres;
}

// Whether, between centres a and b, the band's high points (above `ceiling`, within
// `half_width` of the line a-b) leave an empty stretch at least `min_gap` wide, and three
// times their typical spacing (a sparse scan of a level top has small gaps of its own): a
// gap between bodies, or a dip between heads. A shelf, a table top or outstretched arms are
// level across.
bool gapBetween(const std::vector<BandPoint>& band, const Eigen::Vector2d& a,
                const Eigen::Vector2d& b, double ceiling, double half_width, double min_gap) {
  const double length = (b - a).norm();
  const Eigen::Vector2d u = (b - a) / length;
  std::vector<double> along{0.0, length};
  for (const BandPoint& p : band) {
    const Eigen::Vector2d q = p.xy - a;
    const double t = q.dot(u);
    if (p.z > ceiling && t > 0.0 && t < length &&
        std::abs(q.x() * u.y() - q.y() * u.x()) <= half_width)
      along.push_back(t);
  }
  std::sort(along.begin(), along.end());
  std::vector<double> steps;
  for (std::size_t i = 1; i < along.size(); ++i) steps.push_back(along[i] - along[i - 1]);
  const double widest = *std::max_element(steps.begin(), steps.end());
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return widest >= std::max(min_gap, 3.0 * steps[steps.size() / 2]);
}

// Whether the band's points around each centre are one person, and neighbours are apart
// with a dip (or a gap) between their tops: several heads, not one level object.
bool arePeople(const std::vector<BandPoint>& band, const std::vector<Eigen::Vector2d>& centres,
               const GroupSplitConfig& config, double person_width) {
  const int k = static_cast<int>(centres.size());
  std::vector<int> counts(k, 0);
  std::vector<double> tops(k, -1e9);
  std::vector<Eigen::Vector2d> lo(k, Eigen::Vector2d::Constant(1e9));
  std::vector<Eigen::Vector2d> hi(k, Eigen::Vector2d::Constant(-1e9));
  for (const BandPoint& p : band) {
    const int c = nearest(centres, p.xy);
    ++counts[c];
    tops[c] = std::max(tops[c], p.z);
    lo[c] = lo[c].cwiseMin(p.xy);
    hi[c] = hi[c].cwiseMax(p.xy);
  }
  for (int c = 0; c < k; ++c) {
    if (counts[c] < config.min_band_points) return false;
    if ((hi[c] - lo[c]).maxCoeff() > person_width) return false;
  }
  if (config.min_thickness > 0.0) {
    std::vector<std::vector<BandPoint>> parts(k);
    for (const BandPoint& p : band) parts[nearest(centres, p.xy)].push_back(p);
    for (const std::vector<BandPoint>& part : parts)
      if (thickness(part) < config.min_thickness) return false;
  }
  for (int i = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j) {
      const Eigen::Vector2d d = centres[j] - centres[i];
      const double length = d.norm();
      if (length < config.min_separation) return false;
      // Neighbours: no other centre is nearer their midpoint than they are.
      const Eigen::Vector2d mid = 0.5 * (centres[i] + centres[j]);
      bool between = false;
      for (int l = 0; l < k; ++l)
        between |= l != i && l != j && (mid - centres[l]).norm() < 0.5 * length;
      if (between) continue;
      if (!gapBetween(band, centres[i], centres[j], std::min(tops[i], tops[j]) - config.min_dip,
                      0.5 * person_width, config.min_gap))
        return false;
    }
  }
  return true;
}

}  // namespace

std::vector<Cloud> splitGroup(const Cloud& cluster, const GroupSplitConfig& config,
                              const WholeBoxConfig& box_config) {
  if (!config.enabled || cluster.empty()) return {};
  double top = -1e9;
  for (const Point& p : cluster) top = std::max(top, static_cast<double>(p.z()));
  if (top < config.min_top) return {};
  const double band_floor = std::max(config.band_floor, top - config.band_depth);
  std::vector<BandPoint> band;
  for (const Point& p : cluster)
    if (p.z() >= band_floor) band.push_back({p.head<2>().cast<double>(), p.z()});
  const int min_band = std::max(config.min_band_points, 1);
  const int max_k = std::min(config.max_people, static_cast<int>(band.size()) / min_band);
  if (max_k < 2) return {};

  const Eigen::Vector2d axis = principalAxis(band);
  std::vector<int> order(band.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return band[a].xy.dot(axis) < band[b].xy.dot(axis); });
  const auto min_points = static_cast<std::size_t>(std::max(config.min_points, 1));
  for (int k = max_k; k >= 2; --k) {
    const std::vector<Eigen::Vector2d> centres = fitCentres(band, order, k);
    if (!arePeople(band, centres, config, box_config.person_max_width)) continue;
    std::vector<Cloud> parts(k);
    for (const Point& p : cluster) parts[nearest(centres, p.head<2>().cast<double>())].push_back(p);
    const bool sized = std::all_of(parts.begin(), parts.end(),
                                   [&](const Cloud& part) { return part.size() >= min_points; });
    if (sized) return parts;
  }
  return {};
}

}  // namespace lvdot
