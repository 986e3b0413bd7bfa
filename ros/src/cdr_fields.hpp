#pragma once
// The pieces of the CDR field lists (cdr_msgs.cpp, and the results' in ros/results): one
// list per type serves cdr::Reader and cdr::Writer alike. Each .cpp adds the io() of its
// message types after these and instantiates them there (an io() declared later is not
// seen by a template defined earlier).
#include <type_traits>

#include "cdr.hpp"

namespace lvdot::ros1::cdr::fields {

template <typename A>
constexpr bool kReading = std::is_same_v<A, Reader>;

template <typename A, typename T, std::size_t N>
void io(A& a, boost::array<T, N>& v) {
  a.array(v.data(), N);
}

// builtin_interfaces/Time: int32 sec, uint32 nanosec.
template <typename A>
void io(A& a, ros::Time& t) {
  std::int32_t sec = static_cast<std::int32_t>(t.sec);
  std::uint32_t nsec = t.nsec;
  a(sec);
  a(nsec);
  if constexpr (kReading<A>) {
    t.sec = static_cast<std::uint32_t>(sec);
    t.nsec = nsec;
  }
}

// builtin_interfaces/Duration: int32 sec, uint32 nanosec (ROS1's int32 nsec, normalized
// to [0, 1e9) by ros::Duration, fits).
template <typename A>
void io(A& a, ros::Duration& d) {
  std::int32_t sec = d.sec;
  std::uint32_t nsec = static_cast<std::uint32_t>(d.nsec);
  a(sec);
  a(nsec);
  if constexpr (kReading<A>) {
    d.sec = sec;
    d.nsec = static_cast<std::int32_t>(nsec);
  }
}

// A ROS 2 Header has no seq (read as 0).
template <typename A>
void io(A& a, msg::Header& m) {
  io(a, m.stamp);
  a(m.frame_id);
}

// A sequence of messages, each of at least `min_bytes`.
template <typename A, typename T, typename F>
void sequence(A& a, RosVector<T>& v, std::size_t min_bytes, F each) {
  if constexpr (kReading<A>)
    v.resize(a.count(min_bytes));
  else
    a.count(static_cast<std::uint32_t>(v.size()));
  for (T& item : v) each(item);
}

template <typename A, typename V>
void vec3(A& a, V& v) {
  a(v.x);
  a(v.y);
  a(v.z);
}

template <typename A, typename Q>
void quat(A& a, Q& q) {
  a(q.x);
  a(q.y);
  a(q.z);
  a(q.w);
}

template <typename A, typename P>
void pose(A& a, P& p) {
  vec3(a, p.position);
  quat(a, p.orientation);
}

}  // namespace lvdot::ros1::cdr::fields
