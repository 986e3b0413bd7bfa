// CentroidGrid: the voxel filter's centroids, queried through the filter's own table. The
// tracker's displacement check depends on it giving a NeighborGrid's answers exactly.
#include <gtest/gtest.h>

#include <limits>

#include "lvdot/core/rng.hpp"
#include "lvdot/core/voxel_filter.hpp"
#include "lvdot/tracking/centroid_grid.hpp"
#include "lvdot/tracking/neighbor_grid.hpp"
#include "random_fixtures.hpp"

namespace lvdot {
namespace {

bool bruteForce(const Cloud& points, const Point& q, double radius) {
  const float r2 = static_cast<float>(radius * radius);
  for (const Point& p : points)
    if ((p - q).squaredNorm() <= r2) return true;
  return false;
}

TEST(CentroidGrid, PointsAreTheVoxelFiltersBitForBit) {
  Rng rng(5);
  Cloud cloud(3000);
  for (Point& p : cloud) p = test::randomPoint(rng, -4, 4, 0, 2);
  cloud[17] = Point(std::numeric_limits<float>::quiet_NaN(), 0, 0);
  CentroidGrid grid;
  grid.assign(cloud, 0.2);
  const Cloud filtered = voxelDownsample(cloud, 0.2);
  ASSERT_EQ(grid.size(), filtered.size());
  for (std::size_t i = 0; i < filtered.size(); ++i)
    EXPECT_EQ(grid.points()[i], filtered[i]) << i;  // exact: the same floats
}

// Queries near and far from a random cloud, at the tracker's radius and at radii that
// span one, several and very many voxels (the scan-everything path).
TEST(CentroidGrid, MatchesBruteForceAndNeighborGrid) {
  Rng rng(11);
  Cloud cloud(4000), queries(600);
  for (Point& p : cloud) p = test::randomPoint(rng, -3, 3, 0, 2);
  for (Point& p : queries) p = test::randomPoint(rng, -3.3, 3.3, -0.3, 2.3);
  CentroidGrid grid;
  grid.assign(cloud, 0.2);
  for (const double radius : {0.15, 0.05, 0.45, 5.0}) {
    const NeighborGrid reference(grid.points(), 2.0 * radius);
    int hits = 0;
    for (const Point& q : queries) {
      const bool brute = bruteForce(grid.points(), q, radius);
      EXPECT_EQ(grid.hasNeighbor(q, radius), brute) << radius;
      EXPECT_EQ(reference.hasNeighbor(q, radius), brute) << radius;
      hits += brute;
    }
    if (radius < 1.0) {  // both outcomes exercised
      EXPECT_GT(hits, 0) << radius;
      EXPECT_LT(hits, 600) << radius;
    }
  }
}

// Points on voxel faces, queries at exactly the radius along an axis, far coordinates whose
// float rounding moves a centroid across a face, and far voxels whose keys alias.
TEST(CentroidGrid, NoCentroidMissedAtFacesOrFarAway) {
  Cloud cloud;
  for (int i = -5; i <= 5; ++i)
    for (int k = 0; k <= 5; ++k) cloud.emplace_back(0.2f * i, 0.2f * k, 0.4f);
  Rng rng(3);
  for (int i = 0; i < 2000; ++i) {  // ~1e5 m out, 21-bit keys wrap at ±2^20 voxels (210 km)
    const Point base(1.0e5f, -2.1e5f, 3.0f);
    cloud.push_back(base + test::randomPoint(rng, -2, 2, -1, 1));
  }
  cloud.emplace_back(209715.2f, 0.0f, 0.0f);  // key-aliases a voxel near -209715.2
  cloud.emplace_back(-209715.2f, 0.0f, 0.0f);
  CentroidGrid grid;
  grid.assign(cloud, 0.2);
  Cloud queries;
  for (const Point& c : grid.points())
    for (const float d : {0.0f, 0.1f, 0.149f, 0.15f, 0.151f, 0.2f}) {
      queries.push_back(c + Point(d, 0, 0));
      queries.push_back(c - Point(0, d, 0));
      queries.push_back(c + Point(0, 0, d));
    }
  int hits = 0, misses = 0;
  for (const Point& q : queries) {
    const bool brute = bruteForce(grid.points(), q, 0.15);
    ASSERT_EQ(grid.hasNeighbor(q, 0.15), brute) << q.transpose();
    (brute ? hits : misses) += 1;
  }
  EXPECT_GT(hits, 0);
  EXPECT_GT(misses, 0);
}

TEST(CentroidGrid, HandCases) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CentroidGrid grid;
  grid.assign(Cloud{{0, 0, 0}, {0.05f, 0, 0}, {1, 1, 1}}, 0.2);
  EXPECT_EQ(grid.size(), 2u);                              // the first two share a voxel
  EXPECT_TRUE(grid.hasNeighbor({0.025f, 0.1f, 0}, 0.15));  // the centroid (0.025, 0, 0)
  EXPECT_FALSE(grid.hasNeighbor({0.2f, 0, 0}, 0.15));
  EXPECT_FALSE(grid.hasNeighbor({nan, 0, 0}, 0.15));
  EXPECT_FALSE(grid.hasNeighbor({0, 0, 0}, 0.0));
  grid.assign(Cloud{{0, 0, 0}}, 0.0);  // no voxel: empty, and no stale answers
  EXPECT_EQ(grid.size(), 0u);
  EXPECT_FALSE(grid.hasNeighbor({0, 0, 0}, 0.15));
  grid.assign(Cloud{{nan, 0, 0}}, 0.2);
  EXPECT_FALSE(grid.hasNeighbor({0, 0, 0}, 0.15));
}

// A NeighborGrid rebuilt from a smaller cloud forgets the earlier one (it clears only the
// slots it filled) and keeps answering exactly.
TEST(TrackingNeighborGrid, RebuildForgetsTheEarlierCloud) {
  Rng rng(9);
  Cloud big(5000), small(50), queries(400);
  for (Point& p : big) p = test::randomPoint(rng, -3, 3, 0, 2);
  for (Point& p : small) p = test::randomPoint(rng, -1, 1, 0, 1);
  for (Point& p : queries) p = test::randomPoint(rng, -3, 3, 0, 2);
  NeighborGrid grid(big, 0.3);
  grid.assign(small, 0.3);
  for (const Point& q : queries) EXPECT_EQ(grid.hasNeighbor(q, 0.15), bruteForce(small, q, 0.15));
  grid.assign(big, 0.3);
  for (const Point& q : queries) EXPECT_EQ(grid.hasNeighbor(q, 0.15), bruteForce(big, q, 0.15));
  grid.assign(big, 0.0);
  EXPECT_FALSE(grid.hasNeighbor(big[0], 0.15));
}

}  // namespace
}  // namespace lvdot
