#include "pointcloud_times.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

namespace lvdot::ros1::detail {

namespace {

using PF = msg::PointField;

// What a time field's numbers are: the first two relative to the header stamp.
enum class Unit { kNanoseconds, kSeconds, kFloat64, kSecNsec };

struct TimeField {
  const PF* field = nullptr;
  const PF* nsec = nullptr;  // kSecNsec: the nanoseconds beside field's seconds
  Unit unit = Unit::kSeconds;
};

// The drivers' fields recognised by name, with the datatypes they must have.
struct Known {
  const char* name;
  std::uint8_t type, alt_type;
  Unit unit;
};
constexpr Known kKnown[] = {
    {"time_sec", PF::UINT32, PF::INT32, Unit::kSecNsec},      // Luminar, absolute
    {"timestamp", PF::FLOAT64, PF::FLOAT64, Unit::kFloat64},  // Hesai (s), livox_ros_driver2 (ns)
    {"t", PF::UINT32, PF::UINT32, Unit::kNanoseconds},        // Ouster
    {"time", PF::FLOAT32, PF::FLOAT32, Unit::kSeconds},       // Velodyne
    {"offset_time", PF::UINT32, PF::UINT32, Unit::kNanoseconds},  // Livox
};

// Above this a FLOAT64 time can only be nanoseconds (1e12 s would be 31,700 years).
constexpr double kNanosecondsAbove = 1e12;

[[noreturn]] void fail(const std::string& topic, const std::string& what) {
  throw ConversionError("PointCloud2 on " + topic + ": " + what);
}

std::string typeName(std::uint8_t type) {
  static const char* names[] = {"?",     "INT8",   "UINT8",   "INT16",  "UINT16",
                                "INT32", "UINT32", "FLOAT32", "FLOAT64"};
  return type <= 8 ? names[type] : "datatype " + std::to_string(type);
}

std::size_t sizeOf(std::uint8_t type) {
  constexpr std::size_t sizes[] = {0, 1, 1, 2, 2, 4, 4, 4, 8};
  return type <= 8 ? sizes[type] : 0;
}

const PF* byName(const CloudView& cloud, const std::string& name) {
  for (const PF& f : cloud.fields)
    if (f.name == name.c_str()) return &f;
  return nullptr;
}

void checkField(const CloudView& cloud, const PF& f, const std::string& topic) {
  if (std::uint64_t{f.offset} + sizeOf(f.datatype) > cloud.point_step)
    fail(topic, "time field '" + toStd(f.name) + "' at offset " + std::to_string(f.offset) +
                    " ends past point_step " + std::to_string(cloud.point_step));
}

// The seconds field of a time_sec + time_nsec pair gets its nanoseconds.
TimeField pairOf(const CloudView& cloud, const PF& sec, const std::string& topic) {
  const PF* nsec = byName(cloud, "time_nsec");
  if (!nsec) fail(topic, "time field 'time_sec' without 'time_nsec'");
  if (nsec->datatype != PF::UINT32 && nsec->datatype != PF::INT32)
    fail(topic, "time field 'time_nsec' has type " + typeName(nsec->datatype) +
                    " (expected UINT32 or INT32)");
  return TimeField{&sec, nsec, Unit::kSecNsec};
}

// A field named in the configuration: its datatype says what it holds.
TimeField named(const CloudView& cloud, const std::string& name, const std::string& topic) {
  const PF* f = byName(cloud, name);
  if (!f) fail(topic, "no time field '" + name + "' (lidar.time_field)");
  if (name == "time_sec") return pairOf(cloud, *f, topic);
  switch (f->datatype) {
    case PF::UINT32:
    case PF::INT32:
      return TimeField{f, nullptr, Unit::kNanoseconds};
    case PF::FLOAT32:
      return TimeField{f, nullptr, Unit::kSeconds};
    case PF::FLOAT64:
      return TimeField{f, nullptr, Unit::kFloat64};
    default:
      fail(topic, "time field '" + name + "' has type " + typeName(f->datatype) +
                      " (expected UINT32 or INT32 ns, FLOAT32 s or FLOAT64)");
  }
}

std::optional<TimeField> recognise(const CloudView& cloud, const std::string& topic) {
  for (const Known& k : kKnown) {
    const PF* f = byName(cloud, k.name);
    if (!f) continue;
    if (f->datatype != k.type && f->datatype != k.alt_type)
      fail(topic, std::string("time field '") + k.name + "' has type " + typeName(f->datatype) +
                      " (expected " + typeName(k.type) + ")");
    if (k.unit == Unit::kSecNsec) return pairOf(cloud, *f, topic);
    return TimeField{f, nullptr, k.unit};
  }
  return std::nullopt;
}

double loadNumber(const std::uint8_t* p, const PF& f) {
  switch (f.datatype) {
    case PF::UINT32: {
      std::uint32_t v;
      std::memcpy(&v, p + f.offset, sizeof v);
      return v;
    }
    case PF::INT32: {
      std::int32_t v;
      std::memcpy(&v, p + f.offset, sizeof v);
      return v;
    }
    case PF::FLOAT32: {
      float v;
      std::memcpy(&v, p + f.offset, sizeof v);
      return v;
    }
    default: {
      double v;
      std::memcpy(&v, p + f.offset, sizeof v);
      return v;
    }
  }
}

double rawTime(const std::uint8_t* p, const TimeField& t) {
  const double v = loadNumber(p, *t.field);
  switch (t.unit) {
    case Unit::kNanoseconds:
      return v * 1e-9;
    case Unit::kSecNsec:
      return v + loadNumber(p, *t.nsec) * 1e-9;
    default:
      return v;
  }
}

// A FLOAT64 field holds absolute seconds or nanoseconds near the stamp, absolute
// nanoseconds of another clock (beyond 1e12), or seconds relative to the stamp (within
// ±kMaxSweep), tried in that order on its largest finite magnitude. Scales `raw` to
// seconds; returns whether the times are absolute.
bool readFloat64(std::vector<double>& raw, double stamp, const std::string& topic,
                 const std::string& name) {
  double hi = -std::numeric_limits<double>::infinity();
  for (const double v : raw)
    if (std::isfinite(v)) hi = std::max(hi, std::abs(v));
  if (!std::isfinite(hi)) return false;
  if (std::abs(hi - stamp) <= kSameClock) return true;
  if (std::abs(hi * 1e-9 - stamp) <= kSameClock || hi > kNanosecondsAbove) {
    for (double& v : raw) v *= 1e-9;
    return true;
  }
  if (hi <= kMaxSweep) return false;
  fail(topic, "time field '" + name + "' (FLOAT64) holds values up to " + std::to_string(hi) +
                  ": neither seconds nor nanoseconds near the stamp " + std::to_string(stamp) +
                  " nor seconds within a sweep of it");
}

}  // namespace

std::vector<double> pointTimes(const CloudView& cloud, const std::string& topic,
                               const PointTimeOptions& options) {
  if (!options.enabled) return {};
  const std::optional<TimeField> time =
      options.field.empty() ? recognise(cloud, topic) : named(cloud, options.field, topic);
  if (!time) return {};
  checkField(cloud, *time->field, topic);
  if (time->nsec) checkField(cloud, *time->nsec, topic);
  std::vector<double> raw;
  raw.reserve(std::size_t{cloud.width} * cloud.height);
  for (std::uint32_t r = 0; r < cloud.height; ++r) {
    const std::uint8_t* row = cloud.data + std::size_t{r} * cloud.row_step;
    for (std::uint32_t c = 0; c < cloud.width; ++c)
      raw.push_back(rawTime(row + std::size_t{c} * cloud.point_step, *time));
  }
  const double stamp = toSeconds(cloud.stamp);
  const std::string name = toStd(time->field->name);
  const bool absolute = time->unit == Unit::kSecNsec ||
                        (time->unit == Unit::kFloat64 && readFloat64(raw, stamp, topic, name));
  return placeTimes(std::move(raw), absolute, stamp, options.stamp_at_end,
                    "PointCloud2 on " + topic + ": time field '" + name + "'");
}

}  // namespace lvdot::ros1::detail
