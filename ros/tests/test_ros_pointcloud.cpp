// PointCloud2 ↔ LidarScan: the field table decides the layout (offsets, FLOAT32/FLOAT64,
// padding, organised clouds), NaNs pass through, malformed clouds are rejected by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "lvdot_ros/pointcloud.hpp"
#include "point_field.hpp"

using namespace lvdot;
using namespace lvdot::ros1;

namespace {

using lvdot::ros1::test_util::field;

template <typename T>
void put(msg::PointCloud2& c, std::size_t at, T value) {
  std::memcpy(c.data.data() + at, &value, sizeof value);
}

// `width` × `height` points of `step` bytes, rows `row_step` apart, filled with 0xEE.
msg::PointCloud2 blank(std::uint32_t width, std::uint32_t height, std::uint32_t step,
                       std::uint32_t row_step) {
  msg::PointCloud2 c;
  c.header.stamp = ros::Time(1700000000, 250000000);
  c.width = width;
  c.height = height;
  c.point_step = step;
  c.row_step = row_step;
  c.data.assign(std::size_t{row_step} * height, 0xEE);
  return c;
}

std::string errorOf(const msg::PointCloud2& c) {
  try {
    toLidarScan(c, "/livox/lidar");
  } catch (const ConversionError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RosPointCloud, RoundTripKeepsPointsStampAndNaN) {
  LidarScan scan;
  scan.stamp = 1700000001.1;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  scan.points = {{1.5f, -2.25f, 0.125f}, {nan, 0.0f, 1.0f}, {-0.0f, 3e5f, -7.75f}};
  const msg::PointCloud2 cloud = toPointCloud2(scan, "livox_frame");
  EXPECT_EQ(cloud.point_step, 16u);
  EXPECT_EQ(cloud.row_step, 48u);
  EXPECT_EQ(cloud.fields.size(), 4u);
  EXPECT_EQ(cloud.fields[3].name, "intensity");
  EXPECT_FALSE(cloud.is_dense);  // one NaN point
  EXPECT_EQ(cloud.header.frame_id, "livox_frame");
  const LidarScan back = toLidarScan(cloud, "/livox/lidar");
  EXPECT_EQ(back.stamp, scan.stamp);
  ASSERT_EQ(back.points.size(), 3u);
  EXPECT_EQ(back.points[0], scan.points[0]);
  EXPECT_TRUE(std::isnan(back.points[1].x()));
  EXPECT_EQ(back.points[1].z(), 1.0f);
  EXPECT_EQ(back.points[2], scan.points[2]);
}

TEST(RosPointCloud, DenseCloudAndEmptyCloud) {
  LidarScan scan;
  scan.stamp = 5.0;
  scan.points = {{1, 2, 3}};
  EXPECT_TRUE(toPointCloud2(scan, "l").is_dense);
  scan.points.clear();
  const msg::PointCloud2 empty = toPointCloud2(scan, "l");
  EXPECT_EQ(empty.width, 0u);
  EXPECT_TRUE(toLidarScan(empty, "/l").points.empty());
}

TEST(RosPointCloud, PaddedPointsAndReorderedFields) {
  // z, x, y at offsets 0, 8, 20 (y after a 4-byte gap), 32-byte points, rows padded by 8.
  msg::PointCloud2 c = blank(2, 1, 32, 72);
  c.fields = {field("intensity", 4, msg::PointField::FLOAT32),
              field("z", 0, msg::PointField::FLOAT32), field("x", 8, msg::PointField::FLOAT32),
              field("y", 20, msg::PointField::FLOAT32)};
  put(c, 0, 3.0f), put(c, 8, 1.0f), put(c, 20, 2.0f);
  put(c, 32, -6.0f), put(c, 40, -4.0f), put(c, 52, -5.0f);
  const LidarScan s = toLidarScan(c, "/l");
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[0], Point(1, 2, 3));
  EXPECT_EQ(s.points[1], Point(-4, -5, -6));
  EXPECT_DOUBLE_EQ(s.stamp, 1700000000.25);
}

TEST(RosPointCloud, Float64FieldsAtOddOffsets) {
  msg::PointCloud2 c = blank(1, 1, 27, 27);
  c.fields = {field("x", 1, msg::PointField::FLOAT64), field("y", 9, msg::PointField::FLOAT64),
              field("z", 17, msg::PointField::FLOAT64)};
  put(c, 1, 0.1), put(c, 9, -1e300), put(c, 17, 12.5);
  const LidarScan s = toLidarScan(c, "/l");
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_EQ(s.points[0].x(), 0.1f);
  EXPECT_EQ(s.points[0].y(), -std::numeric_limits<float>::infinity());  // beyond float range
  EXPECT_EQ(s.points[0].z(), 12.5f);
}

TEST(RosPointCloud, OrganisedCloudWithRowPadding) {
  // 2 × 3 points of 12 bytes, each row padded to 40 bytes; point (r, c) = (r, c, r·10 + c).
  msg::PointCloud2 c = blank(2, 3, 12, 40);
  c.fields = {field("x", 0, 7), field("y", 4, 7), field("z", 8, 7)};
  c.is_dense = false;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 2; ++k) {
      const std::size_t at = 40 * r + 12 * k;
      put(c, at, float(r)), put(c, at + 4, float(k)), put(c, at + 8, float(r * 10 + k));
    }
  put(c, 40 + 12, std::numeric_limits<float>::quiet_NaN());  // point (1, 1): x = NaN
  const LidarScan s = toLidarScan(c, "/l");
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(s.points[0], Point(0, 0, 0));
  EXPECT_EQ(s.points[2], Point(1, 0, 10));
  EXPECT_TRUE(std::isnan(s.points[3].x()));
  EXPECT_EQ(s.points[3].z(), 11.0f);
  EXPECT_EQ(s.points[5], Point(2, 1, 21));
}

TEST(RosPointCloud, RejectsBigEndianNamingTheTopic) {
  msg::PointCloud2 c = blank(1, 1, 12, 12);
  c.fields = {field("x", 0, 7), field("y", 4, 7), field("z", 8, 7)};
  c.is_bigendian = true;
  const std::string e = errorOf(c);
  EXPECT_NE(e.find("/livox/lidar"), std::string::npos) << e;
  EXPECT_NE(e.find("big-endian"), std::string::npos) << e;
}

TEST(RosPointCloud, RejectsMissingOrNonFloatFields) {
  msg::PointCloud2 c = blank(1, 1, 12, 12);
  c.fields = {field("x", 0, 7), field("y", 4, 7)};
  std::string e = errorOf(c);
  EXPECT_NE(e.find("no field 'z'"), std::string::npos) << e;
  EXPECT_NE(e.find("fields: x, y"), std::string::npos) << e;
  c.fields.push_back(field("z", 8, msg::PointField::UINT16));
  e = errorOf(c);
  EXPECT_NE(e.find("'z' has datatype 4"), std::string::npos) << e;
  c.fields.back() = field("z", 10, 7);  // 10 + 4 > point_step 12
  e = errorOf(c);
  EXPECT_NE(e.find("past point_step"), std::string::npos) << e;
}

TEST(RosPointCloud, RejectsShortDataAndShortRows) {
  msg::PointCloud2 c = blank(4, 2, 12, 48);
  c.fields = {field("x", 0, 7), field("y", 4, 7), field("z", 8, 7)};
  c.data.resize(48 + 47);  // the last point lacks a byte
  std::string e = errorOf(c);
  EXPECT_NE(e.find("95 bytes of data"), std::string::npos) << e;
  EXPECT_NE(e.find("need 96"), std::string::npos) << e;
  c.data.resize(96);
  EXPECT_EQ(errorOf(c), "");
  c.row_step = 40;  // < 4 points × 12 bytes
  e = errorOf(c);
  EXPECT_NE(e.find("row_step 40"), std::string::npos) << e;
}

TEST(RosPointCloud, CorruptVectorLengthIsRejectedBeforeAllocating) {
  LidarScan scan;
  scan.stamp = 1.0;
  scan.points = {{1, 2, 3}};
  msg::PointCloud2 cloud = toPointCloud2(scan, "");
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(cloud));
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(out, cloud);
  // Header (seq 4, stamp 8, empty frame_id 4), height 4, width 4, then the field count:
  // claim 2^31 fields, about 100 GB of PointField that ROS alone would try to allocate.
  const std::uint32_t huge = 0x7fffffff;
  std::memcpy(bytes.data() + 24, &huge, 4);
  msg::PointCloud2 back;
  ros::serialization::IStream in(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  EXPECT_THROW(ros::serialization::deserialize(in, back),
               ros::serialization::StreamOverrunException);
  // The intact bytes still decode.
  const std::uint32_t four = 4;
  std::memcpy(bytes.data() + 24, &four, 4);
  ros::serialization::IStream again(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::deserialize(again, back);
  EXPECT_EQ(toLidarScan(back, "/l").points[0], Point(1, 2, 3));
}
