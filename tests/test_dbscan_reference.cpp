// dbscan() against a plain O(n²) implementation of the labels' definition: core points have
// at least requiredNeighbours(p) points within ε (themselves included); clusters are the
// connected components of core points (core-core pairs within ε), numbered in the order of
// each component's lowest-index core point; a border point takes the lowest cluster number
// among the clusters with a core point within ε of it; the rest is noise (-1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "lvdot/core/dbscan.hpp"
#include "lvdot/core/rng.hpp"

using namespace lvdot;

namespace {

std::size_t referenceRequired(const Point& p, const DbscanConfig& c) {
  const auto base = static_cast<std::size_t>(std::max(1, c.min_points));
  if (!(c.density_range > 0.0)) return base;
  const double d2 = static_cast<double>((p - c.origin).squaredNorm());
  const double r2 = c.density_range * c.density_range;
  if (d2 <= r2) return base;
  const auto floor = static_cast<std::size_t>(std::clamp(c.min_points_far, 1, c.min_points));
  return std::max(floor, static_cast<std::size_t>(std::ceil(static_cast<double>(base) * r2 / d2)));
}

int root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

std::vector<int> referenceDbscan(const Cloud& points, const DbscanConfig& config) {
  const int n = static_cast<int>(points.size());
  std::vector<int> labels(points.size(), -1);
  if (!(config.radius > 0.0)) return labels;
  const auto radius = static_cast<float>(config.radius);
  const float radius_sq = radius * radius;
  const auto near = [&](int i, int j) {
    return (points[j] - points[i]).squaredNorm() <= radius_sq;
  };
  std::vector<bool> core(points.size());
  for (int i = 0; i < n; ++i) {
    std::size_t count = 0;
    for (int j = 0; j < n; ++j) count += near(i, j);
    core[i] = count >= referenceRequired(points[i], config);
  }
  std::vector<int> parent(points.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (core[i] && core[j] && near(i, j)) parent[root(parent, i)] = root(parent, j);
  std::vector<int> number(points.size(), -1);
  int clusters = 0;
  for (int i = 0; i < n; ++i)
    if (core[i] && number[root(parent, i)] < 0) number[root(parent, i)] = clusters++;
  for (int i = 0; i < n; ++i) {
    if (core[i]) {
      labels[i] = number[root(parent, i)];
      continue;
    }
    for (int j = 0; j < n; ++j)
      if (core[j] && near(i, j) && (labels[i] < 0 || number[root(parent, j)] < labels[i]))
        labels[i] = number[root(parent, j)];
  }
  return labels;
}

Cloud uniformCloud(int n, float extent, Rng& rng) {
  Cloud out;
  for (int i = 0; i < n; ++i) {
    const auto x = static_cast<float>(rng.uniform(-extent, extent));
    const auto y = static_cast<float>(rng.uniform(-extent, extent));
    const auto z = static_cast<float>(rng.uniform(0.0, 2.0));
    out.emplace_back(x, y, z);
  }
  return out;
}

// Blobs, walls and lines of varying density, shuffled, with a few exact duplicates.
Cloud structuredCloud(Rng& rng) {
  Cloud out;
  for (int b = 0; b < 8; ++b) {
    const Eigen::Vector3f c(static_cast<float>(rng.uniform(-8, 8)),
                            static_cast<float>(rng.uniform(-8, 8)), 1.0f);
    const int count = rng.uniformInt(5, 120);
    const double spread = rng.uniform(0.05, 0.5);
    for (int i = 0; i < count; ++i)
      out.push_back(c + Eigen::Vector3f(static_cast<float>(rng.normal(0, spread)),
                                        static_cast<float>(rng.normal(0, spread)),
                                        static_cast<float>(rng.normal(0, spread))));
  }
  for (int i = 0; i < 300; ++i)  // a wall at x = 3 with 10 cm spacing
    out.emplace_back(3.0f, -5.0f + 0.1f * static_cast<float>(i % 100),
                     0.3f + 0.1f * static_cast<float>(i / 100));
  for (int i = 0; i < 40; ++i) out.emplace_back(0.29f * static_cast<float>(i), -6.0f, 1.0f);
  for (int i = 0; i < 20; ++i) out.push_back(out[static_cast<std::size_t>(rng.uniformInt(0, 300))]);
  for (std::size_t i = out.size() - 1; i > 0; --i)
    std::swap(out[i], out[static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(i)))]);
  return out;
}

}  // namespace

TEST(DbscanReference, RandomCloudsMatchTheDefinition) {
  Rng rng(11);
  for (int trial = 0; trial < 12; ++trial) {
    const Cloud points =
        uniformCloud(rng.uniformInt(1, 900), static_cast<float>(rng.uniform(0.5, 6)), rng);
    const DbscanConfig config{rng.uniform(0.1, 0.6), rng.uniformInt(1, 12)};
    EXPECT_EQ(dbscan(points, config), referenceDbscan(points, config)) << "trial " << trial;
  }
}

TEST(DbscanReference, StructuredCloudsMatchWithRangeScaledCounts) {
  Rng rng(5);
  for (int trial = 0; trial < 8; ++trial) {
    const Cloud points = structuredCloud(rng);
    DbscanConfig config{0.3, 10, trial % 2 ? 5.0 : 2.0, 1 + trial % 5};
    config.origin = Eigen::Vector3f(static_cast<float>(rng.uniform(-3, 3)), 0.0f, 0.5f);
    const std::vector<int> labels = dbscan(points, config);
    EXPECT_EQ(labels, referenceDbscan(points, config)) << "trial " << trial;
    EXPECT_GT(*std::max_element(labels.begin(), labels.end()), 0);  // several clusters
  }
}

TEST(DbscanReference, PairsExactlyAtTheRadiusAndFarFromTheOrigin) {
  // A lattice of spacing ε: neighbours sit on the radius and on cell borders.
  Cloud lattice;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int k = 0; k < 3; ++k)
        lattice.emplace_back(0.25f * static_cast<float>(i), 0.25f * static_cast<float>(j),
                             0.25f * static_cast<float>(k));
  for (const int min_points : {2, 5, 7, 8})
    EXPECT_EQ(dbscan(lattice, {0.25, min_points}), referenceDbscan(lattice, {0.25, min_points}));
  Rng rng(3);
  Cloud far = structuredCloud(rng);
  for (Point& p : far) p += Eigen::Vector3f(2500.0f, -1200.0f, 40.0f);
  EXPECT_EQ(dbscan(far, {0.3, 6}), referenceDbscan(far, {0.3, 6}));
}

TEST(DbscanReference, NonFinitePointsAreNoise) {
  Rng rng(9);
  Cloud points = uniformCloud(200, 1.0f, rng);
  points[10] = Point::Constant(std::numeric_limits<float>::quiet_NaN());
  points[20] = Point(std::numeric_limits<float>::infinity(), 0.0f, 1.0f);
  const std::vector<int> labels = dbscan(points, {0.4, 4});
  EXPECT_EQ(labels, referenceDbscan(points, {0.4, 4}));
  EXPECT_EQ(labels[10], -1);
  EXPECT_EQ(labels[20], -1);
}
