// PointCloud2 per-point times: the drivers' fields recognised by name and type (Ouster t,
// Velodyne time, Hesai and livox_ros_driver2 timestamp, Livox offset_time, Luminar
// time_sec + time_nsec), a named field, the stamp at the sweep's start or end, another
// clock, and the errors; then a real Luminar bag.
#include <gtest/gtest.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "lvdot_ros/pointcloud.hpp"

using namespace lvdot;
using namespace lvdot::ros1;
using PF = msg::PointField;

namespace {

constexpr double kStamp = 1700000000.5;

struct FieldSpec {
  const char* name;
  std::uint32_t offset;
  std::uint8_t type;
};

// `n` points of x y z float32 at 0, 4, 8 and `extra` fields after them; `fill(i, point)`
// writes point i's extra fields.
msg::PointCloud2 cloud(std::uint32_t n, std::uint32_t step, const std::vector<FieldSpec>& extra,
                       const std::function<void(std::uint32_t, std::uint8_t*)>& fill) {
  msg::PointCloud2 c;
  c.header.stamp = toRosTime(kStamp);
  std::vector<FieldSpec> all{{"x", 0, PF::FLOAT32}, {"y", 4, PF::FLOAT32}, {"z", 8, PF::FLOAT32}};
  all.insert(all.end(), extra.begin(), extra.end());
  for (const FieldSpec& s : all) {
    PF f;
    f.name = s.name;
    f.offset = s.offset;
    f.datatype = s.type;
    f.count = 1;
    c.fields.push_back(f);
  }
  c.height = 1;
  c.width = n;
  c.point_step = step;
  c.row_step = n * step;
  c.data.assign(c.row_step, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    const float xyz[3] = {1.0f + i, 0.0f, 0.0f};
    std::memcpy(c.data.data() + i * step, xyz, sizeof xyz);
    fill(i, c.data.data() + i * step);
  }
  return c;
}

template <typename T>
std::function<void(std::uint32_t, std::uint8_t*)> writes(std::uint32_t offset,
                                                         std::function<T(std::uint32_t)> value) {
  return [=](std::uint32_t i, std::uint8_t* p) {
    const T v = value(i);
    std::memcpy(p + offset, &v, sizeof v);
  };
}

std::string errorOf(const msg::PointCloud2& c, const PointTimeOptions& o = {}) {
  try {
    toLidarScan(c, "/points", o);
  } catch (const ConversionError& e) {
    return e.what();
  }
  return "";
}

void expectTimes(const LidarScan& scan, const std::vector<double>& want) {
  ASSERT_EQ(scan.times.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(scan.times[i], want[i], 1e-6) << i;
}

// Ouster: t, UINT32 ns after the stamp.
msg::PointCloud2 ouster() {
  return cloud(3, 16, {{"t", 12, PF::UINT32}},
               writes<std::uint32_t>(12, [](std::uint32_t i) { return i * 50000000u; }));
}

}  // namespace

TEST(RosPointTimes, OusterRelativeNanosecondsFromTheStart) {
  expectTimes(toLidarScan(ouster(), "/points"), {kStamp, kStamp + 0.05, kStamp + 0.1});
}

TEST(RosPointTimes, StampAtTheEndPutsTheLastPointAtTheStamp) {
  expectTimes(toLidarScan(ouster(), "/points", {"", true}), {kStamp - 0.1, kStamp - 0.05, kStamp});
}

TEST(RosPointTimes, VelodyneRelativeSeconds) {
  const auto c = cloud(2, 16, {{"time", 12, PF::FLOAT32}},
                       writes<float>(12, [](std::uint32_t i) { return -0.08f + 0.08f * i; }));
  expectTimes(toLidarScan(c, "/points"), {kStamp - 0.08, kStamp});
}

TEST(RosPointTimes, LivoxOffsetTime) {
  const auto c = cloud(2, 16, {{"offset_time", 12, PF::UINT32}},
                       writes<std::uint32_t>(12, [](std::uint32_t i) { return i * 1000u; }));
  expectTimes(toLidarScan(c, "/points"), {kStamp, kStamp + 1e-6});
}

TEST(RosPointTimes, HesaiAbsoluteSeconds) {
  const auto c = cloud(2, 24, {{"timestamp", 16, PF::FLOAT64}},
                       writes<double>(16, [](std::uint32_t i) { return kStamp + 0.01 * i; }));
  expectTimes(toLidarScan(c, "/points"), {kStamp, kStamp + 0.01});
  // Absolute times ignore where the stamp sits in the sweep.
  expectTimes(toLidarScan(c, "/points", {"", true}), {kStamp, kStamp + 0.01});
}

TEST(RosPointTimes, LivoxDriverTwoAbsoluteNanosecondsAtOddOffset) {
  // livox_ros_driver2: x y z intensity, tag, line (uint8 at 16, 17), timestamp at 18.
  const auto c = cloud(2, 26, {{"timestamp", 18, PF::FLOAT64}},
                       writes<double>(18, [](auto i) { return (kStamp + 0.02 * i) * 1e9; }));
  expectTimes(toLidarScan(c, "/points"), {kStamp, kStamp + 0.02});
}

TEST(RosPointTimes, Float64RelativeSeconds) {
  const auto c = cloud(2, 24, {{"timestamp", 16, PF::FLOAT64}},
                       writes<double>(16, [](std::uint32_t i) { return 0.03 * i; }));
  expectTimes(toLidarScan(c, "/points"), {kStamp, kStamp + 0.03});
}

TEST(RosPointTimes, Float64OfNoKnownMeaningIsRejected) {
  // Relative nanoseconds in a FLOAT64: neither near the stamp nor within a sweep.
  const auto c = cloud(2, 24, {{"timestamp", 16, PF::FLOAT64}},
                       writes<double>(16, [](std::uint32_t i) { return 5e7 * i; }));
  const std::string e = errorOf(c);
  EXPECT_NE(e.find("/points"), std::string::npos) << e;
  EXPECT_NE(e.find("'timestamp'"), std::string::npos) << e;
}

TEST(RosPointTimes, LuminarSecondsAndNanoseconds) {
  const auto c = cloud(2, 24, {{"time_sec", 16, PF::UINT32}, {"time_nsec", 20, PF::UINT32}},
                       [](std::uint32_t i, std::uint8_t* p) {
                         const std::uint32_t sec = 1700000000, nsec = 450000000 + i * 100000000;
                         std::memcpy(p + 16, &sec, 4);
                         std::memcpy(p + 20, &nsec, 4);
                       });
  expectTimes(toLidarScan(c, "/points"), {kStamp - 0.05, kStamp + 0.05});
  const auto lone = cloud(1, 24, {{"time_sec", 16, PF::UINT32}}, [](auto, auto) {});
  EXPECT_NE(errorOf(lone).find("without 'time_nsec'"), std::string::npos) << errorOf(lone);
}

TEST(RosPointTimes, AbsoluteTimesOnAnotherClockKeepTheirOffsets) {
  // A sensor clock 1000 s since power-up, not synchronised with the recorder.
  const auto c = cloud(2, 24, {{"time_sec", 16, PF::UINT32}, {"time_nsec", 20, PF::UINT32}},
                       [](std::uint32_t i, std::uint8_t* p) {
                         const std::uint32_t sec = 1000, nsec = i * 40000000;
                         std::memcpy(p + 16, &sec, 4);
                         std::memcpy(p + 20, &nsec, 4);
                       });
  expectTimes(toLidarScan(c, "/points"), {kStamp, kStamp + 0.04});
  expectTimes(toLidarScan(c, "/points", {"", true}), {kStamp - 0.04, kStamp});
  // Nanoseconds beyond 1e12 (an hour since power-up) cannot be seconds: another clock too.
  const auto ns = cloud(2, 24, {{"timestamp", 16, PF::FLOAT64}},
                        writes<double>(16, [](std::uint32_t i) { return 3.6e12 + 4e7 * i; }));
  expectTimes(toLidarScan(ns, "/points"), {kStamp, kStamp + 0.04});
}

TEST(RosPointTimes, ATimeFieldOfAnUnexpectedTypeIsRejectedByName) {
  const auto t_float = cloud(1, 16, {{"t", 12, PF::FLOAT32}}, [](auto, auto) {});
  std::string e = errorOf(t_float);
  EXPECT_NE(e.find("PointCloud2 on /points"), std::string::npos) << e;
  EXPECT_NE(e.find("time field 't' has type FLOAT32"), std::string::npos) << e;
  const auto time_u8 = cloud(1, 16, {{"time", 12, PF::UINT8}}, [](auto, auto) {});
  EXPECT_NE(errorOf(time_u8).find("'time' has type UINT8"), std::string::npos) << errorOf(time_u8);
}

TEST(RosPointTimes, ANamedFieldReadsByItsType) {
  const auto c = cloud(2, 16, {{"stamp_offset", 12, PF::FLOAT32}, {"t", 12, PF::FLOAT32}},
                       writes<float>(12, [](std::uint32_t i) { return 0.025f * i; }));
  // The named field wins over a recognised name (here one of the wrong type).
  expectTimes(toLidarScan(c, "/points", {"stamp_offset", false}), {kStamp, kStamp + 0.025});
  EXPECT_NE(errorOf(c, {"missing", false}).find("no time field 'missing'"), std::string::npos);
  const auto u16 = cloud(1, 16, {{"ring", 12, PF::UINT16}}, [](auto, auto) {});
  EXPECT_NE(errorOf(u16, {"ring", false}).find("'ring' has type UINT16"), std::string::npos);
}

TEST(RosPointTimes, WithoutATimeFieldOrWhenOffTimesStayEmpty) {
  const auto plain = cloud(2, 16, {{"intensity", 12, PF::FLOAT32}}, [](auto, auto) {});
  EXPECT_TRUE(toLidarScan(plain, "/points").times.empty());
  PointTimeOptions off;
  off.enabled = false;
  const LidarScan scan = toLidarScan(ouster(), "/points", off);
  EXPECT_EQ(scan.points.size(), 3u);
  EXPECT_TRUE(scan.times.empty());
}

TEST(RosPointTimes, TimesSpanningMoreThanASweepAreRejected) {
  const auto c = cloud(2, 16, {{"t", 12, PF::UINT32}},
                       writes<std::uint32_t>(12, [](std::uint32_t i) { return i * 1500000000u; }));
  EXPECT_NE(errorOf(c).find("more than one sweep"), std::string::npos) << errorOf(c);
}

TEST(RosPointTimes, ATimeFieldPastThePointIsRejected) {
  const auto c = cloud(1, 16, {{"t", 14, PF::UINT32}}, [](auto, auto) {});
  EXPECT_NE(errorOf(c).find("ends past point_step"), std::string::npos) << errorOf(c);
}

TEST(RosPointTimes, OrganisedCloudTimesFollowThePoints) {
  msg::PointCloud2 c = ouster();
  // Two rows of 3 points with 8 bytes of row padding; row 1 repeats row 0 a sweep later.
  c.height = 2;
  c.row_step = 3 * 16 + 8;
  std::vector<std::uint8_t> data(2 * c.row_step, 0);
  std::copy(c.data.begin(), c.data.end(), data.begin());
  std::copy(c.data.begin(), c.data.end(), data.begin() + c.row_step);
  const std::uint32_t late = 60000000;
  std::memcpy(data.data() + c.row_step + 12, &late, 4);
  c.data.assign(data.begin(), data.end());
  expectTimes(toLidarScan(c, "/points"),
              {kStamp, kStamp + 0.05, kStamp + 0.1, kStamp + 0.06, kStamp + 0.05, kStamp + 0.1});
}

// The real recording: embarktrucks/embag test/test.bag (MIT, tests/data/real/LICENSE.embag),
// five Luminar scans of a highway with time_sec + time_nsec per point, lz4 chunks.
TEST(RosPointTimes, RealLuminarScansHaveOneSweepOfTimesAtTheStamp) {
  const std::string path =
      (std::filesystem::path(__FILE__).parent_path() / "../../tests/data/real/luminar_lz4.bag")
          .string();
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery("/luminar_pointcloud"));
  int scans = 0;
  for (const rosbag::MessageInstance& m : view) {
    const auto cloud = m.instantiate<msg::PointCloud2>();
    ASSERT_TRUE(cloud);
    const LidarScan scan = toLidarScan(*cloud, "/luminar_pointcloud");
    ++scans;
    ASSERT_EQ(scan.times.size(), scan.points.size());
    ASSERT_GT(scan.points.size(), 30000u);
    const auto [lo, hi] = std::minmax_element(scan.times.begin(), scan.times.end());
    // One sweep (10 Hz) around the stamp.
    EXPECT_LT(*hi - *lo, 0.15) << "scan " << scans;
    EXPECT_GT(*hi - *lo, 0.05) << "scan " << scans;
    EXPECT_LT(std::abs(*lo - scan.stamp), 0.2) << "scan " << scans;
    // This driver stamps the sweep's end: the last point at the stamp (−0.088 … 0 s).
    EXPECT_NEAR(*hi, scan.stamp, 1e-3) << "scan " << scans;
    std::size_t forward = 0;
    for (std::size_t i = 1; i < scan.times.size(); ++i)
      forward += scan.times[i] >= scan.times[i - 1];
    EXPECT_GT(static_cast<double>(forward) / static_cast<double>(scan.times.size()), 0.9)
        << "scan " << scans << ": times mostly in capture order";
  }
  EXPECT_EQ(scans, 5);
}
