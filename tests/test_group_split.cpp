// People walking side by side, one cluster, split into persons; single objects that are as
// wide (a person with outstretched arms, with a cart, a table, a shelf) stay whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lvdot/detection/box_clusters.hpp"
#include "lvdot/detection/group_split.hpp"
#include "lvdot/io/config_yaml.hpp"

using namespace lvdot;

namespace {

const Eigen::Vector3d kSensor(0.0, 0.0, 1.1);

// The near half of a vertical cylinder seen from the sensor: rings `step` m apart in z,
// points about `step` m apart along each ring (a LiDAR's samples a few metres away).
void addHalfCylinder(Cloud& out, const Eigen::Vector2d& axis, double r, double z0, double z1,
                     double step) {
  const Eigen::Vector2d to_sensor = (kSensor.head<2>() - axis).normalized();
  const double base = std::atan2(to_sensor.y(), to_sensor.x());
  const int per_ring = std::max(3, static_cast<int>(std::ceil(M_PI * r / step)));
  for (double z = z0; z <= z1 + 1e-9; z += step) {
    for (int k = 0; k < per_ring; ++k) {
      const double a = base - M_PI / 2 * 0.95 + M_PI * 0.95 * k / (per_ring - 1);
      out.emplace_back(axis.x() + r * std::cos(a), axis.y() + r * std::sin(a), z);
    }
  }
}

// A person: legs cut by the beams below 0.3 m, a body up to the shoulders, a head above.
Cloud person(const Eigen::Vector2d& axis, double height, double step = 0.04) {
  Cloud out;
  const double shoulders = 0.82 * height;
  addHalfCylinder(out, axis, 0.25, 0.3, shoulders, step);
  addHalfCylinder(out, axis, 0.1, shoulders + step, height, step);
  return out;
}

// The faces of an axis-aligned box the sensor (at x < box) sees: the front face, and the
// top when it lies below the sensor.
Cloud boxSurface(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double step) {
  Cloud out;
  for (double y = lo.y(); y <= hi.y() + 1e-9; y += step)
    for (double z = std::max(lo.z(), 0.3); z <= hi.z() + 1e-9; z += step)
      out.emplace_back(lo.x(), y, z);
  if (hi.z() < kSensor.z())
    for (double x = lo.x() + step; x <= hi.x() + 1e-9; x += step)
      for (double y = lo.y(); y <= hi.y() + 1e-9; y += step) out.emplace_back(x, y, hi.z());
  return out;
}

Cloud joined(std::vector<Cloud> parts) {
  Cloud out;
  for (const Cloud& c : parts) out.insert(out.end(), c.begin(), c.end());
  return out;
}

std::vector<Detection> boxes(const Cloud& cluster) {
  ClusterLimits limits;
  limits.split = ClusterSplitConfig{};
  limits.groups = GroupSplitConfig{};
  return boxClusters({cluster}, kSensor, limits, WholeBoxConfig{}, 0);
}

// The detections' centres sorted by y, to compare with people standing along y.
std::vector<Eigen::Vector2d> centresByY(const std::vector<Detection>& found) {
  std::vector<Eigen::Vector2d> out;
  for (const Detection& d : found) out.push_back(d.box.center.head<2>());
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.y() < b.y(); });
  return out;
}

}  // namespace

TEST(GroupSplit, TwoPeopleHalfAMetreApartBecomeTwo) {
  // Bodies 0.5 m apart (centres 1 m), 4 m ahead, walking towards the sensor.
  const Cloud group = joined({person({4.0, -0.5}, 1.7), person({4.0, 0.5}, 1.8)});
  const std::vector<Cloud> parts = splitGroup(group, GroupSplitConfig{}, WholeBoxConfig{});
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].size() + parts[1].size(), group.size());
  const std::vector<Detection> found = boxes(group);
  ASSERT_EQ(found.size(), 2u);
  const auto c = centresByY(found);
  EXPECT_NEAR(c[0].y(), -0.5, 0.05);
  EXPECT_NEAR(c[1].y(), 0.5, 0.05);
  for (const Eigen::Vector2d& p : c) EXPECT_NEAR(p.x(), 4.0, 0.1);
  for (const Detection& d : found) {
    EXPECT_NEAR(d.box.size.x(), 0.5, 0.05);
    EXPECT_DOUBLE_EQ(d.box.min().z(), 0.0);  // whole boxes, floor to top
  }
}

TEST(GroupSplit, ThreePeopleHalfAMetreApartBecomeThree) {
  const Cloud group =
      joined({person({5.0, -1.0}, 1.6), person({5.0, 0.0}, 1.85), person({5.0, 1.0}, 1.7)});
  const auto c = centresByY(boxes(group));
  ASSERT_EQ(c.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i].y(), i - 1.0, 0.05) << i;
}

TEST(GroupSplit, PeopleShoulderToShoulderAreSplitByTheirHeads) {
  // 5 cm between the bodies: no gap a DBSCAN or a gap test could see, but two heads.
  const Cloud group = joined({person({4.0, -0.275}, 1.75), person({4.0, 0.275}, 1.7)});
  const auto c = centresByY(boxes(group));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].y(), -0.275, 0.08);
  EXPECT_NEAR(c[1].y(), 0.275, 0.08);
}

TEST(GroupSplit, SideBySideAlongTheLineOfSightBecomeTwo) {
  // A pair walking across the view: the far one half hidden behind the near one.
  Cloud group = person({3.0, 0.0}, 1.7);
  Cloud far;
  addHalfCylinder(far, {4.0, 0.3}, 0.25, 0.3, 1.4, 0.04);  // the part beside the near body
  addHalfCylinder(far, {4.0, 0.3}, 0.1, 1.44, 1.75, 0.04);
  for (const Point& p : far)
    if (p.y() > 0.25) group.push_back(p);  // what shows beside the near one
  const std::vector<Detection> found = boxes(group);
  EXPECT_EQ(found.size(), 2u);
}

TEST(GroupSplit, OnePersonWithOutstretchedArmsStaysOne) {
  // Arms out to 0.8 m either side at shoulder height: a 1.6 m wide cluster, one head.
  const Cloud arms = boxSurface({3.9, -0.8, 1.32}, {4.0, 0.8, 1.42}, 0.04);
  const Cloud one = joined({person({4.0, 0.0}, 1.75), arms});
  EXPECT_GT(boundingBox(one).size.y(), 1.5);
  EXPECT_TRUE(splitGroup(one, GroupSplitConfig{}, WholeBoxConfig{}).empty());
  EXPECT_EQ(boxes(one).size(), 1u);
}

TEST(GroupSplit, PersonWithACartIsTheTallLowSplitNotAGroup) {
  // The cart (0.9 m tall) in front of its pusher, touching: heights split them, not heads.
  const Cloud cart = boxSurface({3.25, -0.3, 0.3}, {4.15, 0.3, 0.9}, 0.04);
  const Cloud cluster = joined({person({4.45, 0.0}, 1.75), cart});
  EXPECT_TRUE(splitGroup(cluster, GroupSplitConfig{}, WholeBoxConfig{}).empty());
  EXPECT_EQ(boxes(cluster).size(), 2u);  // splitTallFromLow's person and cart
}

TEST(GroupSplit, TableAndShelfAreNotPeople) {
  const Cloud table = boxSurface({4.0, -0.6, 0.3}, {4.8, 0.6, 0.75}, 0.04);
  EXPECT_TRUE(splitGroup(table, GroupSplitConfig{}, WholeBoxConfig{}).empty());
  EXPECT_EQ(boxes(table).size(), 1u);
  // A free-standing shelf 1.5 m wide, 1.8 m tall, densely and sparsely sampled (a voxel
  // filter's 0.1 m grid).
  for (const double step : {0.03, 0.1}) {
    const Cloud shelf = boxSurface({4.0, -0.75, 0.3}, {4.4, 0.75, 1.8}, step);
    EXPECT_TRUE(splitGroup(shelf, GroupSplitConfig{}, WholeBoxConfig{}).empty()) << step;
    EXPECT_EQ(boxes(shelf).size(), 1u) << step;
  }
}

TEST(GroupSplit, WallStripSeenThroughAGapInACrowdIsNotTwoPeople) {
  // A wall 6 m away seen between people: two strips with a 0.25 m occlusion gap, as wide
  // as two people and as tall, but straight.
  const Cloud wall = joined({boxSurface({6.0, -0.8, 0.3}, {6.0, -0.1, 1.8}, 0.04),
                             boxSurface({6.0, 0.15, 0.3}, {6.0, 0.8, 1.8}, 0.04)});
  EXPECT_TRUE(splitGroup(wall, GroupSplitConfig{}, WholeBoxConfig{}).empty());
  GroupSplitConfig straight_ok;
  straight_ok.min_thickness = 0.0;
  EXPECT_EQ(splitGroup(wall, straight_ok, WholeBoxConfig{}).size(), 2u);  // the check is what holds
  // Two people reaching the roof band's margin: structure, and not split into boxes either.
  ClusterLimits limits;
  limits.groups = GroupSplitConfig{};
  limits.max_top = 1.75;
  const Cloud group = joined({person({4.0, -0.5}, 1.7), person({4.0, 0.5}, 1.8)});
  EXPECT_TRUE(boxClusters({group}, kSensor, limits, WholeBoxConfig{}, 0).empty());
}

TEST(GroupSplit, SameSplitWhateverThePointOrder) {
  const Cloud group =
      joined({person({5.0, -1.0}, 1.6), person({5.0, 0.0}, 1.85), person({5.0, 1.0}, 1.7)});
  Cloud reversed(group.rbegin(), group.rend());
  const auto a = splitGroup(group, GroupSplitConfig{}, WholeBoxConfig{});
  const auto b = splitGroup(reversed, GroupSplitConfig{}, WholeBoxConfig{});
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  std::vector<std::size_t> sa, sb;
  for (int i = 0; i < 3; ++i) {
    sa.push_back(a[i].size());
    sb.push_back(b[i].size());
  }
  std::sort(sa.begin(), sa.end());
  std::sort(sb.begin(), sb.end());
  EXPECT_EQ(sa, sb);
}

TEST(GroupSplit, DisabledOrTooFewPointsLeavesTheCluster) {
  const Cloud group = joined({person({4.0, -0.5}, 1.7), person({4.0, 0.5}, 1.8)});
  GroupSplitConfig off;
  off.enabled = false;
  EXPECT_TRUE(splitGroup(group, off, WholeBoxConfig{}).empty());
  EXPECT_TRUE(splitGroup(Cloud{}, GroupSplitConfig{}, WholeBoxConfig{}).empty());
  // Two sparse people far away: 3 top-band points each, below min_band_points.
  const Cloud sparse = joined({person({12.0, -0.5}, 1.7, 0.5), person({12.0, 0.5}, 1.8, 0.5)});
  EXPECT_TRUE(splitGroup(sparse, GroupSplitConfig{}, WholeBoxConfig{}).empty());
}

TEST(GroupSplit, ConfigKeysSharedByTheDetectorsAndTheirRanges) {
  const Config c = parseConfig("structure: {group_split: {enabled: false, max_people: 3}}\n");
  EXPECT_FALSE(c.structure.group_split.enabled);
  EXPECT_EQ(c.structure.group_split.max_people, 3);
  EXPECT_DOUBLE_EQ(c.structure.group_split.min_gap, GroupSplitConfig{}.min_gap);
  for (const GroupSplitConfig& g : {withStructure(c.lidar, c.structure).group_split,
                                    withStructure(c.depth, c.structure).group_split,
                                    withStructure(c.udepth, c.structure).group_split}) {
    EXPECT_FALSE(g.enabled);
    EXPECT_EQ(g.max_people, 3);
  }
  EXPECT_TRUE(Config{}.structure.group_split.enabled);  // on by default
  try {
    parseConfig("structure: {group_split: {max_people: 1}}\n", "test.yaml");
    FAIL() << "max_people 1 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "structure.group_split.max_people");
  }
}
