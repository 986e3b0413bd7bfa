#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <vector>

#include "lvdot/core/floor.hpp"
#include "lvdot/core/rng.hpp"

namespace lvdot {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Sample {  // a point of the fit, keyed by its cell
  std::int64_t cell;
  float z, x, y;
};

// One flat cell: the mean of its low layer, relative to the origin's x, y.
struct FlatCell {
  Eigen::Vector3d p;
};

// Standard deviation along the narrower axis of 2D points with these sums.
double minorSpread(double n, double sx, double sy, double sxx, double sxy, double syy) {
  const double mx = sx / n, my = sy / n;
  const double a = sxx / n - mx * mx, c = syy / n - my * my, b = sxy / n - mx * my;
  const double half = 0.5 * (a - c);
  return std::sqrt(std::max(0.0, 0.5 * (a + c) - std::sqrt(half * half + b * b)));
}

// The flat cells of the points below and around the origin (cell order: deterministic).
std::vector<FlatCell> flatCells(const Cloud& points, const Eigen::Vector3d& origin,
                                const FloorConfig& c) {
  thread_local std::vector<Sample> samples;  // reused between scans
  samples.clear();
  const double inv = 1.0 / c.cell_size;
  const double r_lo2 = c.min_radius * c.min_radius, r_hi2 = c.max_radius * c.max_radius;
  for (const Point& q : points) {
    const double dx = q.x() - origin.x(), dy = q.y() - origin.y();
    const double r2 = dx * dx + dy * dy;
    if (!(q.z() < origin.z()) || r2 < r_lo2 || r2 > r_hi2) continue;  // also drops NaN
    const auto ix = static_cast<std::int64_t>(std::floor(dx * inv));
    const auto iy = static_cast<std::int64_t>(std::floor(dy * inv));
    samples.push_back({(ix << 32) + iy, q.z(), static_cast<float>(dx), static_cast<float>(dy)});
  }
  std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) {
    return std::tie(a.cell, a.z) < std::tie(b.cell, b.z);
  });
  std::vector<FlatCell> cells;
  const auto k = static_cast<std::size_t>(std::max(1, c.cell_points));
  for (std::size_t i = 0; i < samples.size();) {
    std::size_t end = i;
    while (end < samples.size() && samples[end].cell == samples[i].cell) ++end;
    if (end - i >= k) {
      const double low = samples[i + k - 1].z;
      double n = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, syy = 0;
      for (std::size_t j = i; j < end && samples[j].z <= low + c.layer; ++j) {
        if (samples[j].z < low - c.layer) continue;  // a stray below the floor
        const double x = samples[j].x, y = samples[j].y;
        n += 1;
        sx += x;
        sy += y;
        sz += samples[j].z;
        sxx += x * x;
        sxy += x * y;
        syy += y * y;
      }
      if (n >= static_cast<double>(k) && minorSpread(n, sx, sy, sxx, sxy, syy) >= c.min_spread)
        cells.push_back({Eigen::Vector3d(sx / n, sy / n, sz / n)});
    }
    i = end;
  }
  return cells;
}

// Least squares z = a + b x + c y through the cells (x, y relative to the origin).
Eigen::Vector3d planeThrough(const std::vector<const FlatCell*>& cells) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const FlatCell* cell : cells) {
    const Eigen::Vector3d row(1.0, cell->p.x(), cell->p.y());
    ata += row * row.transpose();
    atb += row * cell->p.z();
  }
  return ata.ldlt().solve(atb);
}

// The inliers' footprint must be an area, not a line (the low edge of one wall).
bool spreadsInTwoDirections(const std::vector<const FlatCell*>& cells, double min_spread) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (const FlatCell* cell : cells) {
    const double x = cell->p.x(), y = cell->p.y();
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
  }
  return n > 0 && minorSpread(n, sx, sy, sxx, sxy, syy) >= min_spread;
}

}  // namespace

FloorFit fitFloor(const Cloud& points, const Eigen::Vector3d& origin, const FloorConfig& c) {
  FloorFit fit;
  const std::vector<FlatCell> cells = flatCells(points, origin, c);
  fit.cells = static_cast<int>(cells.size());
  if (cells.size() < static_cast<std::size_t>(std::max(3, c.min_cells))) return fit;
  const double min_normal_z = std::cos(c.max_slope_deg * kPi / 180.0);
  // RANSAC: the plane with most cells on it, less twice those clearly below it: the floor
  // is the lowest flat surface, a table top or cart top has the floor below.
  Rng rng(0x5EED);
  int best_score = -1;
  Eigen::Vector3d best_n = Eigen::Vector3d::UnitZ(), best_p = Eigen::Vector3d::Zero();
  const int last = static_cast<int>(cells.size()) - 1;
  for (int it = 0; it < c.iterations; ++it) {
    const int a = rng.uniformInt(0, last), b = rng.uniformInt(0, last), d = rng.uniformInt(0, last);
    if (a == b || a == d || b == d) continue;
    Eigen::Vector3d n = (cells[b].p - cells[a].p).cross(cells[d].p - cells[a].p);
    if (!(n.norm() > 1e-9)) continue;
    n.normalize();
    if (n.z() < 0) n = -n;
    if (n.z() < min_normal_z) continue;
    int on = 0, below = 0;
    for (const FlatCell& cell : cells) {
      const double s = n.dot(cell.p - cells[a].p);
      on += std::abs(s) <= c.inlier_distance;
      below += s < -c.inlier_distance;
    }
    if (on - 2 * below > best_score) {
      best_score = on - 2 * below;
      best_n = n;
      best_p = cells[a].p;
    }
  }
  if (best_score < 0) return fit;
  std::vector<const FlatCell*> inliers;
  for (const FlatCell& cell : cells)
    if (std::abs(best_n.dot(cell.p - best_p)) <= c.inlier_distance) inliers.push_back(&cell);
  fit.inliers = static_cast<int>(inliers.size());
  if (fit.inliers < c.min_cells || !spreadsInTwoDirections(inliers, c.cell_size)) return fit;
  const Eigen::Vector3d plane = planeThrough(inliers);
  if (!plane.allFinite()) return fit;
  fit.slope_deg = std::atan(std::hypot(plane[1], plane[2])) * 180.0 / kPi;
  if (fit.slope_deg > c.max_slope_deg) return fit;
  fit.found = true;
  fit.height = plane[0];
  return fit;
}

double FloorEstimator::update(double stamp, const FloorFit& fit) {
  if (!fit.found || !std::isfinite(fit.height)) {
    ++misses_;
    return height_;
  }
  ++fits_;
  if (!have_fit_) {
    height_ = fit.height;
  } else {
    const double dt = std::max(0.0, stamp - last_stamp_);
    const double w = config_.smoothing_s > 0.0 ? 1.0 - std::exp(-dt / config_.smoothing_s) : 1.0;
    height_ += w * (fit.height - height_);
  }
  have_fit_ = true;
  last_stamp_ = stamp;
  return height_;
}

bool validFloorMode(const std::string& mode) {
  return mode == "auto" || mode == "fixed";
}

}  // namespace lvdot
