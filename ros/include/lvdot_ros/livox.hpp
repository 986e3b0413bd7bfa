#pragma once
// livox_ros_driver/CustomMsg and livox_ros_driver2/CustomMsg (the Livox drivers' default
// LiDAR message) → lvdot::LidarScan, decoded by the field layout of the message definition
// the bag stores with its connection, not a guessed struct.
#include <cstdint>
#include <string>

#include "lvdot/core/types.hpp"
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
};

}  // namespace lvdot::ros1
