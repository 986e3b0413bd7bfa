// The reorder buffer: header-stamp order within the window, late messages dropped.
#include <gtest/gtest.h>

#include "lvdot_ros/reorder_buffer.hpp"

using namespace lvdot;
using namespace lvdot::ros1;

namespace {

SensorMessage odom(double stamp) {
  return OdometryMsg{stamp, Pose::Identity()};
}
SensorMessage scan(double stamp) {
  return LidarScan{stamp, {}, {}};
}

}  // namespace

TEST(RosReorder, SortsWithinTheWindowAndHoldsForIt) {
  ReorderBuffer buffer(0.5);
  // A scan stamped 10.0 arrives 0.1 s late, after odometry of 10.05 and 10.1.
  EXPECT_TRUE(buffer.push(odom(10.05), 10.05));
  EXPECT_TRUE(buffer.push(odom(10.1), 10.1));
  EXPECT_TRUE(buffer.push(scan(10.0), 10.1, "/livox/lidar"));
  EXPECT_FALSE(buffer.pop(10.55));  // the scan, first out, was received 0.45 s ago: held
  auto m = buffer.pop(10.6);
  ASSERT_TRUE(m);
  EXPECT_TRUE(std::holds_alternative<LidarScan>(m->message));  // smallest stamp first
  EXPECT_EQ(stampOf(m->message), 10.0);
  EXPECT_EQ(m->topic, "/livox/lidar");  // the topic travels with its message
  EXPECT_EQ(stampOf(buffer.pop(10.6)->message), 10.05);
  EXPECT_EQ(stampOf(buffer.pop(0.0, true)->message), 10.1);
  EXPECT_TRUE(buffer.empty());
}

TEST(RosReorder, DropsWhatComesLaterThanTheWindow) {
  ReorderBuffer buffer(0.5);
  buffer.push(odom(10.0), 10.0);
  ASSERT_TRUE(buffer.pop(10.6));
  EXPECT_FALSE(buffer.push(scan(9.9), 10.6));  // older than a released stamp
  EXPECT_TRUE(buffer.push(scan(10.0), 10.6));  // equal stamps are still in order
  EXPECT_EQ(buffer.size(), 1u);
}

TEST(RosReorder, EqualStampsKeepArrivalOrder) {
  ReorderBuffer buffer(0.0);
  buffer.push(odom(5.0), 5.0);
  buffer.push(scan(5.0), 5.0);
  buffer.push(odom(4.0), 5.0);
  EXPECT_EQ(stampOf(buffer.pop(5.0)->message), 4.0);
  EXPECT_TRUE(std::holds_alternative<OdometryMsg>(buffer.pop(5.0)->message));
  EXPECT_TRUE(std::holds_alternative<LidarScan>(buffer.pop(5.0)->message));
  EXPECT_FALSE(buffer.pop(5.0, true));
}
