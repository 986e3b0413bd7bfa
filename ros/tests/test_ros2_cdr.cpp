// CDR (XCDR1): the alignment rules on a known layout, both endians, every message type
// lvdot reads decoding what was encoded, and damaged data rejected, never a crash.
#include <gtest/gtest.h>

#include <random>

#include "cdr.hpp"
#include "cdr_msgs.hpp"
#include "lvdot_ros/livox.hpp"
#include "ros2_fixtures.hpp"

namespace lvdot::ros1::testing {

namespace {

msg::Header header(const char* frame) {
  msg::Header h;
  h.stamp.sec = 1700000000;
  h.stamp.nsec = 123456789;
  h.frame_id = frame;
  return h;
}

msg::Odometry odometry() {
  msg::Odometry m;
  m.header = header("odom");
  m.child_frame_id = "base_link";
  m.pose.pose.position.x = 1.5;
  m.pose.pose.position.y = -2.25;
  m.pose.pose.position.z = 0.125;
  m.pose.pose.orientation.z = 0.6;
  m.pose.pose.orientation.w = 0.8;
  for (std::size_t i = 0; i < 36; ++i) m.pose.covariance[i] = 0.01 * static_cast<double>(i);
  m.twist.twist.linear.x = 0.5;
  m.twist.twist.angular.z = -0.1;
  return m;
}

std::uint64_t u64At(const std::vector<std::uint8_t>& b, std::size_t at, bool big) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) v |= std::uint64_t{b[at + (big ? 7 - i : i)]} << (8 * i);
  return v;
}

}  // namespace

TEST(Ros2Cdr, PoseStampedHasTheAlignedLayoutBothEndians) {
  msg::PoseStamped m;
  m.header = header("ab");
  m.pose.position.x = 3.0;
  m.pose.orientation.w = 1.0;
  for (const bool big : {false, true}) {
    const std::vector<std::uint8_t> b = cdr::write(m, big);
    // Encapsulation; sec, nanosec; string length 3 ("ab" and NUL) then the chars at 12..14
    // (counted after the 4-byte header); one pad byte; seven float64 from byte 16.
    ASSERT_EQ(b.size(), 4u + 16u + 7u * 8u);
    EXPECT_EQ(b[0], 0);
    EXPECT_EQ(b[1], big ? 0 : 1);
    EXPECT_EQ(b[4 + (big ? 11 : 8)], 3);  // string length incl. NUL
    EXPECT_EQ(b[4 + 12], 'a');
    EXPECT_EQ(b[4 + 14], 0);
    EXPECT_EQ(b[4 + 15], 0);  // padding to the float64
    double x = 0.0;
    const std::uint64_t bits = u64At(b, 4 + 16, big);
    std::memcpy(&x, &bits, 8);
    EXPECT_EQ(x, 3.0);
    msg::PoseStamped back;
    cdr::read(b.data(), b.size(), back);
    EXPECT_EQ(back, m);
  }
}

TEST(Ros2Cdr, EveryTypeDecodesWhatWasEncodedBothEndians) {
  msg::PointCloud2 cloud;
  cloud.header = header("lidar");
  cloud.height = 1;
  cloud.width = 2;
  msg::PointField f;
  f.name = "x";
  f.offset = 0;
  f.datatype = 7;
  f.count = 1;
  cloud.fields = {f, f};
  cloud.fields[1].name = "intensity";
  cloud.point_step = 8;
  cloud.row_step = 16;
  cloud.data.assign(16, 7);
  cloud.is_dense = 1;
  msg::Image image;
  image.header = header("cam");
  image.height = 2;
  image.width = 3;
  image.encoding = "16UC1";
  image.step = 6;
  image.data.assign(12, 9);
  msg::CompressedImage jpeg;
  jpeg.header = header("cam");
  jpeg.format = "jpeg";
  jpeg.data.assign(5, 1);
  msg::CameraInfo info;
  info.header = header("cam");
  info.width = 640;
  info.height = 480;
  info.distortion_model = "plumb_bob";
  info.D = {0.1, -0.2, 0.0, 0.0, 0.01};
  info.K = {600, 0, 320, 0, 600, 240, 0, 0, 1};
  info.P[0] = 600;
  info.roi.do_rectify = 1;
  msg::TFMessage tf;
  msg::TransformStamped t;
  t.header = header("base_link");
  t.child_frame_id = "lidar";
  t.transform.translation.z = 0.3;
  t.transform.rotation.w = 1.0;
  tf.transforms = {t, t};
  tf.transforms[1].child_frame_id = "camera";
  for (const bool big : {false, true}) {
    SCOPED_TRACE(big ? "big endian" : "little endian");
    const auto roundTrip = [&](const auto& m) {
      std::decay_t<decltype(m)> back;
      const std::vector<std::uint8_t> b = cdr::write(m, big);
      cdr::read(b.data(), b.size(), back);
      EXPECT_EQ(back, m);
    };
    roundTrip(cloud);
    roundTrip(image);
    roundTrip(jpeg);
    roundTrip(info);
    roundTrip(odometry());
    roundTrip(tf);
    const std::vector<std::uint8_t> b = cdr::write(image, big);
    const ImageView view = cdr::readImage(b.data(), b.size(), "/cam");
    EXPECT_EQ(view.encoding, "16UC1");
    EXPECT_EQ(view.width, 3u);
    EXPECT_EQ(view.size, 12u);
    EXPECT_EQ(view.stamp, toSeconds(image.header.stamp));
    EXPECT_GE(view.data, b.data());  // in place
  }
}

TEST(Ros2Cdr, LivoxCustomMsgReadsAsTheRos1Decoder) {
  livox::CustomMsg2 m;
  m.header = header("livox_frame");
  m.timebase = 1700000000123456789ull;
  m.point_num = 3;
  for (int i = 0; i < 3; ++i) {
    livox::CustomPoint p;
    p.offset_time = static_cast<std::uint32_t>(10000000 * i);  // 10 ms apart
    p.x = 1.0f + static_cast<float>(i);
    p.y = -0.5f;
    p.z = 0.25f * static_cast<float>(i);
    p.tag = 0x10;
    m.points.push_back(p);
  }
  const LivoxDecoder decoder(cdr::kLivoxDefinition, "/livox/lidar");
  for (const bool big : {false, true}) {
    const std::vector<std::uint8_t> b = cdr::write(m, big);
    const std::vector<std::uint8_t> ros1 = cdr::livoxToRos1(b.data(), b.size());
    const LidarScan scan = decoder.decode(ros1.data(), ros1.size());
    ASSERT_EQ(scan.points.size(), 3u);
    EXPECT_FLOAT_EQ(scan.points[2].x(), 3.0f);
    EXPECT_FLOAT_EQ(scan.points[2].z(), 0.5f);
    ASSERT_EQ(scan.times.size(), 3u);
    EXPECT_NEAR(scan.times[2] - scan.times[0], 0.02, 1e-6);  // a double step at 1.7e9 s
  }
}

TEST(Ros2Cdr, EveryShortenedMessageIsTruncatedNotACrash) {
  const std::vector<std::uint8_t> b = cdr::write(odometry());
  for (std::size_t n = 0; n < b.size(); ++n) {
    msg::Odometry m;
    EXPECT_THROW(cdr::read(b.data(), n, m), cdr::Truncated) << n;
  }
  msg::Odometry whole;
  EXPECT_NO_THROW(cdr::read(b.data(), b.size(), whole));
}

TEST(Ros2Cdr, OtherEncapsulationsAreRejected) {
  std::vector<std::uint8_t> b = cdr::write(odometry());
  for (const std::uint8_t kind : {2, 3, 0x10, 0x11}) {  // parameter lists, XCDR2
    b[1] = kind;
    msg::Odometry m;
    try {
      cdr::read(b.data(), b.size(), m);
      ADD_FAILURE() << "accepted encapsulation " << int{kind};
    } catch (const ConversionError& e) {
      EXPECT_NE(std::string(e.what()).find("expected plain CDR"), std::string::npos) << e.what();
    }
  }
}

TEST(Ros2Cdr, RandomlyDamagedMessagesThrowOrDecodeNeverCrash) {
  std::mt19937 rng(7);
  const std::vector<std::uint8_t> clean = cdr::write(odometry());
  msg::TFMessage tf;
  tf.transforms.resize(3);
  const std::vector<std::uint8_t> clean_tf = cdr::write(tf);
  for (int trial = 0; trial < 2000; ++trial) {
    for (const auto* source : {&clean, &clean_tf}) {
      std::vector<std::uint8_t> b = *source;
      for (int k = 0; k < 3; ++k) b[4 + rng() % (b.size() - 4)] = static_cast<std::uint8_t>(rng());
      b.resize(4 + rng() % (b.size() - 3));
      try {
        msg::Odometry m;
        cdr::read(b.data(), b.size(), m);
        msg::TFMessage t;
        cdr::read(b.data(), b.size(), t);
        cdr::livoxToRos1(b.data(), b.size());
      } catch (const ConversionError&) {
      }
    }
  }
}

}  // namespace lvdot::ros1::testing
