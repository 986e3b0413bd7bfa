// sensor_msgs/Image ↔ DepthFrame / ColorImage: 16UC1 millimetres and 32FC1 metres, row
// padding, rgb8 vs bgr8 channel order, unsupported encodings named with their topic.
#include <gtest/gtest.h>

#include <ros/serialization.h>

#include <cstring>
#include <limits>
#include <opencv2/core.hpp>

#include "image_wire.hpp"
#include "lvdot/core/depth_pixels.hpp"
#include "lvdot_ros/image.hpp"

using namespace lvdot;
using namespace lvdot::ros1;

namespace {

msg::Image image(const char* encoding, std::uint32_t w, std::uint32_t h, std::uint32_t step) {
  msg::Image m;
  m.header.stamp = ros::Time(1700000000, 66666667);
  m.encoding = encoding;
  m.width = w;
  m.height = h;
  m.step = step;
  m.data.assign(std::size_t{step} * h, 0xCD);  // padding bytes stay 0xCD
  return m;
}

template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const ConversionError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RosImage, Depth16uc1RoundTripInMillimetres) {
  DepthFrame frame;
  frame.stamp = 1700000000.0666667;
  frame.depth = cv::Mat(2, 3, CV_32FC1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float values[6] = {1.2344f, 1.2346f, 0.0f, nan, -1.0f, 70.0f};
  std::memcpy(frame.depth.data, values, sizeof values);
  const msg::Image m = toDepthImage(frame, "camera_depth_optical_frame");
  EXPECT_EQ(m.encoding, "16UC1");
  EXPECT_EQ(m.step, 6u);
  std::uint16_t mm[6];
  std::memcpy(mm, m.data.data(), sizeof mm);
  EXPECT_EQ(mm[0], 1234);  // rounded, not truncated
  EXPECT_EQ(mm[1], 1235);
  EXPECT_EQ(mm[2], 0);
  EXPECT_EQ(mm[3], 0);  // NaN: no return
  EXPECT_EQ(mm[4], 0);
  EXPECT_EQ(mm[5], 0);  // beyond 65.535 m
  const DepthFrame back = toDepthFrame(m, "/camera/depth/image_rect_raw");
  EXPECT_EQ(back.stamp, frame.stamp);
  ASSERT_EQ(back.depth.type(), CV_16UC1);  // host order: kept as millimetres
  const cv::Mat metres = depthMetres(back);
  EXPECT_FLOAT_EQ(metres.at<float>(0, 0), 1.234f);
  EXPECT_FLOAT_EQ(metres.at<float>(0, 1), 1.235f);
  EXPECT_EQ(metres.at<float>(1, 0), 0.0f);
  // Written again, the 16-bit frame gives the same message as its float metres do.
  DepthFrame floats = back;
  floats.depth = metres;
  floats.metres_per_unit = 0.0f;
  const msg::Image again = toDepthImage(back, "camera_depth_optical_frame");
  EXPECT_EQ(again.data, m.data);
  EXPECT_EQ(toDepthImage(floats, "camera_depth_optical_frame").data, m.data);
  DepthFrame tenths = back;  // units of another scale: their metres, in millimetres
  tenths.metres_per_unit = 0.0001f;
  std::memcpy(mm, toDepthImage(tenths, "f").data.data(), sizeof mm);
  EXPECT_EQ(mm[0], 123);
}

TEST(RosImage, Depth32fc1WithPaddedRows) {
  msg::Image m = image("32FC1", 2, 2, 12);  // 8 bytes of pixels + 4 of padding per row
  const float row0[2] = {0.5f, 2.0f}, row1[2] = {4.25f, 0.0f};
  std::memcpy(m.data.data(), row0, 8);
  std::memcpy(m.data.data() + 12, row1, 8);
  const DepthFrame d = toDepthFrame(m, "/d");
  EXPECT_EQ(d.depth.at<float>(0, 1), 2.0f);
  EXPECT_EQ(d.depth.at<float>(1, 0), 4.25f);
  EXPECT_EQ(d.depth.at<float>(1, 1), 0.0f);
}

TEST(RosImage, DepthErrorsNameTheTopic) {
  msg::Image m = image("16UC1", 4, 2, 8);
  m.data.resize(15);
  std::string e = errorOf([&] { toDepthFrame(m, "/camera/depth/image_rect_raw"); });
  EXPECT_NE(e.find("/camera/depth/image_rect_raw"), std::string::npos) << e;
  EXPECT_NE(e.find("15 bytes"), std::string::npos) << e;
  m = image("mono8", 4, 2, 4);
  e = errorOf([&] { toDepthFrame(m, "/d"); });
  EXPECT_NE(e.find("mono8"), std::string::npos) << e;
}

TEST(RosImage, Rgb8AndBgr8GiveTheSameBgrImage) {
  // One row of two pixels, red then blue, padded to 8 bytes.
  msg::Image rgb = image("rgb8", 2, 1, 8);
  const std::uint8_t rgb_bytes[6] = {255, 0, 0, 0, 0, 200};
  std::memcpy(rgb.data.data(), rgb_bytes, 6);
  msg::Image bgr = image("bgr8", 2, 1, 8);
  const std::uint8_t bgr_bytes[6] = {0, 0, 255, 200, 0, 0};
  std::memcpy(bgr.data.data(), bgr_bytes, 6);
  for (const msg::Image* m : {&rgb, &bgr}) {
    const ColorImage c = toColorImage(*m, "/camera/color/image_raw");
    ASSERT_EQ(c.image.type(), CV_8UC3);
    EXPECT_EQ(c.image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255)) << m->encoding;  // red in BGR
    EXPECT_EQ(c.image.at<cv::Vec3b>(0, 1), cv::Vec3b(200, 0, 0)) << m->encoding;
    EXPECT_DOUBLE_EQ(c.stamp, 1700000000.066666667);
  }
}

TEST(RosImage, ColorPaddedRowsSkipThePadding) {
  msg::Image m = image("bgr8", 1, 3, 5);  // 3 bytes of pixel, 2 of padding
  for (int v = 0; v < 3; ++v) m.data[5 * v] = static_cast<std::uint8_t>(10 * (v + 1));
  const ColorImage c = toColorImage(m, "/c");
  EXPECT_EQ(c.image.at<cv::Vec3b>(2, 0), cv::Vec3b(30, 0xCD, 0xCD));
  EXPECT_EQ(c.image.at<cv::Vec3b>(1, 0)[0], 20);
}

TEST(RosImage, ColorRejectsOtherEncodingsAndShortData) {
  msg::Image m = image("bgra8", 2, 2, 8);
  std::string e = errorOf([&] { toColorImage(m, "/camera/color/image_raw"); });
  EXPECT_NE(e.find("/camera/color/image_raw"), std::string::npos) << e;
  EXPECT_NE(e.find("'bgra8'"), std::string::npos) << e;
  m = image("rgb8", 2, 2, 5);  // step shorter than 2 × 3 bytes
  e = errorOf([&] { toColorImage(m, "/c"); });
  EXPECT_NE(e.find("step 5"), std::string::npos) << e;
  m = image("rgb8", 2, 2, 6);
  m.data.resize(11);
  e = errorOf([&] { toColorImage(m, "/c"); });
  EXPECT_NE(e.find("11 bytes"), std::string::npos) << e;
}

TEST(RosImage, ColorRoundTripAndWrongTypesToWrite) {
  ColorImage c;
  c.stamp = 1700000000.5;
  c.image = cv::Mat(2, 2, CV_8UC3, cv::Scalar(1, 2, 3));
  const ColorImage back = toColorImage(toColorMessage(c, "color"), "/c");
  EXPECT_EQ(cv::norm(back.image, c.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(back.stamp, c.stamp);
  DepthFrame d;
  d.stamp = 1.0;
  d.depth = cv::Mat(2, 2, CV_16UC1);
  EXPECT_THROW(toDepthImage(d, "d"), ConversionError);  // units of no scale
  d.depth = cv::Mat(2, 2, CV_8UC1);
  d.metres_per_unit = 0.001f;
  EXPECT_THROW(toDepthImage(d, "d"), ConversionError);
  c.image = cv::Mat(2, 2, CV_8UC1);
  EXPECT_THROW(toColorMessage(c, "c"), ConversionError);
}

namespace {

std::vector<std::uint8_t> serialize(const msg::Image& m) {
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(out, m);
  return bytes;
}

}  // namespace

// The bag reader decodes images in place from the serialized bytes: the same fields as
// ROS deserialization, the pixels pointed to, never a read past the end.
TEST(RosImage, ReadInPlaceMatchesTheMessage) {
  msg::Image m = image("16UC1", 3, 2, 8);
  m.header.frame_id = "camera_depth_optical_frame";
  m.is_bigendian = 1;
  const std::vector<std::uint8_t> bytes = serialize(m);
  const ImageView view = detail::readImage(bytes.data(), bytes.size(), "/depth");
  const ImageView want = viewOf(m);
  EXPECT_EQ(view.stamp, want.stamp);
  EXPECT_EQ(view.encoding, "16UC1");
  EXPECT_EQ(view.width, 3u);
  EXPECT_EQ(view.height, 2u);
  EXPECT_EQ(view.step, 8u);
  EXPECT_TRUE(view.big_endian);
  ASSERT_EQ(view.size, m.data.size());
  EXPECT_EQ(view.data, bytes.data() + bytes.size() - m.data.size());  // not a copy
  EXPECT_EQ(std::memcmp(view.data, m.data.data(), view.size), 0);
}

TEST(RosImage, ReadInPlaceRejectsEveryTruncation) {
  const std::vector<std::uint8_t> bytes = serialize(image("16UC1", 3, 2, 6));
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::string error = errorOf([&] { detail::readImage(bytes.data(), n, "/depth"); });
    EXPECT_NE(error.find("Image on /depth: message of " + std::to_string(n) + " bytes ends inside"),
              std::string::npos)
        << n << ": " << error;
  }
}
