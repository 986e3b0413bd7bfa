#include "lvdot_ros/pointcloud.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "pointcloud_times.hpp"
#include "wire_cursor.hpp"

namespace lvdot::ros1 {

namespace {

struct Field {
  std::uint32_t offset = 0;
  bool is_double = false;
};

[[noreturn]] void fail(const std::string& topic, const std::string& what) {
  throw ConversionError("PointCloud2 on " + topic + ": " + what);
}

Field findField(const detail::CloudView& cloud, const std::string& name, const std::string& topic) {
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

void checkLayout(const detail::CloudView& cloud, const std::string& topic) {
  const std::uint64_t row = std::uint64_t{cloud.width} * cloud.point_step;
  if (cloud.row_step < row)
    fail(topic, "row_step " + std::to_string(cloud.row_step) + " is shorter than " +
                    std::to_string(cloud.width) + " points of " + std::to_string(cloud.point_step) +
                    " bytes");
  const std::uint64_t need = std::uint64_t{cloud.height - 1} * cloud.row_step + row;
  if (cloud.size < need)
    fail(topic, std::to_string(cloud.size) + " bytes of data, " + std::to_string(cloud.width) +
                    "x" + std::to_string(cloud.height) + " points need " + std::to_string(need));
}

// The common layout, float32 x, y, z side by side in host order: each point's 12 bytes
// copied as they are, without a per-field branch.
bool packedXyz(const Field& x, const Field& y, const Field& z) {
  return !x.is_double && !y.is_double && !z.is_double && y.offset == x.offset + 4 &&
         z.offset == x.offset + 8;
}

}  // namespace

namespace detail {

CloudView viewOf(const msg::PointCloud2& cloud) {
  CloudView view;
  view.stamp = cloud.header.stamp;
  view.height = cloud.height;
  view.width = cloud.width;
  view.fields.assign(cloud.fields.begin(), cloud.fields.end());
  view.is_bigendian = cloud.is_bigendian != 0;
  view.point_step = cloud.point_step;
  view.row_step = cloud.row_step;
  view.data = cloud.data.data();
  view.size = cloud.data.size();
  return view;
}

CloudView readCloud(const std::uint8_t* bytes, std::size_t size, const std::string& topic) {
  WireCursor in(bytes, size, "PointCloud2", topic);
  CloudView view;
  in.u32("header.seq");
  view.stamp.sec = in.u32("header.stamp");
  view.stamp.nsec = in.u32("header.stamp");
  in.text("header.frame_id");
  view.height = in.u32("height");
  view.width = in.u32("width");
  const std::uint32_t n = in.u32("fields");
  constexpr std::size_t kFieldBytes = 13;  // the least a field takes: "", offset, type, count
  if (n > in.left() / kFieldBytes) in.overrun("fields");  // before allocating for them
  view.fields.resize(n);
  for (msg::PointField& f : view.fields) {
    const std::string name = in.text("fields");
    f.name.assign(name.begin(), name.end());
    f.offset = in.u32("fields");
    f.datatype = in.u8("fields");
    f.count = in.u32("fields");
  }
  view.is_bigendian = in.u8("is_bigendian") != 0;
  view.point_step = in.u32("point_step");
  view.row_step = in.u32("row_step");
  view.data = in.bytes(view.size, "data");
  in.u8("is_dense");
  return view;
}

LidarScan toLidarScan(const CloudView& cloud, const std::string& topic,
                      const PointTimeOptions& times) {
  if (cloud.is_bigendian) fail(topic, "big-endian clouds are not supported");
  const Field x = findField(cloud, "x", topic);
  const Field y = findField(cloud, "y", topic);
  const Field z = findField(cloud, "z", topic);
  LidarScan scan;
  scan.stamp = toSeconds(cloud.stamp);
  if (cloud.width == 0 || cloud.height == 0) return scan;
  checkLayout(cloud, topic);
  static_assert(sizeof(Point) == 3 * sizeof(float));
  const bool packed = packedXyz(x, y, z);
  scan.points.resize(std::size_t{cloud.width} * cloud.height);
  Point* out = scan.points.data();
  for (std::uint32_t r = 0; r < cloud.height; ++r) {
    const std::uint8_t* row = cloud.data + std::size_t{r} * cloud.row_step;
    if (packed) {
      const std::uint8_t* p = row + x.offset;
      for (std::uint32_t c = 0; c < cloud.width; ++c, p += cloud.point_step)
        std::memcpy((out++)->data(), p, sizeof(Point));
      continue;
    }
    for (std::uint32_t c = 0; c < cloud.width; ++c) {
      const std::uint8_t* p = row + std::size_t{c} * cloud.point_step;
      *out++ = Point(load(p, x), load(p, y), load(p, z));
    }
  }
  scan.times = pointTimes(cloud, topic, times);
  return scan;
}

}  // namespace detail

LidarScan toLidarScan(const msg::PointCloud2& cloud, const std::string& topic,
                      const PointTimeOptions& times) {
  return detail::toLidarScan(detail::viewOf(cloud), topic, times);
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
