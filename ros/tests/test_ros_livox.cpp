// Livox CustomMsg: bags written with rosbag (both drivers' types, their definitions stored
// with the connection) decoded through the stored definition; damaged messages and
// definitions rejected by name; timebase on the header's clock or another one.
#include <gtest/gtest.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <string>
#include <vector>

#include "lvdot_ros/livox.hpp"
#include "lvdot_ros/livox_msg.hpp"
#include "ros_fixtures.hpp"

using namespace lvdot;
using namespace lvdot::ros1;
using namespace lvdot::ros1::testing;

namespace {

constexpr std::uint32_t kSec = 1700000000, kNsec = 100000000;  // header stamp
constexpr std::uint64_t kTimebase = std::uint64_t{kSec} * 1000000000 + kNsec;

template <typename M>
M scanMessage(std::uint64_t timebase = kTimebase) {
  M m;
  m.header.stamp = ros::Time(kSec, kNsec);
  m.header.frame_id = "livox_frame";
  m.timebase = timebase;
  for (std::uint32_t i = 0; i < 3; ++i) {
    livox::CustomPoint p;
    p.offset_time = i * 40000000;  // 0, 40, 80 ms
    p.x = 1.0f + static_cast<float>(i);
    p.y = -2.0f;
    p.z = 0.5f * static_cast<float>(i);
    p.tag = static_cast<std::uint8_t>(i == 1 ? 0x01 : 0);  // a noise-flagged return is kept
    m.points.push_back(p);
  }
  m.point_num = static_cast<std::uint32_t>(m.points.size());
  return m;
}

struct Raw {
  std::string type, definition;
  std::vector<std::uint8_t> data;
};

// The one message of `path`, as stored: type, definition and serialized bytes.
Raw readBack(const std::string& path) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag);
  Raw raw;
  for (const rosbag::MessageInstance& m : view) {
    raw.type = m.getDataType();
    raw.definition = m.getMessageDefinition();
    raw.data.resize(m.size());
    ros::serialization::OStream s(raw.data.data(), static_cast<std::uint32_t>(raw.data.size()));
    m.write(s);
  }
  return raw;
}

template <typename M>
Raw roundTrip(const TempDir& dir, const M& message) {
  const std::string path = dir.file("livox.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    bag.write("/livox/lidar", message.header.stamp, message);
  }
  return readBack(path);
}

std::string errorOf(const Raw& raw) {
  try {
    LivoxDecoder(raw.definition, "/livox/lidar").decode(raw.data.data(), raw.data.size());
  } catch (const ConversionError& e) {
    return e.what();
  }
  return "";
}

template <typename M>
void expectDecoded(const std::string& type) {
  TempDir dir;
  const Raw raw = roundTrip(dir, scanMessage<M>());
  EXPECT_EQ(raw.type, type);
  EXPECT_TRUE(isLivoxCustomMsg(raw.type));
  const LidarScan scan =
      LivoxDecoder(raw.definition, "/livox/lidar").decode(raw.data.data(), raw.data.size());
  EXPECT_DOUBLE_EQ(scan.stamp, 1700000000.1);
  ASSERT_EQ(scan.points.size(), 3u);
  ASSERT_EQ(scan.times.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(scan.points[i], Point(1.0f + i, -2.0f, 0.5f * i));
    EXPECT_NEAR(scan.times[i], 1700000000.1 + 0.04 * i, 1e-6);  // timebase + offset_time
  }
}

}  // namespace

TEST(RosLivox, RecognisesBothDriversTypes) {
  EXPECT_TRUE(isLivoxCustomMsg("livox_ros_driver/CustomMsg"));
  EXPECT_TRUE(isLivoxCustomMsg("livox_ros_driver2/CustomMsg"));
  EXPECT_FALSE(isLivoxCustomMsg("sensor_msgs/PointCloud2"));
  EXPECT_FALSE(isLivoxCustomMsg("livox_ros_driver/CustomPoint"));
}

TEST(RosLivox, BagOfDriverOneDecodesThroughItsStoredDefinition) {
  expectDecoded<livox::CustomMsg>("livox_ros_driver/CustomMsg");
}

TEST(RosLivox, BagOfDriverTwoDecodesThroughItsStoredDefinition) {
  expectDecoded<livox::CustomMsg2>("livox_ros_driver2/CustomMsg");
}

TEST(RosLivox, StoredDefinitionNamesTheDependencies) {
  TempDir dir;
  const Raw raw = roundTrip(dir, scanMessage<livox::CustomMsg2>());
  EXPECT_NE(raw.definition.find("MSG: std_msgs/Header"), std::string::npos);
  EXPECT_NE(raw.definition.find("MSG: livox_ros_driver2/CustomPoint"), std::string::npos);
}

TEST(RosLivox, TimebaseOnAnotherClockPlacesOffsetsAtTheStamp) {
  TempDir dir;
  // 5 s since the sensor powered up, not the recorder's clock.
  const Raw raw = roundTrip(dir, scanMessage<livox::CustomMsg>(5000000000ULL));
  const LivoxDecoder decoder(raw.definition, "/livox/lidar");
  const LidarScan start = decoder.decode(raw.data.data(), raw.data.size());
  ASSERT_EQ(start.times.size(), 3u);
  EXPECT_NEAR(start.times[0], 1700000000.1, 1e-6);
  EXPECT_NEAR(start.times[2], 1700000000.18, 1e-6);
  const LidarScan end = decoder.decode(raw.data.data(), raw.data.size(), {"", true});
  EXPECT_NEAR(end.times[0], 1700000000.02, 1e-6);
  EXPECT_NEAR(end.times[2], 1700000000.1, 1e-6);  // the last point at the stamp
}

TEST(RosLivox, TimesOffLeavesThemEmpty) {
  TempDir dir;
  const Raw raw = roundTrip(dir, scanMessage<livox::CustomMsg>());
  PointTimeOptions off;
  off.enabled = false;
  const LidarScan scan =
      LivoxDecoder(raw.definition, "/t").decode(raw.data.data(), raw.data.size(), off);
  EXPECT_EQ(scan.points.size(), 3u);
  EXPECT_TRUE(scan.times.empty());
}

TEST(RosLivox, PointNumOffByOneIsRejected) {
  TempDir dir;
  auto m = scanMessage<livox::CustomMsg>();
  m.point_num += 1;
  const std::string e = errorOf(roundTrip(dir, m));
  EXPECT_NE(e.find("/livox/lidar"), std::string::npos) << e;
  EXPECT_NE(e.find("point_num 4 but 3 points"), std::string::npos) << e;
}

// A header stamp whose nsec is 1e9 or more is read as the words are, as ROS's deserializer
// reads every other message's stamp; ros::Time's constructor would have carried it past
// 32 bits of seconds and thrown (found by the livox fuzz target).
TEST(RosLivox, UnnormalisedStampIsReadAsItsWords) {
  TempDir dir;
  Raw raw = roundTrip(dir, scanMessage<livox::CustomMsg>());
  for (std::size_t i = 4; i < 12; ++i) raw.data[i] = 0xff;  // after seq: sec, nsec
  const LidarScan scan =
      LivoxDecoder(raw.definition, "/livox/lidar").decode(raw.data.data(), raw.data.size());
  EXPECT_DOUBLE_EQ(scan.stamp, 4294967295.0 + 4.294967295);
  EXPECT_EQ(scan.points.size(), 3u);
}

TEST(RosLivox, EveryTruncationIsRejectedByName) {
  TempDir dir;
  const Raw raw = roundTrip(dir, scanMessage<livox::CustomMsg>());
  for (std::size_t size = 0; size < raw.data.size(); ++size) {
    Raw cut = raw;
    cut.data.resize(size);
    const std::string e = errorOf(cut);
    EXPECT_NE(e.find("Livox CustomMsg on /livox/lidar"), std::string::npos) << size << ": " << e;
  }
  EXPECT_EQ(errorOf(raw), "");
}

TEST(RosLivox, DefinitionWithoutTheNeededFieldsIsRejected) {
  const std::string full = livox::customMsgDefinition("livox_ros_driver");
  const auto without = [&](const std::string& line) {
    std::string d = full;
    d.erase(d.find(line), line.size());
    try {
      LivoxDecoder decoder(d, "/livox/lidar");
    } catch (const ConversionError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (const char* line : {"uint32 offset_time", "float32 x", "float32 z", "uint64 timebase",
                           "CustomPoint[] points", "time stamp"}) {
    const std::string e = without(line);
    EXPECT_NE(e.find("/livox/lidar"), std::string::npos) << line << ": " << e;
  }
  // The first driver's first definition had no per-point time.
  const std::string old =
      "Header header\nuint64 timebase\nuint32 timestep\nuint32 point_num\nuint8 lidar_id\n"
      "uint8[3] rsvd\nCustomPoint[] points\n===\nMSG: std_msgs/Header\nuint32 seq\ntime stamp\n"
      "string frame_id\n===\nMSG: livox_ros_driver/CustomPoint\nfloat32 x\nfloat32 y\n"
      "float32 z\nuint8 reflectivity\nuint8 line\n";
  EXPECT_THROW(LivoxDecoder(old, "/livox/lidar"), ConversionError);
  EXPECT_THROW(LivoxDecoder("", "/livox/lidar"), ConversionError);
  EXPECT_THROW(LivoxDecoder("not a definition at all", "/livox/lidar"), ConversionError);
}

TEST(RosLivox, FieldOrderComesFromTheDefinition) {
  // A fork that moved offset_time last and wrote float64 coordinates: read as defined.
  const std::string def =
      "Header header\nuint64 timebase\nuint32 point_num\nuint8 lidar_id\nuint8[3] rsvd\n"
      "CustomPoint[] points\n===\nMSG: std_msgs/Header\nuint32 seq\ntime stamp\n"
      "string frame_id\n===\nMSG: my_livox/CustomPoint\nfloat64 x\nfloat64 y\nfloat64 z\n"
      "uint8 reflectivity\nuint8 tag\nuint8 line\nuint32 offset_time\n";
  std::vector<std::uint8_t> b;
  const auto put = [&](auto v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    b.insert(b.end(), p, p + sizeof v);
  };
  put(std::uint32_t{0}), put(kSec), put(kNsec), put(std::uint32_t{0});  // header, empty frame
  put(kTimebase), put(std::uint32_t{1}), put(std::uint8_t{0});
  put(std::uint8_t{0}), put(std::uint8_t{0}), put(std::uint8_t{0});
  put(std::uint32_t{1});  // one point
  put(2.5), put(-1.0), put(0.25), put(std::uint8_t{9}), put(std::uint8_t{0}), put(std::uint8_t{2});
  put(std::uint32_t{30000000});
  const LidarScan scan = LivoxDecoder(def, "/x").decode(b.data(), b.size());
  ASSERT_EQ(scan.points.size(), 1u);
  EXPECT_EQ(scan.points[0], Point(2.5f, -1.0f, 0.25f));
  EXPECT_NEAR(scan.times[0], 1700000000.13, 1e-6);
}
