#pragma once
// The ROS1 message types lvdot reads and writes, usable from C++20, plus the errors and
// stamp and string helpers every conversion shares.
//
// Why the allocator: ROS1's generated messages and ros/serialization.h name their
// containers' allocators as `Alloc::template rebind<T>::other`, which C++20 removed from
// std::allocator. Instantiating each message with Allocator<void> (a std::allocator with
// rebind) keeps the exact wire format, MD5 sums and definitions; only the C++ types of
// string and vector fields change (RosString, RosVector<T>). Never use the messages'
// own typedefs (sensor_msgs::PointCloud2 …): they do not compile as C++20.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/serialization.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/PointField.h>
#include <tf2_msgs/TFMessage.h>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace lvdot::ros1 {

template <typename T>
struct Allocator : std::allocator<T> {
  Allocator() = default;
  template <typename U>
  Allocator(const Allocator<U>&) noexcept {}
  template <typename U>
  struct rebind {
    using other = Allocator<U>;
  };
};

using RosString = std::basic_string<char, std::char_traits<char>, Allocator<char>>;
template <typename T>
using RosVector = std::vector<T, Allocator<T>>;

// Reading a vector field, ROS resizes to the length on the wire before it checks that the
// bytes are there: a corrupt length would allocate gigabytes. This overload (found by
// argument-dependent lookup through Allocator, and more specialised than ROS's) rejects a
// length that cannot fit in what is left — every element takes at least one byte — first.
template <typename Stream, typename T>
void deserialize(Stream& stream, std::vector<T, Allocator<T>>& v) {
  std::uint32_t len = 0;
  stream.next(len);
  constexpr bool kSimple = ros::message_traits::IsSimple<T>::value;
  const std::uint64_t bytes = std::uint64_t{len} * (kSimple ? sizeof(T) : 1);
  if (bytes > stream.getLength()) ros::serialization::throwStreamOverrun();
  v.resize(len);
  if constexpr (kSimple) {
    if (len > 0) std::memcpy(v.data(), stream.advance(static_cast<std::uint32_t>(bytes)), bytes);
  } else {
    for (T& item : v) stream.next(item);
  }
}

namespace msg {
using A = Allocator<void>;
using Header = std_msgs::Header_<A>;
using PointField = sensor_msgs::PointField_<A>;
using PointCloud2 = sensor_msgs::PointCloud2_<A>;
using Image = sensor_msgs::Image_<A>;
using CompressedImage = sensor_msgs::CompressedImage_<A>;
using CameraInfo = sensor_msgs::CameraInfo_<A>;
using Odometry = nav_msgs::Odometry_<A>;
using PoseStamped = geometry_msgs::PoseStamped_<A>;
using TransformStamped = geometry_msgs::TransformStamped_<A>;
using TFMessage = tf2_msgs::TFMessage_<A>;
}  // namespace msg

// A message that cannot become an lvdot type (or the reverse); the text names the topic.
class ConversionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A bag that cannot be opened, read or written, or lacks what the run needs; the text
// names the file.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline std::string toStd(const RosString& s) {
  return {s.data(), s.size()};
}
inline RosString toRos(const std::string& s) {
  return {s.data(), s.size()};
}

// Stamps: seconds = sec + nsec·1e-9 one way, floor and round to the nanosecond the other,
// so a double stamp of this epoch (≥ 2^23 s, where a double's step exceeds 1 ns) comes
// back bit-identical after a trip through a bag.
double toSeconds(const ros::Time& t);
// Throws ConversionError (naming `what`) for a negative, non-finite or too large stamp.
ros::Time toRosTime(double seconds, const std::string& what = "stamp");

// The frame name without the leading '/' that tf1-era publishers add.
std::string stripSlash(const std::string& frame);

}  // namespace lvdot::ros1
