#pragma once
// The node's message types, usable from C++20: the results' (result_msgs.hpp), the service
// and diagnostic_msgs, instantiated with lvdot::ros1::Allocator as in lvdot_ros/msgs.hpp.
// Never use the generated typedefs (lvdot_msgs::ObstacleArray …).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <lvdot_msgs/GetDynamicObstacles.h>

#include "result_msgs.hpp"

namespace lvdot::ros1::msg {
using GetDynamicObstaclesRequest = lvdot_msgs::GetDynamicObstaclesRequest_<A>;
using GetDynamicObstaclesResponse = lvdot_msgs::GetDynamicObstaclesResponse_<A>;
using DiagnosticArray = diagnostic_msgs::DiagnosticArray_<A>;
using DiagnosticStatus = diagnostic_msgs::DiagnosticStatus_<A>;
using KeyValue = diagnostic_msgs::KeyValue_<A>;
}  // namespace lvdot::ros1::msg

// gencpp gives the service traits to the std::allocator request and response only; roscpp
// needs them for the types above to advertise the service.
namespace ros::service_traits {
template <>
struct MD5Sum<lvdot::ros1::msg::GetDynamicObstaclesRequest> {
  static const char* value() { return MD5Sum<lvdot_msgs::GetDynamicObstacles>::value(); }
  static const char* value(const lvdot::ros1::msg::GetDynamicObstaclesRequest&) { return value(); }
};
template <>
struct DataType<lvdot::ros1::msg::GetDynamicObstaclesRequest> {
  static const char* value() { return DataType<lvdot_msgs::GetDynamicObstacles>::value(); }
  static const char* value(const lvdot::ros1::msg::GetDynamicObstaclesRequest&) { return value(); }
};
template <>
struct MD5Sum<lvdot::ros1::msg::GetDynamicObstaclesResponse> {
  static const char* value() { return MD5Sum<lvdot_msgs::GetDynamicObstacles>::value(); }
  static const char* value(const lvdot::ros1::msg::GetDynamicObstaclesResponse&) { return value(); }
};
template <>
struct DataType<lvdot::ros1::msg::GetDynamicObstaclesResponse> {
  static const char* value() { return DataType<lvdot_msgs::GetDynamicObstacles>::value(); }
  static const char* value(const lvdot::ros1::msg::GetDynamicObstaclesResponse&) { return value(); }
};
}  // namespace ros::service_traits
