#include "lvdot_ros/pointcloud.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "pointcloud_times.hpp"

namespace lvdot::ros1 {

namespace {

struct Field {
  std::uint32_t offset = 0;
  bool is_double = false;
};

[[noreturn]] void fail(const std::string& topic, const std::string& what) {
  throw ConversionError("PointCloud2 on " + topic + ": " + what);
}

Field findField(const msg::PointCloud2& cloud, const std::string& name, const std::string& topic) {
  for (const msg::PointField& f : cloud.fields) {
    if (f.name != name.c_str()) continue;
    if (f.datatype != msg::PointField::FLOAT32 && f.datatype != msg::PointField::FLOAT64)
      fail(topic, "field '" + name + "' has datatype " + std::to_string(f.datatype) +
                      " (expected FLOAT32 = 7 or FLOAT64 = 8)");
    const Field field{f.offset, f.datatype == msg::PointField::FLOAT64};
    const std::uint64_t end = std::uint64_t{f.offset} + (field.is_double ? 8 : 4);
    if (end > cloud.point_step)
      fail(topic, "field '" + name + "' at offset " + std::to_string(f.offset) +
                      " ends past point_step " + std::to_string(cloud.point_step));
    return field;
  }
  std::string names;
  for (const msg::PointField& f : cloud.fields)
    names += (names.empty() ? "" : ", ") + toStd(f.name);
  fail(topic, "no field '" + name + "' (fields: " + (names.empty() ? "none" : names) + ")");
}

// A double beyond float range becomes ±inf rather than an undefined conversion.
float narrow(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (v > kMax) return std::numeric_limits<float>::infinity();
  if (v < -kMax) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(v);  // NaN stays NaN
}

// memcpy: a field at an odd offset need not be aligned.
float load(const std::uint8_t* p, const Field& f) {
  if (f.is_double) {
    double v;
    std::memcpy(&v, p + f.offset, sizeof v);
    return narrow(v);
  }
  float v;
  std::memcpy(&v, p + f.offset, sizeof v);
  return v;
}

void checkLayout(const msg::PointCloud2& cloud, const std::string& topic) {
  const std::uint64_t row = std::uint64_t{cloud.width} * cloud.point_step;
  if (cloud.row_step < row)
    fail(topic, "row_step " + std::to_string(cloud.row_step) + " is shorter than " +
                    std::to_string(cloud.width) + " points of " + std::to_string(cloud.point_step) +
                    " bytes");
  const std::uint64_t need = std::uint64_t{cloud.height - 1} * cloud.row_step + row;
  if (cloud.data.size() < need)
    fail(topic, std::to_string(cloud.data.size()) + " bytes of data, " +
                    std::to_string(cloud.width) + "x" + std::to_string(cloud.height) +
                    " points need " + std::to_string(need));
}

}  // namespace

LidarScan toLidarScan(const msg::PointCloud2& cloud, const std::string& topic,
                      const PointTimeOptions& times) {
  if (cloud.is_bigendian) fail(topic, "big-endian clouds are not supported");
  const Field x = findField(cloud, "x", topic);
  const Field y = findField(cloud, "y", topic);
  const Field z = findField(cloud, "z", topic);
  LidarScan scan;
  scan.stamp = toSeconds(cloud.header.stamp);
  if (cloud.width == 0 || cloud.height == 0) return scan;
  checkLayout(cloud, topic);
  scan.points.reserve(std::size_t{cloud.width} * cloud.height);
  for (std::uint32_t r = 0; r < cloud.height; ++r) {
    const std::uint8_t* row = cloud.data.data() + std::size_t{r} * cloud.row_step;
    for (std::uint32_t c = 0; c < cloud.width; ++c) {
      const std::uint8_t* p = row + std::size_t{c} * cloud.point_step;
      scan.points.emplace_back(load(p, x), load(p, y), load(p, z));
    }
  }
  scan.times = detail::pointTimes(cloud, topic, times);
  return scan;
}

msg::PointCloud2 toPointCloud2(const LidarScan& scan, const std::string& frame_id) {
  msg::PointCloud2 cloud;
  cloud.header.stamp = toRosTime(scan.stamp, "LiDAR scan stamp");
  cloud.header.frame_id = toRos(frame_id);
  const char* names[] = {"x", "y", "z", "intensity"};
  for (std::uint32_t i = 0; i < 4; ++i) {
    msg::PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = msg::PointField::FLOAT32;
    f.count = 1;
    cloud.fields.push_back(f);
  }
  cloud.height = 1;
  cloud.width = static_cast<std::uint32_t>(scan.points.size());
  cloud.point_step = 16;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_bigendian = false;
  cloud.is_dense = true;
  cloud.data.assign(std::size_t{cloud.row_step}, 0);
  std::uint8_t* out = cloud.data.data();
  for (const Point& p : scan.points) {
    if (!p.allFinite()) cloud.is_dense = false;
    std::memcpy(out, p.data(), 3 * sizeof(float));
    out += cloud.point_step;
  }
  return cloud;
}

}  // namespace lvdot::ros1
