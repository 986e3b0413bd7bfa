#include "lvdot_ros/livox.hpp"

#include <limits>
#include <vector>

#include "lvdot_ros/msg_wire.hpp"

namespace lvdot::ros1 {

namespace {

[[noreturn]] void fail(const std::string& topic, const std::string& what) {
  throw ConversionError("Livox CustomMsg on " + topic + ": " + what);
}

MsgSpec parse(const std::string& definition, const std::string& topic) {
  try {
    return MsgSpec(definition, "");
  } catch (const MsgLayoutError& e) {
    fail(topic, e.what());
  }
}

bool isInteger(MsgKind k) {
  return k != MsgKind::kFloat32 && k != MsgKind::kFloat64 && k != MsgKind::kString &&
         k != MsgKind::kMessage && k != MsgKind::kTime && k != MsgKind::kDuration;
}

// The main type's scalar field `name` (found by walking: it may follow a variable-size
// field), or fail.
const MsgField& scalar(const MsgSpec& spec, const std::string& name, const std::string& topic) {
  for (const MsgField& f : spec.main().fields)
    if (f.name == name && f.array == MsgField::Array::kNone) return f;
  fail(topic, "the message definition has no scalar field '" + name + "'");
}

// A double beyond float range becomes ±inf rather than an undefined conversion.
float narrow(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (v > kMax) return std::numeric_limits<float>::infinity();
  if (v < -kMax) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(v);
}

}  // namespace

bool isLivoxCustomMsg(const std::string& type) {
  return type == "livox_ros_driver/CustomMsg" || type == "livox_ros_driver2/CustomMsg";
}

LivoxDecoder::LivoxDecoder(const std::string& definition, const std::string& topic)
    : topic_(topic), spec_(parse(definition, topic)) {
  const auto stamp = spec_.member(spec_.main(), "header.stamp");
  if (!stamp || stamp->field->kind != MsgKind::kTime)
    fail(topic_, "the message definition has no header.stamp of type time");
  if (!isInteger(scalar(spec_, "timebase", topic_).kind))
    fail(topic_, "the message definition's timebase is not an integer");
  for (const MsgField& f : spec_.main().fields)
    if (f.name == "point_num") has_point_num_ = isInteger(scalar(spec_, "point_num", topic_).kind);
  const MsgField* points = nullptr;
  for (const MsgField& f : spec_.main().fields)
    if (f.name == "points") points = &f;
  if (!points || points->kind != MsgKind::kMessage || points->array != MsgField::Array::kVariable)
    fail(topic_, "the message definition has no array of points 'points'");
  const MsgType& point = *spec_.find(points->type);
  const auto size = spec_.fixedSize(point);
  if (!size) fail(topic_, "the points (" + point.name + ") are not of fixed size");
  point_size_ = *size;
  x_ = pointMember(point, "x");
  y_ = pointMember(point, "y");
  z_ = pointMember(point, "z");
  offset_time_ = pointMember(point, "offset_time");
  if (!isInteger(offset_time_.kind)) fail(topic_, "the points' offset_time is not an integer");
}

LivoxDecoder::Member LivoxDecoder::pointMember(const MsgType& point,
                                               const std::string& name) const {
  const auto m = spec_.member(point, name);
  if (!m || m->field->array != MsgField::Array::kNone || m->field->kind == MsgKind::kString ||
      m->field->kind == MsgKind::kMessage)
    fail(topic_,
         "the message definition's points (" + point.name + ") have no number '" + name + "'");
  const bool coordinate = name != "offset_time";
  if (coordinate && m->field->kind != MsgKind::kFloat32 && m->field->kind != MsgKind::kFloat64)
    fail(topic_, "the points' " + name + " is " + toString(m->field->kind) +
                     " (expected float32 or float64)");
  return Member{m->offset, m->field->kind};
}

LidarScan LivoxDecoder::decode(const std::uint8_t* data, std::size_t size,
                               const PointTimeOptions& times) const {
  try {
    return read(data, size, times);
  } catch (const MsgLayoutError& e) {
    fail(topic_, e.what());
  }
}

LidarScan LivoxDecoder::read(const std::uint8_t* data, std::size_t size,
                             const PointTimeOptions& times) const {
  const Ros1Message m(spec_, data, size);
  const MsgSpan stamp = *m.find("header.stamp");
  const MsgSpan timebase_at = *m.find("timebase");
  const MsgSpan points = *m.find("points");
  if (has_point_num_) {
    const MsgSpan n = *m.find("point_num");
    const std::int64_t point_num = m.integer(n.offset, n.field->kind);
    if (point_num != points.count)
      fail(topic_, "point_num " + std::to_string(point_num) + " but " +
                       std::to_string(points.count) + " points");
  }
  LidarScan scan;
  // The two words as the wire has them, as ROS's own deserializer reads a time (ros::Time's
  // constructor normalises nsec and throws when that carries sec past 32 bits).
  ros::Time header_stamp;
  header_stamp.sec = m.load<std::uint32_t>(stamp.offset);
  header_stamp.nsec = m.load<std::uint32_t>(stamp.offset + 4);
  scan.stamp = toSeconds(header_stamp);
  const auto coordinate = [&](std::size_t at, const Member& c) {
    return c.kind == MsgKind::kFloat32 ? m.load<float>(at + c.offset)
                                       : narrow(m.load<double>(at + c.offset));
  };
  scan.points.reserve(points.count);
  std::vector<std::int64_t> offsets;
  offsets.reserve(points.count);
  for (std::uint32_t i = 0; i < points.count; ++i) {
    const std::size_t at = points.offset + std::size_t{i} * point_size_;
    scan.points.emplace_back(coordinate(at, x_), coordinate(at, y_), coordinate(at, z_));
    offsets.push_back(m.integer(at + offset_time_.offset, offset_time_.kind));
  }
  if (!times.enabled) return scan;
  // Whole seconds apart from the nanoseconds: a double of ~1.7e18 ns keeps only 256 ns.
  const std::int64_t timebase = m.integer(timebase_at.offset, timebase_at.field->kind);
  const double base_sec = static_cast<double>(timebase / 1000000000);
  const std::int64_t base_ns = timebase % 1000000000;
  std::vector<double> raw;
  raw.reserve(offsets.size());
  for (const std::int64_t o : offsets)
    raw.push_back(base_sec + 1e-9 * static_cast<double>(base_ns + o));
  scan.times = placeTimes(std::move(raw), true, scan.stamp, times.stamp_at_end,
                          "Livox CustomMsg on " + topic_);
  return scan;
}

}  // namespace lvdot::ros1
