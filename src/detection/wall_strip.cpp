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

double distanceTo(const Line& line, const Point& p) {
  return std::abs(line.normal.dot(Eigen::Vector2d(p.x(), p.y()) - line.point));
}

// The extent of the inliers along the line.
double spanAlong(const Line& line, const Cloud& points, double inlier_distance) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Point& p : points) {
    if (distanceTo(line, p) > inlier_distance) continue;
    const double s = line.direction.dot(Eigen::Vector2d(p.x(), p.y()) - line.point);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return hi > lo ? hi - lo : 0.0;
}

// The best-supported wall of `points`, if one holds enough of them over enough length.
bool findWall(const Cloud& points, std::size_t cluster_size, const WallStripConfig& config,
              Line& wall) {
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
    std::size_t inliers = 0;
    for (const Point& p : points) inliers += distanceTo(line, p) <= config.inlier_distance;
    if (inliers > best) {
      best = inliers;
      wall = line;
    }
  }
  return static_cast<double>(best) >= config.min_fraction * static_cast<double>(cluster_size) &&
         spanAlong(wall, points, config.inlier_distance) >= config.min_length;
}

}  // namespace

Cloud stripWalls(const Cloud& cluster, const WallStripConfig& config) {
  Cloud rest = cluster;
  if (!config.enabled) return rest;
  for (int plane = 0; plane < config.max_planes; ++plane) {
    Line wall;
    if (!findWall(rest, cluster.size(), config, wall)) break;
    Cloud kept;
    kept.reserve(rest.size());
    for (const Point& p : rest)
      if (distanceTo(wall, p) > config.inlier_distance) kept.push_back(p);
    rest = std::move(kept);
  }
  return rest;
}

}  // namespace lvdot
