#include <gtest/gtest.h>

#include <limits>

#include "lvdot/core/dbscan.hpp"
#include "lvdot/core/rng.hpp"
#include "lvdot/core/voxel_filter.hpp"
#include "lvdot/core/voxel_hash.hpp"
#include "random_fixtures.hpp"

using namespace lvdot;

namespace {
Cloud blob(const Eigen::Vector3f& c, int n, float spread, Rng& rng) {
  Cloud out;
  for (int i = 0; i < n; ++i) {
    // Sequenced, z first: the order the fixture was first drawn in.
    const auto z = rng.uniform(-spread, spread), y = rng.uniform(-spread, spread);
    out.emplace_back(c + Eigen::Vector3f(rng.uniform(-spread, spread), y, z));
  }
  return out;
}
}  // namespace

TEST(Clustering, DbscanFindsKnownBlobsAndNoise) {
  Rng rng(7);
  Cloud pts = blob({0, 0, 1}, 60, 0.2f, rng);
  const Cloud b = blob({3, 0, 1}, 40, 0.2f, rng);
  pts.insert(pts.end(), b.begin(), b.end());
  pts.emplace_back(10, 10, 1);  // isolated: noise
  pts.emplace_back(-8, 4, 1);
  const auto labels = dbscan(pts, DbscanConfig{0.3, 5});
  const auto clusters = clustersFromLabels(pts, labels);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].size(), 60u);
  EXPECT_EQ(clusters[1].size(), 40u);
  EXPECT_EQ(labels[100], -1);
  EXPECT_EQ(labels[101], -1);
}

TEST(Clustering, DbscanRadiusIsADistanceNotSquared) {
  // A chain of points 0.25 m apart: one cluster at radius 0.3, all noise at radius 0.2.
  Cloud chain;
  for (int i = 0; i < 20; ++i) chain.emplace_back(0.25f * i, 0, 0);
  EXPECT_EQ(clustersFromLabels(chain, dbscan(chain, {0.3, 3})).size(), 1u);
  EXPECT_TRUE(clustersFromLabels(chain, dbscan(chain, {0.2, 2})).empty());
}

TEST(Clustering, DbscanMatchesBruteForceOnRandomCloud) {
  Rng rng(3);
  Cloud pts;
  for (int i = 0; i < 800; ++i) pts.push_back(test::randomPoint(rng, -3, 3, 0, 1));
  const DbscanConfig cfg{0.35, 6};
  const auto labels = dbscan(pts, cfg);
  // Brute force: core points, and every core point's core neighbours share its label;
  // a border point takes the label of some core point within reach.
  std::vector<std::vector<std::size_t>> nb(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = 0; j < pts.size(); ++j)
      if ((pts[i] - pts[j]).norm() <= cfg.radius) nb[i].push_back(j);
  const auto core = [&](std::size_t i) { return nb[i].size() >= std::size_t(cfg.min_points); };
  int cores = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (core(i)) {
      ++cores;
      ASSERT_GE(labels[i], 0);
      for (std::size_t j : nb[i]) {
        if (core(j)) {
          EXPECT_EQ(labels[j], labels[i]) << i << " " << j;
        }
      }
    } else if (labels[i] >= 0) {
      bool reached = false;
      for (std::size_t j : nb[i]) reached |= core(j) && labels[j] == labels[i];
      EXPECT_TRUE(reached) << i;
    } else {
      for (std::size_t j : nb[i]) {
        EXPECT_FALSE(core(j)) << "noise next to a core point " << i;
      }
    }
  }
  EXPECT_GT(cores, 50);  // the case exercises real clusters
}

TEST(Clustering, DbscanEdgeCases) {
  EXPECT_TRUE(dbscan({}, {0.3, 10}).empty());
  const Cloud one{{1, 2, 3}};
  EXPECT_EQ(dbscan(one, {0.3, 1}), std::vector<int>{0});
  EXPECT_EQ(dbscan(one, {0.0, 1}), std::vector<int>{-1});
}

TEST(Clustering, VoxelDownsampleAveragesPerVoxel) {
  const Cloud pts{{0.01f, 0.01f, 0.01f}, {0.09f, 0.09f, 0.09f}, {0.5f, 0.5f, 0.5f}};
  const Cloud out = voxelDownsample(pts, 0.1);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(out[0].isApprox(Eigen::Vector3f(0.05f, 0.05f, 0.05f)));
  EXPECT_TRUE(out[1].isApprox(Eigen::Vector3f(0.5f, 0.5f, 0.5f)));
}

TEST(Clustering, CapPointsHonoursTheCap) {
  Rng rng(5);
  Cloud pts;
  for (int i = 0; i < 20000; ++i) pts.push_back(test::randomPoint(rng, -10, 10, 0, 2));
  EXPECT_LE(capPoints(pts, 0.1, 3000).size(), 3000u);
  EXPECT_GT(capPoints(pts, 0.1, 3000).size(), 1000u);  // not needlessly coarse
  const Cloud few(pts.begin(), pts.begin() + 100);
  EXPECT_EQ(capPoints(few, 0.1, 3000).size(), 100u);  // under the cap: untouched
}

TEST(Clustering, NonFiniteAndAbsurdPointsAreHarmless) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Cloud pts{{nan, 0, 0}, {1e30f, 0, 0}, {-1e30f, 5, 5}, {0, 0, 0}, {0.05f, 0, 0}, {0, 0.05f, 0}};
  const auto labels = dbscan(pts, {0.3, 3});
  ASSERT_EQ(labels.size(), pts.size());
  EXPECT_EQ(labels[0], -1);
  EXPECT_EQ(labels[1], -1);
  EXPECT_EQ(labels[3], 0);
  const Cloud down = voxelDownsample(pts, 0.1);
  for (const Point& p : down) EXPECT_TRUE(p.allFinite());
  EXPECT_EQ(down.size(), 3u);  // NaN dropped; the two far points apart; the near three in one
}

TEST(VoxelHash, GrowsKeepingEveryKeyAndValue) {
  VoxelHash hash(0);  // sized for nothing: it must grow, many times
  for (int i = 0; i < 20000; ++i) EXPECT_EQ(hash.insert(voxelKey(i, -i, i % 7), i), i);
  for (int i = 0; i < 20000; ++i) EXPECT_EQ(hash.insert(voxelKey(i, -i, i % 7), -5), i);
  EXPECT_EQ(hash.size(), 20000u);
  EXPECT_EQ(hash.find(voxelKey(3, -3, 3)), 3);
  EXPECT_EQ(hash.find(voxelKey(3, 3, 3)), -1);
  hash.reset(4);
  EXPECT_EQ(hash.find(voxelKey(3, -3, 3)), -1);
}
