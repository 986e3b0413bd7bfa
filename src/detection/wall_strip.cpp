#include "lvdot/detection/wall_strip.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "lvdot/core/rng.hpp"

namespace lvdot {

namespace {

struct Line {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY();
};

// The line through two bird's-eye points; none when they coincide.
bool lineThrough(const Point& a, const Point& b, Line& line) {
  const Eigen::Vector2d pa(a.x(), a.y()), pb(b.x(), b.y());
  const Eigen::Vector2d d = pb - pa;
  const double n = d.norm();
  if (!(n > 0.05)) return false;
  line.point = pa;
  line.direction = d / n;
  line.normal = Eigen::Vector2d(-line.direction.y(), line.direction.x());
  return true;
}

// The bird's-eye points in double, as the line tests take them, in two flat arrays: the
// RANSAC trials' inlier counts then vectorise.
struct BirdsEye {
  std::vector<double> x, y;
  explicit BirdsEye(const Cloud& points) {
    x.reserve(points.size());
    y.reserve(points.size());
    for (const Point& p : points) {
      x.push_back(p.x());
      y.push_back(p.y());
    }
  }
  std::size_t size() const { return x.size(); }
};

double distanceTo(const Line& line, double x, double y) {
  return std::abs(line.normal.x() * (x - line.point.x()) + line.normal.y() * (y - line.point.y()));
}

// The inliers of `line`, or any count <= `best` once the line cannot have more than `best`
// (the points left could not lift it above): RANSAC keeps only a strictly better line, so
// most trials stop early and the best line is the same.
std::size_t inlierCount(const Line& line, const BirdsEye& points, double inlier_distance,
                        std::size_t best) {
  // distanceTo spelled out on plain scalars, counted in a double (exact below 2^53): SSE2
  // has no vector conversion of a double comparison to a 64-bit integer.
  const double nx = line.normal.x(), ny = line.normal.y();
  const double px = line.point.x(), py = line.point.y();
  const double *xs = points.x.data(), *ys = points.y.data();
  const std::size_t n = points.size();
  std::size_t inliers = 0;
  constexpr std::size_t kBlock = 64;
  for (std::size_t from = 0; from < n; from += kBlock) {
    if (inliers + (n - from) <= best) return inliers;
    const std::size_t to = std::min(n, from + kBlock);
    double block = 0.0;
    for (std::size_t k = from; k < to; ++k)
      block += std::abs(nx * (xs[k] - px) + ny * (ys[k] - py)) <= inlier_distance ? 1.0 : 0.0;
    inliers += static_cast<std::size_t>(block);
  }
  return inliers;
}

// The extent of the inliers along the line.
double spanAlong(const Line& line, const BirdsEye& points, double inlier_distance) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (distanceTo(line, points.x[k], points.y[k]) > inlier_distance) continue;
    const double s = line.direction.x() * (points.x[k] - line.point.x()) +
                     line.direction.y() * (points.y[k] - line.point.y());
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return hi > lo ? hi - lo : 0.0;
}

// The best-supported wall of `points`, if one holds enough of them over enough length.
bool findWall(const Cloud& points, const BirdsEye& birds_eye, std::size_t cluster_size,
              const WallStripConfig& config, Line& wall) {
  if (points.size() < 2) return false;
  Rng rng(points.size());  // deterministic: the same cluster gives the same walls
  const int last = static_cast<int>(points.size()) - 1;
  std::size_t best = 0;
  wall = Line{};
  for (int trial = 0; trial < config.iterations; ++trial) {
    const int i = rng.uniformInt(0, last);
    const int j = rng.uniformInt(0, last);
    Line line;
    if (!lineThrough(points[static_cast<std::size_t>(i)], points[static_cast<std::size_t>(j)],
                     line))
      continue;
    const std::size_t inliers = inlierCount(line, birds_eye, config.inlier_distance, best);
    if (inliers > best) {
      best = inliers;
      wall = line;
    }
  }
  return static_cast<double>(best) >= config.min_fraction * static_cast<double>(cluster_size) &&
         spanAlong(wall, birds_eye, config.inlier_distance) >= config.min_length;
}

}  // namespace

Cloud stripWalls(const Cloud& cluster, const WallStripConfig& config) {
  Cloud rest = cluster;
  if (!config.enabled) return rest;
  for (int plane = 0; plane < config.max_planes; ++plane) {
    const BirdsEye birds_eye(rest);
    Line wall;
    if (!findWall(rest, birds_eye, cluster.size(), config, wall)) break;
    Cloud kept;
    kept.reserve(rest.size());
    for (std::size_t k = 0; k < rest.size(); ++k)
      if (distanceTo(wall, birds_eye.x[k], birds_eye.y[k]) > config.inlier_distance)
        kept.push_back(rest[k]);
    rest = std::move(kept);
  }
  return rest;
}

}  // namespace lvdot
