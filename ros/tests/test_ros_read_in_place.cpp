// The bag reader's cheaper paths give what the plain ones give: a PointCloud2 read in place
// from its serialized bytes is the deserialized message's scan, field by field; a message
// cut short is a ConversionError naming the topic; reused depth and chunk buffers are
// handed out again only once nobody holds them.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "lvdot_ros/pointcloud.hpp"
#include "point_field.hpp"
#include "pointcloud_times.hpp"
#include "reused_buffers.hpp"

namespace lvdot::ros1 {
namespace {

using test_util::field;

// Points of `step` bytes with x, y, z at the given offsets (FLOAT64 when `doubles`), a
// Velodyne-style `time` field, rows padded by 4 bytes.
msg::PointCloud2 cloudOf(std::uint32_t step, std::uint32_t x, std::uint32_t y, std::uint32_t z,
                         std::uint32_t time, bool doubles) {
  msg::PointCloud2 c;
  c.header.stamp = ros::Time(1700000000, 250000000);
  c.header.frame_id = "lidar";
  c.width = 50;
  c.height = 3;
  c.point_step = step;
  c.row_step = step * c.width + 4;
  const std::uint8_t type = doubles ? msg::PointField::FLOAT64 : msg::PointField::FLOAT32;
  c.fields = {field("x", x, type), field("y", y, type), field("z", z, type),
              field("time", time, msg::PointField::FLOAT32)};
  c.data.assign(std::size_t{c.row_step} * c.height, 0);
  for (std::uint32_t r = 0; r < c.height; ++r)
    for (std::uint32_t i = 0; i < c.width; ++i) {
      std::uint8_t* p = c.data.data() + std::size_t{r} * c.row_step + std::size_t{i} * step;
      const double v[3] = {0.5 * i + r, -0.25 * i, 0.125 * r - 1.0};
      const std::uint32_t at[3] = {x, y, z};
      for (int k = 0; k < 3; ++k) {
        const auto f = static_cast<float>(v[k]);
        doubles ? std::memcpy(p + at[k], &v[k], 8) : std::memcpy(p + at[k], &f, 4);
      }
      const float t = 1e-4f * static_cast<float>(i);
      std::memcpy(p + time, &t, 4);
    }
  return c;
}

std::vector<std::uint8_t> serialized(const msg::PointCloud2& cloud) {
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(cloud));
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(out, cloud);
  return bytes;
}

TEST(RosReadInPlace, CloudReadInPlaceIsTheDeserializedOnes) {
  // Packed float32 x, y, z (the tight loop), shifted by a leading field, and float64.
  for (const msg::PointCloud2& cloud :
       {cloudOf(16, 0, 4, 8, 12, false), cloudOf(20, 4, 8, 12, 0, false),
        cloudOf(32, 0, 8, 16, 24, true), cloudOf(16, 8, 4, 0, 12, false)}) {
    const std::vector<std::uint8_t> bytes = serialized(cloud);
    const LidarScan in_place =
        detail::toLidarScan(detail::readCloud(bytes.data(), bytes.size(), "/lidar"), "/lidar", {});
    const LidarScan plain = toLidarScan(cloud, "/lidar");
    EXPECT_EQ(in_place.stamp, plain.stamp);
    ASSERT_EQ(in_place.points.size(), std::size_t{150});
    ASSERT_EQ(in_place.points.size(), plain.points.size());
    for (std::size_t i = 0; i < plain.points.size(); ++i)
      ASSERT_EQ(in_place.points[i], plain.points[i]) << i;
    EXPECT_EQ(in_place.times, plain.times);
    EXPECT_FALSE(in_place.times.empty());
  }
}

TEST(RosReadInPlace, ShortCloudNamesTheTopic) {
  const std::vector<std::uint8_t> bytes = serialized(cloudOf(16, 0, 4, 8, 12, false));
  for (const std::size_t size : {std::size_t{0}, std::size_t{30}, bytes.size() - 1}) {
    try {
      detail::readCloud(bytes.data(), size, "/lidar");
      ADD_FAILURE() << size << " bytes read";
    } catch (const ConversionError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("PointCloud2 on /lidar: message of " + std::to_string(size) +
                          " bytes ends inside"),
                std::string::npos)
          << what;
    }
  }
  // A field count larger than the bytes could hold is refused before allocating.
  std::vector<std::uint8_t> huge = bytes;
  const std::size_t count_at = 4 + 8 + 4 + 5 + 8;  // seq, stamp, "lidar", height, width
  const std::uint32_t n = 0xffffffffu;
  std::memcpy(huge.data() + count_at, &n, 4);
  EXPECT_THROW(detail::readCloud(huge.data(), huge.size(), "/lidar"), ConversionError);
}

TEST(RosReadInPlace, DepthBufferIsReusedOnlyOnceReleased) {
  detail::DepthBuffers buffers;
  cv::Mat a = buffers.take(4, 6, 48, CV_32FC1);
  ASSERT_EQ(a.rows, 4);
  ASSERT_EQ(a.cols, 6);
  ASSERT_EQ(a.type(), CV_32FC1);
  cv::Mat b = buffers.take(4, 6, 48, CV_32FC1);
  EXPECT_NE(a.data, b.data);  // `a` is held
  const std::uint8_t* was = a.data;
  a.release();
  EXPECT_EQ(buffers.take(4, 6, 48, CV_32FC1).data, was);  // free again
  EXPECT_NE(buffers.take(3, 6, 36, CV_32FC1).data, was);  // another size: a new one
  EXPECT_TRUE(buffers.take(4, 6, 47, CV_32FC1).empty());  // more pixels than the data has
  EXPECT_TRUE(buffers.take(0, 6, 48, CV_32FC1).empty());
  EXPECT_TRUE(buffers.take(0xffffffffu, 0xffffffffu, 100, CV_32FC1).empty());
  cv::Mat shared = b;  // a second holder of `b`
  b.release();
  EXPECT_NE(buffers.take(4, 6, 48, CV_32FC1).data, shared.data);
}

TEST(RosReadInPlace, DepthBuffersKeepEachTypeApart) {
  detail::DepthBuffers buffers;
  cv::Mat units = buffers.take(4, 6, 48, CV_16UC1);
  ASSERT_EQ(units.type(), CV_16UC1);
  const std::uint8_t* was = units.data;
  units.release();
  const cv::Mat metres = buffers.take(4, 6, 48, CV_32FC1);  // another type: a new one
  EXPECT_EQ(metres.type(), CV_32FC1);
  EXPECT_NE(metres.data, was);
  EXPECT_EQ(buffers.take(4, 6, 48, CV_16UC1).data, was);
}

TEST(RosReadInPlace, ChunkBufferIsReusedOnlyOnceReleased) {
  detail::ChunkBuffers buffers;
  auto a = buffers.take(1000);
  std::weak_ptr<std::uint8_t[]> watch = a;
  auto b = buffers.take(1000);
  EXPECT_NE(a.get(), b.get());
  const std::uint8_t* was = a.get();
  a.reset();
  EXPECT_TRUE(watch.expired());             // a handed-out buffer's own count, not the pool's
  EXPECT_EQ(buffers.take(800).get(), was);  // large enough
  EXPECT_NE(buffers.take(2000).get(), was);
  {
    auto held = buffers.take(1000);
    EXPECT_NE(held.get(), b.get());
  }
}

}  // namespace
}  // namespace lvdot::ros1
