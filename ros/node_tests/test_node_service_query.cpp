#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "service_query.hpp"

namespace lvdot::ros1 {
namespace {

Obstacle at(int id, double x, double y, bool dynamic = true) {
  Obstacle o;
  o.id = id;
  o.box.center = {x, y, 0.9};
  o.box.size = {0.5, 0.5, 1.8};
  o.dynamic = dynamic;
  return o;
}

std::vector<int> ids(const std::vector<Obstacle>& obstacles) {
  std::vector<int> out;
  for (const Obstacle& o : obstacles) out.push_back(o.id);
  return out;
}

TEST(NodeServiceQuery, NearestFirstDynamicOnlyWithinRange) {
  ObstacleFrame frame;
  // Distances from (1, 0, 0.9): id 1 → 3, id 2 → 1, id 3 → 2 (static), id 4 → 5 (out), id 5 → 2.
  frame.obstacles = {at(1, 4, 0), at(2, 2, 0), at(3, 1, 2, false), at(4, 6, 0), at(5, 1, -2)};
  EXPECT_EQ(ids(dynamicWithin(frame, {1, 0, 0.9}, 4.0)), (std::vector<int>{2, 5, 1}));
}

TEST(NodeServiceQuery, RangeIsInclusiveAndTiesGoBySmallerId) {
  ObstacleFrame frame;
  frame.obstacles = {at(9, 0, 3), at(4, 3, 0), at(7, 0, -3)};  // all exactly 3 m away
  EXPECT_EQ(ids(dynamicWithin(frame, {0, 0, 0.9}, 3.0)), (std::vector<int>{4, 7, 9}));
  EXPECT_TRUE(dynamicWithin(frame, {0, 0, 0.9}, 2.999).empty());
}

TEST(NodeServiceQuery, OddQueriesGiveNone) {
  ObstacleFrame frame;
  frame.obstacles = {at(1, 0, 0), at(2, 1, 0)};
  frame.obstacles[1].box.center.x() = std::nan("");
  const double nan = std::nan("");
  EXPECT_TRUE(dynamicWithin(frame, {0, 0, 0.9}, -1.0).empty());
  EXPECT_TRUE(dynamicWithin(frame, {0, 0, 0.9}, nan).empty());
  EXPECT_TRUE(dynamicWithin(frame, {nan, 0, 0}, 10.0).empty());
  EXPECT_TRUE(dynamicWithin(ObstacleFrame{}, {0, 0, 0}, 10.0).empty());
  // Infinite range: every dynamic obstacle with a finite centre.
  EXPECT_EQ(ids(dynamicWithin(frame, {0, 0, 0.9}, std::numeric_limits<double>::infinity())),
            (std::vector<int>{1}));
}

}  // namespace
}  // namespace lvdot::ros1
