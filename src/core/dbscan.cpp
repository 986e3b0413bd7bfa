#include "lvdot/core/dbscan.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "lvdot/core/cell_grid.hpp"

namespace lvdot {

namespace {

// Neighbours that make point p a core point.
std::size_t requiredNeighbours(const Point& p, const DbscanConfig& c) {
  const auto base = static_cast<std::size_t>(std::max(1, c.min_points));
  if (!(c.density_range > 0.0)) return base;
  const double d2 = static_cast<double>((p - c.origin).squaredNorm());
  const double r2 = c.density_range * c.density_range;
  if (d2 <= r2) return base;
  const double scaled = static_cast<double>(base) * r2 / d2;
  const auto floor = static_cast<std::size_t>(std::clamp(c.min_points_far, 1, c.min_points));
  return std::max(floor, static_cast<std::size_t>(std::ceil(scaled)));
}

// Squared distances as Eigen's squaredNorm sums them, x² + (y² + z²), so that a pair at
// the radius falls on the same side as it always did.
struct Coords {
  const float *x, *y, *z;
  float distanceSq(int m, float px, float py, float pz) const {
    const float dx = x[m] - px, dy = y[m] - py, dz = z[m] - pz;
    return dx * dx + (dy * dy + dz * dz);
  }
};

// Whether the point at sorted position k has at least `need` points within the radius
// (itself included); stops counting once it has.
bool isCore(const CellGrid& grid, const Coords& c, int k, int cell, float radius_sq,
            std::size_t need) {
  const float px = c.x[k], py = c.y[k], pz = c.z[k];
  const int* ranges = grid.neighbourRanges(cell);
  std::size_t count = 0;
  for (int j = 0; j < 9; ++j) {
    const int end = grid.cellBegin(ranges[2 * j + 1]);
    for (int m = grid.cellBegin(ranges[2 * j]); m < end; ++m)
      count += c.distanceSq(m, px, py, pz) <= radius_sq;  // branch-free: vectorises
    if (count >= need) return true;
  }
  return false;
}

}  // namespace

// The labels of the classic breadth-first DBSCAN, computed in two passes: which points are
// core (a count that stops early), then clusters grown from core points in input order. A
// border point takes the first cluster that reaches it, the lowest-numbered one.
std::vector<int> dbscan(const Cloud& points, const DbscanConfig& config) {
  constexpr int kNoise = -1;
  const int n = static_cast<int>(points.size());
  if (points.empty() || !(config.radius > 0.0)) return std::vector<int>(points.size(), kNoise);
  const float radius = static_cast<float>(config.radius);
  const float radius_sq = radius * radius;
  thread_local CellGrid grid;  // scratch kept between calls (see voxelDownsample)
  grid.build(points, radius);
  const Coords coords{grid.xs().data(), grid.ys().data(), grid.zs().data()};
  const std::vector<int>& order = grid.order();

  // Everything below is indexed by sorted position.
  std::vector<int> cell_of(points.size()), rank(points.size());
  for (int c = 0; c < grid.cellCount(); ++c)
    for (int k = grid.cellBegin(c); k < grid.cellBegin(c + 1); ++k) cell_of[k] = c;
  std::vector<unsigned char> core(points.size());
  for (int k = 0; k < n; ++k) {
    rank[order[k]] = k;
    core[k] = isCore(grid, coords, k, cell_of[k], radius_sq,
                     requiredNeighbours(points[order[k]], config));
  }

  // Columns whose points all have a label are skipped whole: in a grown cluster most are.
  std::vector<int> sorted_labels(points.size(), kNoise), queue, unlabelled(grid.cellCount());
  for (int c = 0; c < grid.cellCount(); ++c)
    unlabelled[c] = grid.cellBegin(c + 1) - grid.cellBegin(c);
  queue.reserve(points.size());
  int cluster = 0;
  for (int i = 0; i < n; ++i) {
    const int seed = rank[i];
    if (!core[seed] || sorted_labels[seed] != kNoise) continue;
    sorted_labels[seed] = cluster;
    --unlabelled[cell_of[seed]];
    queue.assign(1, seed);
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int k = queue[q];
      const float px = coords.x[k], py = coords.y[k], pz = coords.z[k];
      const int* ranges = grid.neighbourRanges(cell_of[k]);
      for (int j = 0; j < 9; ++j) {
        bool open = false;
        for (int c = ranges[2 * j]; c < ranges[2 * j + 1]; ++c) open |= unlabelled[c] > 0;
        if (!open) continue;
        const int end = grid.cellBegin(ranges[2 * j + 1]);
        // The column's unlabelled points within the radius as a bit mask, without a branch
        // per point (which point is near is not a pattern a predictor learns).
        for (int base = grid.cellBegin(ranges[2 * j]); base < end; base += 64) {
          const int count = std::min(64, end - base);
          std::uint64_t hits = 0;
          for (int t = 0; t < count; ++t) {
            const int m = base + t;
            // `&` of the two as integers: both evaluated, no branch (and no clang warning).
            const std::uint64_t hit = std::uint64_t{sorted_labels[m] == kNoise} &
                                      std::uint64_t{coords.distanceSq(m, px, py, pz) <= radius_sq};
            hits |= hit << t;
          }
          for (; hits != 0; hits &= hits - 1) {
            const int m = base + std::countr_zero(hits);
            sorted_labels[m] = cluster;  // a core point grows the cluster, a border one not
            --unlabelled[cell_of[m]];
            if (core[m]) queue.push_back(m);
          }
        }
      }
    }
    ++cluster;
  }
  std::vector<int> labels(points.size());
  for (int k = 0; k < n; ++k) labels[order[k]] = sorted_labels[k];
  return labels;
}

std::vector<Cloud> clustersFromLabels(const Cloud& points, const std::vector<int>& labels) {
  int count = 0;
  for (int l : labels) count = std::max(count, l + 1);
  std::vector<Cloud> clusters(count);
  for (std::size_t i = 0; i < points.size() && i < labels.size(); ++i)
    if (labels[i] >= 0) clusters[labels[i]].push_back(points[i]);
  return clusters;
}

}  // namespace lvdot
