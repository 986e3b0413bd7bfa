// Bags that are not what the run needs: missing topics (the error lists the bag's
// topics), wrong types, bad messages inside a good bag, messages out of order.
#include <gtest/gtest.h>

#include <rosbag/bag.h>
#include <fstream>

#include "lvdot_ros/image.hpp"
#include "lvdot_ros/odometry.hpp"
#include "lvdot_ros/pointcloud.hpp"
#include "ros_fixtures.hpp"

using namespace lvdot;
using namespace lvdot::ros1;
using namespace lvdot::ros1::testing;

namespace {

constexpr double kT0 = 1700000000.0;

msg::Odometry odometry(double stamp) {
  return toOdometryMessage(OdometryMsg{stamp, Pose::Identity()}, "map", "base_link");
}

msg::PoseStamped poseStamped(double stamp) {
  msg::PoseStamped p;
  p.header.stamp = toRosTime(stamp);
  p.pose.orientation.w = 1.0;
  return p;
}

msg::PointCloud2 cloud(double stamp) {
  return toPointCloud2(LidarScan{stamp, {{1, 2, 3}}, {}}, "livox_frame");
}

// A message written at bag (receive) time `received`, header stamp as it is.
template <typename M>
void put(rosbag::Bag& bag, const std::string& topic, double received, const M& message) {
  bag.write(topic, toRosTime(received), message);
}

std::string errorOf(const std::string& path, const BagReaderOptions& options = {}) {
  try {
    BagReader reader(path, options);
  } catch (const BagError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RosBagErrors, MissingRequiredTopicListsTheBagsTopics) {
  TempDir dir;
  const std::string path = dir.file("no_lidar.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int i = 0; i < 3; ++i) put(bag, "/odom", kT0 + i, odometry(kT0 + i));
    put(bag, "/velodyne_points", kT0, cloud(kT0));
  }
  EXPECT_EQ(errorOf(path), "");  // an absent sensor topic is simply not used
  BagReaderOptions options;
  options.lidar = Use::kRequire;
  const std::string e = errorOf(path, options);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("no LiDAR topic '/livox/lidar'"), std::string::npos) << e;
  EXPECT_NE(e.find("/odom  nav_msgs/Odometry  (3 messages)"), std::string::npos) << e;
  EXPECT_NE(e.find("/velodyne_points  sensor_msgs/PointCloud2  (1 messages)"), std::string::npos)
      << e;
  options.topics.lidar = "/velodyne_points";
  BagReader reader(path, options);
  EXPECT_TRUE(reader.hasLidar());
}

TEST(RosBagErrors, NoOdometryAndPoseFallback) {
  TempDir dir;
  const std::string path = dir.file("no_odom.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    put(bag, "/livox/lidar", kT0, cloud(kT0));
    put(bag, "/robot/pose", kT0, poseStamped(kT0));
  }
  const std::string e = errorOf(path);
  EXPECT_NE(e.find("no odometry"), std::string::npos) << e;
  EXPECT_NE(e.find("'/odom' (nav_msgs/Odometry)"), std::string::npos) << e;
  EXPECT_NE(e.find("'/pose' (geometry_msgs/PoseStamped)"), std::string::npos) << e;
  EXPECT_NE(e.find("/robot/pose  geometry_msgs/PoseStamped"), std::string::npos) << e;
  BagReaderOptions options;
  options.topics.pose = "/robot/pose";
  BagReader reader(path, options);
  EXPECT_EQ(reader.odometryTopic(), "/robot/pose");
  const Stamps s = readAll(reader);
  EXPECT_EQ(s.of[0].size(), 1u);
  EXPECT_EQ(s.of[1].size(), 1u);
}

TEST(RosBagErrors, WrongTypeNamesTopicAndType) {
  TempDir dir;
  const std::string path = dir.file("wrong.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    put(bag, "/odom", kT0, poseStamped(kT0));
  }
  std::string e = errorOf(path);
  EXPECT_NE(e.find("topic /odom has type geometry_msgs/PoseStamped, expected nav_msgs/Odometry"),
            std::string::npos)
      << e;
  const std::string path2 = dir.file("wrong_lidar.bag");
  {
    rosbag::Bag bag(path2, rosbag::bagmode::Write);
    put(bag, "/odom", kT0, odometry(kT0));
    put(bag, "/livox/lidar", kT0, odometry(kT0));
  }
  e = errorOf(path2);
  EXPECT_NE(e.find("/livox/lidar has type nav_msgs/Odometry, expected sensor_msgs/PointCloud2"),
            std::string::npos)
      << e;
  BagReaderOptions ignore;
  ignore.lidar = Use::kIgnore;  // a topic that is not used is not checked
  EXPECT_EQ(errorOf(path2, ignore), "");
}

TEST(RosBagErrors, NotABagOrNoFile) {
  TempDir dir;
  EXPECT_NE(errorOf(dir.file("absent.bag")).find("no such file"), std::string::npos);
  const std::string text = dir.file("text.bag");
  std::ofstream(text) << "hello, not a bag\n";
  const std::string e = errorOf(text);
  EXPECT_NE(e.find(text), std::string::npos) << e;
  EXPECT_NE(e.find("not a ROS bag"), std::string::npos) << e;
  // Writing: a folder that does not exist, and a stamp rosbag cannot take.
  const SensorRig rig = sim::defaultRig();
  EXPECT_THROW(BagWriter(dir.file("no/such/folder.bag"), rig), BagError);
  BagWriter writer(dir.file("w.bag"), rig);
  try {
    writer.write(OdometryMsg{-1.0, Pose::Identity()});
    FAIL();
  } catch (const BagError& error) {
    EXPECT_NE(std::string(error.what()).find("w.bag"), std::string::npos) << error.what();
  }
  writer.write(OdometryMsg{kT0, Pose::Identity()});  // tf_static still goes out first
  writer.close();
  EXPECT_EQ(writer.messages(), 2);
  const BagReader reader(dir.file("w.bag"));
  ASSERT_EQ(reader.topics().size(), 2u);
  EXPECT_EQ(reader.topics()[0].topic, "/tf_static");
  EXPECT_EQ(reader.topics()[1].topic, "/odom");
}

TEST(RosBagErrors, BadAndLateMessagesAreSkippedAndCounted) {
  TempDir dir;
  const std::string path = dir.file("odd.bag");
  {
    // As a recorder writes: in receive order, odometry every 0.1 s between the rest.
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    int next_odom = 0;
    const auto odomUntil = [&](double t) {
      for (; kT0 + 0.1 * next_odom <= t + 1e-9 && next_odom <= 20; ++next_odom)
        put(bag, "/odom", kT0 + 0.1 * next_odom, odometry(kT0 + 0.1 * next_odom));
    };
    msg::PointCloud2 big = cloud(kT0 + 0.3);
    big.is_bigendian = true;
    odomUntil(kT0 + 0.35);
    put(bag, "/livox/lidar", kT0 + 0.35, big);
    odomUntil(kT0 + 0.45);
    put(bag, "/livox/lidar", kT0 + 0.45, cloud(kT0 + 0.4));  // 0.05 s late: reordered
    ColorImage rgb{kT0 + 0.6, cv::Mat(2, 2, CV_8UC3, cv::Scalar(10, 20, 30))};
    msg::Image color = toColorMessage(rgb, "color");
    color.encoding = "rgb8";
    odomUntil(kT0 + 0.6);
    put(bag, "/camera/color/image_raw", kT0 + 0.6, color);
    color.encoding = "yuv422";
    odomUntil(kT0 + 0.7);
    put(bag, "/camera/color/image_raw", kT0 + 0.7, color);
    odomUntil(kT0 + 1.5);
    put(bag, "/livox/lidar", kT0 + 1.5, cloud(kT0 + 0.5));  // 1 s late: skipped
    odomUntil(kT0 + 2.0);
  }
  BagReader reader(path);
  std::vector<SensorMessage> all;
  while (auto m = reader.next()) all.push_back(std::move(*m));
  for (std::size_t i = 1; i < all.size(); ++i) EXPECT_GE(stampOf(all[i]), stampOf(all[i - 1]));
  const TopicCounts& lidar = reader.counts().at("/livox/lidar");
  EXPECT_EQ(lidar.read, 1);
  EXPECT_EQ(lidar.late, 1);
  EXPECT_EQ(lidar.invalid, 1);
  EXPECT_NE(lidar.first_error.find("big-endian"), std::string::npos) << lidar.first_error;
  const TopicCounts& color = reader.counts().at("/camera/color/image_raw");
  EXPECT_EQ(color.read, 1);
  EXPECT_EQ(color.invalid, 1);
  EXPECT_NE(color.first_error.find("yuv422"), std::string::npos) << color.first_error;
  EXPECT_EQ(all.size(), 21u + 1 + 1);
  for (const SensorMessage& m : all) {
    if (const auto* c = std::get_if<ColorImage>(&m)) {  // rgb8 came out as BGR
      EXPECT_EQ(c->image.at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));
    }
  }
}
