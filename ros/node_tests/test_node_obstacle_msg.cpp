#include <gtest/gtest.h>

#include "obstacle_msg.hpp"

namespace lvdot::ros1 {
namespace {

TEST(NodeObstacleMsg, ArrayCarriesEveryFieldAndComesBackIdentical) {
  ObstacleFrame frame;
  frame.stamp = 1700000003.1234567;  // not a whole number of ns as a double
  frame.frame_id = "map";
  Obstacle o;
  o.id = 7;
  o.box.center = {1.5, -2.25, 0.9};
  o.box.size = {0.6, 0.4, 1.8};
  o.velocity = {0.5, -0.1, 0.0};
  o.dynamic = true;
  o.person = true;
  o.age = 12;
  frame.obstacles = {o};
  const msg::ObstacleArray array = toObstacleArray(frame);
  EXPECT_EQ(array.header.stamp.sec, 1700000003u);
  // The double's step here is 2^-22 s ≈ 238 ns: the nanosecond is the nearest to that value.
  EXPECT_NEAR(array.header.stamp.nsec, 123456700, 120);
  EXPECT_EQ(toStd(array.header.frame_id), "map");
  ASSERT_EQ(array.obstacles.size(), 1u);
  EXPECT_EQ(array.obstacles[0].id, 7);
  EXPECT_EQ(array.obstacles[0].center.y, -2.25);
  EXPECT_EQ(array.obstacles[0].size.z, 1.8);
  EXPECT_EQ(array.obstacles[0].velocity.x, 0.5);
  EXPECT_TRUE(array.obstacles[0].person);
  EXPECT_EQ(array.obstacles[0].age, 12);

  const ObstacleFrame back = fromObstacleArray(array);
  EXPECT_EQ(back.stamp, frame.stamp);  // bit-identical through the nanosecond stamp
  EXPECT_EQ(back.frame_id, "map");
  ASSERT_EQ(back.obstacles.size(), 1u);
  EXPECT_EQ(back.obstacles[0].id, 7);
  EXPECT_EQ(back.obstacles[0].box.center, o.box.center);
  EXPECT_EQ(back.obstacles[0].box.size, o.box.size);
  EXPECT_EQ(back.obstacles[0].velocity, o.velocity);
  EXPECT_TRUE(back.obstacles[0].dynamic);
  EXPECT_EQ(back.obstacles[0].age, 12);
}

TEST(NodeObstacleMsg, SerialisedSizeMatchesTheWireLayout) {
  ObstacleFrame frame;
  frame.stamp = 1700000000.0;
  frame.frame_id = "map";
  frame.obstacles.resize(2);
  // Header: seq 4 + stamp 8 + frame_id 4+3; array length 4; per obstacle
  // id 4 + 3 × 3 doubles 72 + 2 bools + age 4 + prediction length 4 = 86.
  EXPECT_EQ(ros::serialization::serializationLength(toObstacleArray(frame)),
            4u + 8u + 7u + 4u + 2u * 86u);
  // A path point: t 8 + centre 24 + cov 4 × 8 = 64.
  frame.obstacles[0].prediction.resize(8);
  EXPECT_EQ(ros::serialization::serializationLength(toObstacleArray(frame)),
            4u + 8u + 7u + 4u + 2u * 86u + 8u * 64u);
}

TEST(NodeObstacleMsg, PredictedPathComesBackIdentical) {
  ObstacleFrame frame;
  frame.stamp = 1700000000.5;
  Obstacle o;
  o.id = 3;
  for (int k = 1; k <= 2; ++k) {
    PathPoint p;
    p.t = 0.25 * k;
    p.center = {1.0 + k, -0.5 * k, 0.85};
    p.cov << 0.01 * k, 0.001, 0.002, 0.03 * k;
    o.prediction.push_back(p);
  }
  frame.obstacles = {o};
  const msg::ObstacleArray array = toObstacleArray(frame);
  ASSERT_EQ(array.obstacles[0].prediction.size(), 2u);
  EXPECT_EQ(array.obstacles[0].prediction[1].center.x, 3.0);
  EXPECT_EQ(array.obstacles[0].prediction[0].cov[1], 0.001);  // row-major
  EXPECT_EQ(array.obstacles[0].prediction[0].cov[2], 0.002);
  const auto back = fromObstacleArray(array).obstacles.at(0).prediction;
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t k = 0; k < back.size(); ++k) {
    EXPECT_EQ(back[k].t, o.prediction[k].t);
    EXPECT_EQ(back[k].center, o.prediction[k].center);
    EXPECT_EQ(back[k].cov, o.prediction[k].cov);
  }
}

TEST(NodeObstacleMsg, UnrepresentableStampThrows) {
  ObstacleFrame frame;
  frame.stamp = -1.0;
  EXPECT_THROW(toObstacleArray(frame), ConversionError);
}

}  // namespace
}  // namespace lvdot::ros1
