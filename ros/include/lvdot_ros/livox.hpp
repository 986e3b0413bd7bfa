#pragma once
// livox_ros_driver/CustomMsg and livox_ros_driver2/CustomMsg (the Livox drivers' default
// LiDAR message) → lvdot::LidarScan, decoded by the field layout of the message definition
// the bag stores with its connection, not a guessed struct.
//
// Fields used: header.stamp (the scan's stamp), timebase (ns), point_num (checked when the
// definition has it) and points[] with x, y, z (float32 or float64) and offset_time (ns
// after timebase). A point's time is timebase + offset_time; a timebase more than
// kSameClock from the header stamp is another clock (a sensor not synchronised with the
// recorder), and the offsets are placed at the stamp (point_times.hpp). Every point is
// kept whatever its tag: the noise bits' meaning differs between Livox models, and the
// detector's range filter, thinning and DBSCAN minimum already drop isolated returns.
#include <cstdint>
#include <string>

#include "lvdot/core/types.hpp"
#include "lvdot_ros/msg_layout.hpp"
#include "lvdot_ros/msgs.hpp"
#include "lvdot_ros/point_times.hpp"

namespace lvdot::ros1 {

// Whether `type` is one of the Livox CustomMsg types.
bool isLivoxCustomMsg(const std::string& type);

class LivoxDecoder {
 public:
  // Throws ConversionError naming `topic` when the definition lacks a field lvdot needs.
  LivoxDecoder(const std::string& definition, const std::string& topic);
  // Each point with its time (timebase + offset_time). Throws ConversionError naming the
  // topic for data shorter than the layout or a point_num that disagrees with the points.
  LidarScan decode(const std::uint8_t* data, std::size_t size,
                   const PointTimeOptions& times = {}) const;

 private:
  struct Member {  // a number inside one point
    std::size_t offset = 0;
    MsgKind kind = MsgKind::kFloat32;
  };
  Member pointMember(const MsgType& point, const std::string& name) const;
  LidarScan read(const std::uint8_t* data, std::size_t size, const PointTimeOptions& times) const;

  std::string topic_;
  MsgSpec spec_;
  std::size_t point_size_ = 0;
  Member x_, y_, z_, offset_time_;
  bool has_point_num_ = false;
};

}  // namespace lvdot::ros1
