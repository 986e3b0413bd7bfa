// A person walking along a wall: the wall taken out of their joint cluster (wall_strip).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lvdot/core/rng.hpp"
#include "lvdot/detection/box_clusters.hpp"
#include "lvdot/detection/wall_strip.hpp"

namespace lvdot {
namespace {

// A wall along x at y = `y`, from x0 to x1, 0.25–1.95 m up, a point every ~5 cm.
void addWall(Cloud& c, double x0, double x1, double y, Rng& rng) {
  for (double x = x0; x <= x1; x += 0.05)
    for (double z = 0.25; z <= 1.95; z += 0.05) {
      const double noise = rng.normal(0.0, 0.01);
      c.emplace_back(static_cast<float>(x), static_cast<float>(y + noise), static_cast<float>(z));
    }
}

// A person (a 0.22 m cylinder, all round: a robot looking along a corridor sees the side
// towards the wall too), centred at (x, y).
void addPerson(Cloud& c, double x, double y, Rng& rng) {
  for (int i = 0; i < 300; ++i) {
    const double z = rng.uniform(0.25, 1.75);
    const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
    c.emplace_back(static_cast<float>(x + 0.22 * std::cos(a)),
                   static_cast<float>(y + 0.22 * std::sin(a)), static_cast<float>(z));
  }
}

TEST(WallStrip, TakesTheWallOutAndLeavesThePerson) {
  Rng rng(5);
  Cloud cluster;
  addWall(cluster, -2.0, 2.0, 1.5, rng);
  const std::size_t wall_points = cluster.size();
  addPerson(cluster, 0.0, 1.5 - 0.25 - 0.22, rng);  // 0.25 m between body and wall
  const Cloud rest = stripWalls(cluster, WallStripConfig{});
  EXPECT_EQ(rest.size(), cluster.size() - wall_points);
  for (const Point& p : rest) EXPECT_LT(p.y(), 1.26f);  // the body's far side at 1.25
}

TEST(WallStrip, TwoWallsOfACornerGo) {
  Rng rng(6);
  Cloud cluster;
  addWall(cluster, -2.0, 1.0, 1.5, rng);
  for (double y = -1.5; y <= 1.5; y += 0.05)  // the second wall, along y at x = 1
    for (double z = 0.25; z <= 1.95; z += 0.05)
      cluster.emplace_back(1.0f, static_cast<float>(y), static_cast<float>(z));
  addPerson(cluster, 0.0, 0.9, rng);
  const Cloud rest = stripWalls(cluster, WallStripConfig{});
  EXPECT_EQ(rest.size(), 300u);
}

TEST(WallStrip, NoWallNoChange) {
  Rng rng(7);
  Cloud people;
  addPerson(people, 0.0, 0.0, rng);
  addPerson(people, 0.6, 0.0, rng);  // two people side by side: no plane 1.5 m long
  EXPECT_EQ(stripWalls(people, WallStripConfig{}).size(), people.size());
  WallStripConfig off;
  off.enabled = false;
  Cloud wall;
  addWall(wall, -2.0, 2.0, 1.5, rng);
  EXPECT_EQ(stripWalls(wall, off).size(), wall.size());
}

// Through the detectors' last step: the person is a detection with the strip, and dropped
// with the wall without it.
TEST(WallStrip, PersonAlongAWallIsDetected) {
  Rng rng(8);
  Cloud cloud;
  addWall(cloud, -3.5, 3.5, 1.5, rng);
  addPerson(cloud, 0.5, 1.5 - 0.25 - 0.22, rng);
  ClusterLimits limits = clusterLimits({3.0, 3.0, 2.0}, 0.3, 2.0, 0.05, ClusterSplitConfig{});
  const Eigen::Vector3d viewpoint(-4.0, 0.0, 1.0);  // looking along the corridor
  DbscanConfig dbscan{0.3, 10, 0.0};
  limits.walls = WallStripConfig{};
  const auto with = clusterAndBox(cloud, viewpoint, dbscan, limits, WholeBoxConfig{}, kFromLidar);
  ASSERT_EQ(with.size(), 1u);
  EXPECT_NEAR(with[0].visible.center.x(), 0.5, 0.1);
  limits.walls.enabled = false;
  EXPECT_TRUE(
      clusterAndBox(cloud, viewpoint, dbscan, limits, WholeBoxConfig{}, kFromLidar).empty());
}

}  // namespace
}  // namespace lvdot
