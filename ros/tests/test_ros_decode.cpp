// detail::decode on ROS1 wire data: a message cut short is a ConversionError naming the
// topic and type (what BagReader counts as invalid), not ROS's bare "Buffer Overrun".
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "message_source.hpp"

namespace lvdot::ros1 {
namespace {

TEST(RosDecode, ShortRos1MessageNamesTopicAndType) {
  msg::Odometry odom;
  odom.header.frame_id = "odom";
  odom.child_frame_id = "base_link";
  odom.pose.pose.position.x = 1.5;
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(odom));
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(out, odom);

  const detail::Connection connection{"/odom", "nav_msgs/Odometry", "*", "",
                                      detail::Encoding::kRos1};
  detail::RawMessage raw;
  raw.connection = &connection;
  raw.bytes = bytes.data();
  raw.size = bytes.size();
  EXPECT_EQ(detail::decode<msg::Odometry>(raw).pose.pose.position.x, 1.5);
  for (const std::size_t size : {std::size_t{0}, std::size_t{3}, bytes.size() - 1}) {
    raw.size = size;
    try {
      detail::decode<msg::Odometry>(raw);
      ADD_FAILURE() << size << " bytes decoded";
    } catch (const ConversionError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("/odom"), std::string::npos) << what;
      EXPECT_NE(what.find("nav_msgs/Odometry message of " + std::to_string(size) + " bytes"),
                std::string::npos)
          << what;
    }
  }
}

}  // namespace
}  // namespace lvdot::ros1
