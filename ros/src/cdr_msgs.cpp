#include "cdr_msgs.hpp"

#include <cstring>

#include "cdr_fields.hpp"

namespace lvdot::ros1::cdr {

namespace {

// Declarations, not a using-directive: this file's io() overloads join the shared ones.
using fields::io;
using fields::kReading;
using fields::pose;
using fields::quat;
using fields::sequence;
using fields::vec3;

template <typename A>
void io(A& a, msg::PointCloud2& m) {
  io(a, m.header);
  a(m.height);
  a(m.width);
  sequence(a, m.fields, 13, [&](msg::PointField& f) {
    a(f.name);
    a(f.offset);
    a(f.datatype);
    a(f.count);
  });
  a(m.is_bigendian);
  a(m.point_step);
  a(m.row_step);
  a(m.data);
  a(m.is_dense);
}

template <typename A>
void io(A& a, msg::Image& m) {
  io(a, m.header);
  a(m.height);
  a(m.width);
  a(m.encoding);
  a(m.is_bigendian);
  a(m.step);
  a(m.data);
}

template <typename A>
void io(A& a, msg::CompressedImage& m) {
  io(a, m.header);
  a(m.format);
  a(m.data);
}

template <typename A>
void io(A& a, msg::CameraInfo& m) {
  io(a, m.header);
  a(m.height);
  a(m.width);
  a(m.distortion_model);
  a(m.D);
  io(a, m.K);
  io(a, m.R);
  io(a, m.P);
  a(m.binning_x);
  a(m.binning_y);
  a(m.roi.x_offset);
  a(m.roi.y_offset);
  a(m.roi.height);
  a(m.roi.width);
  a(m.roi.do_rectify);
}

template <typename A>
void io(A& a, msg::Odometry& m) {
  io(a, m.header);
  a(m.child_frame_id);
  pose(a, m.pose.pose);
  io(a, m.pose.covariance);
  vec3(a, m.twist.twist.linear);
  vec3(a, m.twist.twist.angular);
  io(a, m.twist.covariance);
}

template <typename A>
void io(A& a, msg::PoseStamped& m) {
  io(a, m.header);
  pose(a, m.pose);
}

template <typename A>
void io(A& a, msg::TFMessage& m) {
  sequence(a, m.transforms, 16, [&](msg::TransformStamped& t) {
    io(a, t.header);
    a(t.child_frame_id);
    vec3(a, t.transform.translation);
    quat(a, t.transform.rotation);
  });
}

template <typename M>
void readAll(const std::uint8_t* data, std::size_t size, M& m) {
  Reader in(data, size);
  io(in, m);
}

template <typename M>
std::vector<std::uint8_t> writeAll(const M& m, bool big_endian) {
  Writer out(big_endian);
  io(out, const_cast<M&>(m));  // the Writer only reads the fields
  return out.take();
}

}  // namespace

void read(const std::uint8_t* d, std::size_t n, msg::Header& m) {
  readAll(d, n, m);
}
void read(const std::uint8_t* d, std::size_t n, msg::PointCloud2& m) {
  readAll(d, n, m);
}
void read(const std::uint8_t* d, std::size_t n, msg::Image& m) {
  readAll(d, n, m);
}
void read(const std::uint8_t* d, std::size_t n, msg::CompressedImage& m) {
  readAll(d, n, m);
}
void read(const std::uint8_t* d, std::size_t n, msg::CameraInfo& m) {
  readAll(d, n, m);
}
void read(const std::uint8_t* d, std::size_t n, msg::Odometry& m) {
  readAll(d, n, m);
}
void read(const std::uint8_t* d, std::size_t n, msg::PoseStamped& m) {
  readAll(d, n, m);
}
void read(const std::uint8_t* d, std::size_t n, msg::TFMessage& m) {
  readAll(d, n, m);
}

std::vector<std::uint8_t> write(const msg::PointCloud2& m, bool big) {
  return writeAll(m, big);
}
std::vector<std::uint8_t> write(const msg::Image& m, bool big) {
  return writeAll(m, big);
}
std::vector<std::uint8_t> write(const msg::CompressedImage& m, bool big) {
  return writeAll(m, big);
}
std::vector<std::uint8_t> write(const msg::CameraInfo& m, bool big) {
  return writeAll(m, big);
}
std::vector<std::uint8_t> write(const msg::Odometry& m, bool big) {
  return writeAll(m, big);
}
std::vector<std::uint8_t> write(const msg::PoseStamped& m, bool big) {
  return writeAll(m, big);
}
std::vector<std::uint8_t> write(const msg::TFMessage& m, bool big) {
  return writeAll(m, big);
}
std::vector<std::uint8_t> write(const livox::CustomMsg2& m, bool big) {
  Writer out(big);
  io(out, const_cast<msg::Header&>(m.header));
  out(m.timebase);
  out(m.point_num);
  out(m.lidar_id);
  out.array(m.rsvd.data(), 3);
  out.count(static_cast<std::uint32_t>(m.points.size()));
  for (const livox::CustomPoint& p : m.points) {
    out(p.offset_time);
    out(p.x);
    out(p.y);
    out(p.z);
    out(p.reflectivity);
    out(p.tag);
    out(p.line);
  }
  return out.take();
}

ImageView readImage(const std::uint8_t* data, std::size_t size, const std::string& topic) {
  try {
    Reader in(data, size);
    msg::Header header;
    io(in, header);
    ImageView view;
    view.stamp = toSeconds(header.stamp);
    in(view.height);
    in(view.width);
    RosString encoding;
    in(encoding);
    view.encoding = toStd(encoding);
    std::uint8_t big = 0;
    in(big);
    view.big_endian = big != 0;
    in(view.step);
    view.data = in.bytes(view.size);
    return view;
  } catch (const ConversionError& e) {
    throw ConversionError("Image on " + topic + ": " + e.what());
  }
}

std::vector<std::uint8_t> livoxToRos1(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size);
  msg::Header header;
  io(in, header);
  std::uint64_t timebase = 0;
  std::uint32_t point_num = 0;
  std::uint8_t lidar_id = 0, rsvd[3] = {};
  in(timebase);
  in(point_num);
  in(lidar_id);
  in.array(rsvd, 3);
  constexpr std::size_t kPoint = 19;  // offset_time, x, y, z, reflectivity, tag, line
  const std::uint32_t points = in.count(kPoint - 3);
  const std::size_t frame_size = header.frame_id.size();
  std::vector<std::uint8_t> out(16 + frame_size + 8 + 4 + 1 + 3 + 4 + std::size_t{points} * kPoint);
  std::size_t at = 0;
  const auto put = [&](const void* p, std::size_t n) {
    std::memcpy(out.data() + at, p, n);
    at += n;
  };
  const std::uint32_t seq = 0, frame_length = static_cast<std::uint32_t>(frame_size);
  put(&seq, 4);
  put(&header.stamp.sec, 4);
  put(&header.stamp.nsec, 4);
  put(&frame_length, 4);
  put(header.frame_id.data(), frame_size);
  put(&timebase, 8);
  put(&point_num, 4);
  put(&lidar_id, 1);
  put(rsvd, 3);
  put(&points, 4);
  for (std::uint32_t i = 0; i < points; ++i) {
    std::uint32_t offset_time = 0;
    float xyz[3] = {};
    std::uint8_t tail[3] = {};
    in(offset_time);
    in.array(xyz, 3);
    in.array(tail, 3);
    put(&offset_time, 4);
    put(xyz, 12);
    put(tail, 3);
  }
  return out;
}

const char kLivoxDefinition[] =
    "std_msgs/Header header\nuint64 timebase\nuint32 point_num\nuint8 lidar_id\n"
    "uint8[3] rsvd\nCustomPoint[] points\n"
    "================================================================================\n"
    "MSG: std_msgs/Header\nuint32 seq\ntime stamp\nstring frame_id\n"
    "================================================================================\n"
    "MSG: livox_ros_driver2/CustomPoint\nuint32 offset_time\nfloat32 x\nfloat32 y\n"
    "float32 z\nuint8 reflectivity\nuint8 tag\nuint8 line\n";

}  // namespace lvdot::ros1::cdr
