#pragma once
// livox_ros_driver/CustomMsg and livox_ros_driver2/CustomMsg as C++ types with ROS1
// serialization traits, so rosbag::Bag::write stores them with their real type name, MD5
// sum and message definition (lvdot reads them through the definition, livox.hpp; these
// types are for writing test bags and simulated Livox data).
//
// The MD5 sums follow the ROS rules (the definition without comments, each message field's
// type replaced by its own MD5): CustomPoint 109a3cc5…, CustomMsg e4d6829b… for both
// drivers, the published value; the two types differ only in their package.
#include <boost/array.hpp>
#include <cstdint>

#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1::livox {

struct CustomPoint {
  std::uint32_t offset_time = 0;  // ns after the message's timebase
  float x = 0.0f, y = 0.0f, z = 0.0f;
  std::uint8_t reflectivity = 0, tag = 0, line = 0;
};

enum class Driver { kV1, kV2 };  // livox_ros_driver, livox_ros_driver2

template <Driver D>
struct CustomMsgOf {
  msg::Header header;
  std::uint64_t timebase = 0;  // ns, the first point's time
  std::uint32_t point_num = 0;
  std::uint8_t lidar_id = 0;
  boost::array<std::uint8_t, 3> rsvd{};
  RosVector<CustomPoint> points;
};
using CustomMsg = CustomMsgOf<Driver::kV1>;
using CustomMsg2 = CustomMsgOf<Driver::kV2>;

inline constexpr const char* kPointDefinition =
    "# One return.\n"
    "uint32 offset_time      # ns after timebase\n"
    "float32 x               # m\n"
    "float32 y               # m\n"
    "float32 z               # m\n"
    "uint8 reflectivity      # 0..255\n"
    "uint8 tag               # noise and return flags\n"
    "uint8 line              # laser\n";

// The definition text as genmsg stores it for driver package `pkg`.
inline std::string customMsgDefinition(const std::string& pkg) {
  return "# A Livox scan.\n"
         "Header header             # stamp: the scan's\n"
         "uint64 timebase           # ns, the first point's time\n"
         "uint32 point_num          # points in the array\n"
         "uint8  lidar_id\n"
         "uint8[3]  rsvd\n"
         "CustomPoint[] points\n"
         "\n"
         "================================================================================\n"
         "MSG: std_msgs/Header\n" +
         std::string(ros::message_traits::Definition<msg::Header>::value()) +
         "\n"
         "================================================================================\n"
         "MSG: " +
         pkg + "/CustomPoint\n" + kPointDefinition;
}

}  // namespace lvdot::ros1::livox

namespace ros::message_traits {

template <>
struct MD5Sum<lvdot::ros1::livox::CustomPoint> {
  static const char* value() { return "109a3cc548bb1f96626be89a5008bd6d"; }
  static const char* value(const lvdot::ros1::livox::CustomPoint&) { return value(); }
};
template <>
struct DataType<lvdot::ros1::livox::CustomPoint> {
  static const char* value() { return "livox_ros_driver/CustomPoint"; }
  static const char* value(const lvdot::ros1::livox::CustomPoint&) { return value(); }
};
template <>
struct Definition<lvdot::ros1::livox::CustomPoint> {
  static const char* value() { return lvdot::ros1::livox::kPointDefinition; }
  static const char* value(const lvdot::ros1::livox::CustomPoint&) { return value(); }
};
template <>
struct IsFixedSize<lvdot::ros1::livox::CustomPoint> : TrueType {};

template <lvdot::ros1::livox::Driver D>
struct MD5Sum<lvdot::ros1::livox::CustomMsgOf<D>> {
  static const char* value() { return "e4d6829bdfe657cb6c21a746c86b21a6"; }
  static const char* value(const lvdot::ros1::livox::CustomMsgOf<D>&) { return value(); }
};
template <lvdot::ros1::livox::Driver D>
struct DataType<lvdot::ros1::livox::CustomMsgOf<D>> {
  static const char* value() {
    return D == lvdot::ros1::livox::Driver::kV1 ? "livox_ros_driver/CustomMsg"
                                                : "livox_ros_driver2/CustomMsg";
  }
  static const char* value(const lvdot::ros1::livox::CustomMsgOf<D>&) { return value(); }
};
template <lvdot::ros1::livox::Driver D>
struct Definition<lvdot::ros1::livox::CustomMsgOf<D>> {
  static const char* value() {
    static const std::string text = lvdot::ros1::livox::customMsgDefinition(
        D == lvdot::ros1::livox::Driver::kV1 ? "livox_ros_driver" : "livox_ros_driver2");
    return text.c_str();
  }
  static const char* value(const lvdot::ros1::livox::CustomMsgOf<D>&) { return value(); }
};
template <lvdot::ros1::livox::Driver D>
struct HasHeader<lvdot::ros1::livox::CustomMsgOf<D>> : TrueType {};

}  // namespace ros::message_traits

namespace ros::serialization {

template <>
struct Serializer<lvdot::ros1::livox::CustomPoint> {
  template <typename Stream, typename T>
  inline static void allInOne(Stream& stream, T m) {
    stream.next(m.offset_time);
    stream.next(m.x);
    stream.next(m.y);
    stream.next(m.z);
    stream.next(m.reflectivity);
    stream.next(m.tag);
    stream.next(m.line);
  }
  ROS_DECLARE_ALLINONE_SERIALIZER
};

template <lvdot::ros1::livox::Driver D>
struct Serializer<lvdot::ros1::livox::CustomMsgOf<D>> {
  template <typename Stream, typename T>
  inline static void allInOne(Stream& stream, T m) {
    stream.next(m.header);
    stream.next(m.timebase);
    stream.next(m.point_num);
    stream.next(m.lidar_id);
    stream.next(m.rsvd);
    stream.next(m.points);
  }
  ROS_DECLARE_ALLINONE_SERIALIZER
};

}  // namespace ros::serialization
